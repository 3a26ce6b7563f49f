//! `coopnav config`: show or check the estimator configuration (TOML).
use coopnav::estimate::EstimatorConfig;
use std::path::PathBuf;

/// Arguments of `coopnav config`.
#[derive(Debug, clap::Args)]
pub struct ConfigArgs {
    /// Print the configuration as TOML: the defaults, or FILE merged over them, each key with a
    /// comment (a numeric key's allowed range, its meaning, and the paper's value where it
    /// differs from the paper preset).
    #[arg(long)]
    pub print: bool,
    /// Print the paper's preset (what `--method rbpf_paper` uses) instead of coopnav's defaults.
    #[arg(long)]
    pub paper: bool,
    /// A configuration file to load and validate.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
}

/// Loads `path` (or the defaults) into a validated configuration.
pub fn load(path: Option<&PathBuf>) -> anyhow::Result<EstimatorConfig> {
    match path {
        None => Ok(EstimatorConfig::default()),
        Some(p) => Ok(EstimatorConfig::from_file(p)?),
    }
}

/// Runs `coopnav config`.
pub fn run(args: ConfigArgs) -> anyhow::Result<()> {
    let mut cfg = load(args.config.as_ref())?;
    if args.paper {
        cfg = cfg.paper_preset();
    }
    if args.print || args.config.is_none() {
        out!("{}", cfg.to_annotated_toml_string())?;
    } else {
        outln!(
            "configuration {} is valid",
            args.config
                .as_ref()
                .map(|p| p.display().to_string())
                .unwrap_or_default()
        )?;
    }
    Ok(())
}
