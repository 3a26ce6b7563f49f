//! The estimation methods by name: one enum instead of strings compared in several places.
//!
//! Input accepts hyphens or underscores (`smoothed-static` = `smoothed_static`, as the
//! emulator presets are spelt with hyphens); outputs (directory names, `run.json`, reports)
//! always use [`Method::as_str`], the names of the paper's comparison.
use super::config::BiasInit;
use super::{EstimateError, EstimatorConfig};

/// One estimation method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Method {
    /// Single-receiver fix per epoch.
    Spp,
    /// One EKF per vehicle, no map.
    Ekf,
    /// Rohani et al.'s cooperative map matching, each epoch on its own.
    Static,
    /// The same after smoothing each vehicle's fix.
    SmoothedStatic,
    /// The paper's Rao-Blackwellized particle filter with coopnav's configuration.
    Rbpf,
    /// The same configured exactly as the paper (its preset), seeded from the truth.
    RbpfPaper,
}

impl Method {
    /// Every method, in the order of the paper's comparison.
    pub const ALL: [Method; 6] = [
        Method::Spp,
        Method::Ekf,
        Method::Static,
        Method::SmoothedStatic,
        Method::Rbpf,
        Method::RbpfPaper,
    ];

    /// The method's name in every output.
    pub const fn as_str(self) -> &'static str {
        match self {
            Method::Spp => "spp",
            Method::Ekf => "ekf",
            Method::Static => "static",
            Method::SmoothedStatic => "smoothed_static",
            Method::Rbpf => "rbpf",
            Method::RbpfPaper => "rbpf_paper",
        }
    }

    /// Whether the method runs with the paper's configuration ([`EstimatorConfig::paper_preset`])
    /// rather than the one given.
    pub fn uses_paper_preset(self) -> bool {
        self == Method::RbpfPaper
    }

    /// The configuration the method actually runs with: the paper's preset for `rbpf_paper`,
    /// `config` for the others.
    pub fn effective_config(self, config: &EstimatorConfig) -> EstimatorConfig {
        if self.uses_paper_preset() {
            config.paper_preset()
        } else {
            config.clone()
        }
    }

    /// Whether the method with `config` reads the true common biases at the first epoch (the
    /// one labelled use of the truth): `rbpf_paper` always, `rbpf` with `rbpf.init = "truth"`.
    pub fn needs_truth(self, config: &EstimatorConfig) -> bool {
        self == Method::RbpfPaper || (self == Method::Rbpf && config.rbpf.init == BiasInit::Truth)
    }
}

impl std::fmt::Display for Method {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl std::str::FromStr for Method {
    type Err = EstimateError;
    /// Parses a method name; `-` and `_` are the same character.
    fn from_str(s: &str) -> Result<Method, EstimateError> {
        let name = s.trim().replace('-', "_");
        Method::ALL
            .into_iter()
            .find(|m| m.as_str() == name)
            .ok_or_else(|| EstimateError::UnknownMethod(s.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_accept_either_separator() {
        for m in Method::ALL {
            assert_eq!(m.as_str().parse::<Method>().unwrap(), m);
            assert_eq!(m.to_string(), m.as_str());
        }
        assert_eq!(
            "smoothed-static".parse::<Method>().unwrap(),
            Method::SmoothedStatic
        );
        assert_eq!("rbpf-paper".parse::<Method>().unwrap(), Method::RbpfPaper);
        let e = "kalman".parse::<Method>().unwrap_err();
        assert!(matches!(e, EstimateError::UnknownMethod(ref s) if s == "kalman"));
        assert!(e.to_string().contains("smoothed_static"), "{e}");
        assert!("".parse::<Method>().is_err());
    }

    #[test]
    fn only_rbpf_paper_takes_the_paper_preset_and_the_truth_by_default() {
        let c = EstimatorConfig::default();
        for m in Method::ALL {
            assert_eq!(m.uses_paper_preset(), m == Method::RbpfPaper);
            assert_eq!(m.needs_truth(&c), m == Method::RbpfPaper);
        }
        let mut t = c.clone();
        t.rbpf.init = BiasInit::Truth;
        assert!(Method::Rbpf.needs_truth(&t));
        assert_eq!(
            Method::RbpfPaper.effective_config(&c),
            c.paper_preset(),
            "rbpf_paper runs with the paper's preset"
        );
    }
}
