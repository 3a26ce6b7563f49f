//! The per-vehicle extended Kalman filter of the paper, stateless: a state goes in, the next
//! comes out.
//!
//! State X = [x, vx, y, vy, b, bdot] (paper eq. for X^i_t): net position (m), velocity (m/s),
//! receiver clock bias (m) and drift (m/s). Transition A = blockdiag(B, B, B) with
//! B = [[1, dt], [0, 1]]. Process noise R_t (the paper's name; `Q` in most texts) with the
//! acceleration variances sigma_ax^2 along and sigma_ay^2 across the heading, rotated into the
//! vehicle's direction of travel. Measurement rows h = [dZ/dx, 0, dZ/dy, 0, 1, 0] (the clock
//! column is 1, not the text's 0). Updates use the Joseph form.
//!
//! GPS + Galileo (coopnav): a vehicle whose filter uses Galileo pseudo-ranges carries a seventh
//! state, the inter-system bias (ISB, Galileo's receiver clock minus GPS's, m; [`Isb`]). A GPS
//! row has 0 in its column, a Galileo row 1. It is stored beside the six states (its mean,
//! variance and covariance with them) and is absent (`None`) until the first Galileo row:
//! a GPS-only filter computes exactly the six-state numbers, with no 7 x 7 arithmetic.
// Index loops read like the maths they implement.
#![allow(clippy::needless_range_loop)]
use super::config::PAPER_DT_S;
use nalgebra::{SMatrix, SVector};

/// The 6-state vector.
pub type State = SVector<f64, 6>;
/// Its covariance.
pub type Cov = SMatrix<f64, 6, 6>;

/// Index of x in the state.
pub const IX: usize = 0;
/// Index of vx.
pub const IVX: usize = 1;
/// Index of y.
pub const IY: usize = 2;
/// Index of vy.
pub const IVY: usize = 3;
/// Index of the clock bias b.
pub const IB: usize = 4;
/// Index of the clock drift.
pub const ID: usize = 5;

/// Index of the inter-system bias in the seven-state form of a filter that has one.
pub const IISB: usize = 6;

/// Prior standard deviation of a vehicle's inter-system bias where nothing else gives one (its
/// first Galileo satellite arrives after a GPS-only fix) (m): 100 m (333 ns) is no information
/// next to metre pseudo-ranges, and covers the ISBs of receivers and GGTO (tens of ns).
pub const ISB_PRIOR_SIGMA_M: f64 = 100.0;

/// Random walk of the inter-system bias: the variance it gains per second (m^2/s). A receiver's
/// ISB is a hardware delay that drifts with temperature by tenths of a nanosecond over hours;
/// 1e-4 m^2/s (0.6 m over an hour) lets the filter follow that and keeps its variance from
/// collapsing to nothing.
pub const ISB_RANDOM_WALK_M2_PER_S: f64 = 1e-4;

/// The inter-system bias of a filter ([`IISB`] of the seven-state form): mean, covariance with
/// the six states, variance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Isb {
    /// Mean (m).
    pub m: f64,
    /// Covariance with the six states, in state order (m^2, m^2/s).
    pub cross: State,
    /// Variance (m^2).
    pub var: f64,
}

/// A Gaussian over the state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ekf {
    /// Mean.
    pub x: State,
    /// Covariance.
    pub p: Cov,
    /// The inter-system bias, for a filter that has used Galileo (module doc).
    pub isb: Option<Isb>,
}

/// The seven-state mean.
type State7 = SVector<f64, 7>;
/// Its covariance.
type Cov7 = SMatrix<f64, 7, 7>;

impl Ekf {
    /// A six-state filter (no inter-system bias).
    pub fn new(x: State, p: Cov) -> Ekf {
        Ekf { x, p, isb: None }
    }

    /// The inter-system bias's mean (m), 0 without one.
    pub fn isb_m(&self) -> f64 {
        self.isb.map_or(0.0, |i| i.m)
    }

    /// Gives the filter an inter-system bias of mean `m` and variance `var_m2`, independent of
    /// the other states, if it has none.
    pub fn ensure_isb(&mut self, m: f64, var_m2: f64) {
        if self.isb.is_none() {
            self.isb = Some(Isb {
                m,
                cross: State::zeros(),
                var: var_m2,
            });
        }
    }

    fn full(&self, i: &Isb) -> (State7, Cov7) {
        let mut x = State7::zeros();
        let mut p = Cov7::zeros();
        x.fixed_rows_mut::<6>(0).copy_from(&self.x);
        x[IISB] = i.m;
        p.fixed_view_mut::<6, 6>(0, 0).copy_from(&self.p);
        p.fixed_view_mut::<6, 1>(0, IISB).copy_from(&i.cross);
        p.fixed_view_mut::<1, 6>(IISB, 0)
            .copy_from(&i.cross.transpose());
        p[(IISB, IISB)] = i.var;
        (x, p)
    }

    fn from_full(x: &State7, p: &Cov7) -> Ekf {
        Ekf {
            x: x.fixed_rows::<6>(0).into_owned(),
            p: p.fixed_view::<6, 6>(0, 0).into_owned(),
            isb: Some(Isb {
                m: x[IISB],
                cross: p.fixed_view::<6, 1>(0, IISB).into_owned(),
                var: p[(IISB, IISB)],
            }),
        }
    }
}

/// Process-noise parameters (paper Table 1 symbols).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProcessNoise {
    /// sigma_ax^2 along the heading (m^2/s^4).
    pub sigma_ax2_m2s4: f64,
    /// sigma_ay^2 across the heading (m^2/s^4).
    pub sigma_ay2_m2s4: f64,
    /// Random walk of the clock bias: the variance it gains per second (m^2/s), so that
    /// its diffusion does not depend on the epoch interval. The paper's per-epoch
    /// sigma_b^2 dt^2 at its dt = 0.1 s is this with q = sigma_b^2 x 0.1 s.
    pub clock_random_walk_m2_per_s: f64,
    /// sigma_d^2 (m^2/s^4).
    pub sigma_d2_m2s4: f64,
    /// Below this speed the acceleration noise is isotropic with sigma_ax^2 (m/s).
    pub min_heading_speed_mps: f64,
}

/// The paper's R_t (eq. 5) for heading taken from velocity (vx, vy), over `dt_s`, with the
/// clock bias's random-walk term q dt in place of the paper's per-epoch sigma_b^2 dt^2.
///
/// The acceleration variances (and the clock drift's) are the paper's, held over its epoch
/// of [`PAPER_DT_S`]; over another interval they are scaled by `PAPER_DT_S / dt_s`, so that
/// the velocity's variance grows by sigma^2 x 0.1 s per second at any log rate (a white-noise
/// acceleration of that spectral density). The paper's per-epoch form gains sigma^2 dt per
/// second instead, ten times more at 1 Hz than at its 10 Hz.
pub fn process_noise(q: &ProcessNoise, vx: f64, vy: f64, dt_s: f64) -> Cov {
    let sp = (vx * vx + vy * vy).sqrt();
    let per_epoch = if dt_s > 0.0 { PAPER_DT_S / dt_s } else { 0.0 };
    let sa = q.sigma_ax2_m2s4 * per_epoch;
    // 2x2 acceleration covariance in (x, y).
    let (axx, axy, ayy) = if sp < q.min_heading_speed_mps || !sp.is_finite() {
        (sa, 0.0, sa)
    } else {
        let (c, s) = (vx / sp, vy / sp);
        let sc = q.sigma_ay2_m2s4 * per_epoch;
        (
            sa * c * c + sc * s * s,
            (sa - sc) * c * s,
            sa * s * s + sc * c * c,
        )
    };
    let dt2 = dt_s * dt_s;
    let (f4, f3, f2) = (dt2 * dt2 / 4.0, dt2 * dt_s / 2.0, dt2);
    let mut r = Cov::zeros();
    let a = [[axx, axy], [axy, ayy]];
    let idx = [[IX, IVX], [IY, IVY]];
    for i in 0..2 {
        for j in 0..2 {
            let (pi, vi) = (idx[i][0], idx[i][1]);
            let (pj, vj) = (idx[j][0], idx[j][1]);
            r[(pi, pj)] = a[i][j] * f4;
            r[(pi, vj)] = a[i][j] * f3;
            r[(vi, pj)] = a[i][j] * f3;
            r[(vi, vj)] = a[i][j] * f2;
        }
    }
    let sd = q.sigma_d2_m2s4 * per_epoch;
    r[(IB, IB)] = sd * f4 + q.clock_random_walk_m2_per_s * dt_s;
    r[(IB, ID)] = sd * f3;
    r[(ID, IB)] = sd * f3;
    r[(ID, ID)] = sd * f2;
    r
}

/// Prediction: X = A X, Sigma = A Sigma A^T + R_t (A applied blockwise, no matrix product).
pub fn predict(s: &Ekf, q: &ProcessNoise, dt_s: f64) -> Ekf {
    let mut x = s.x;
    for k in [IX, IY, IB] {
        x[k] += dt_s * s.x[k + 1];
    }
    // A P: row k += dt row k+1 for k in (x, y, b); then (A P) A^T: col k += dt col k+1.
    let mut p = s.p;
    for k in [IX, IY, IB] {
        for c in 0..6 {
            p[(k, c)] += dt_s * p[(k + 1, c)];
        }
    }
    for k in [IX, IY, IB] {
        for r in 0..6 {
            p[(r, k)] += dt_s * p[(r, k + 1)];
        }
    }
    p += process_noise(q, s.x[IVX], s.x[IVY], dt_s);
    // The ISB is a random walk: its covariance with the states is A c.
    let isb = s.isb.map(|mut i| {
        for k in [IX, IY, IB] {
            i.cross[k] += dt_s * i.cross[k + 1];
        }
        i.var += ISB_RANDOM_WALK_M2_PER_S * dt_s;
        i
    });
    Ekf { x, p, isb }
}

/// [`innovation_variance`] of a row with `isb` (0 or 1) in the inter-system bias's column: a
/// Galileo row of a filter with an ISB adds its variance and covariances.
#[inline]
pub fn innovation_variance_isb(s: &Ekf, gx: f64, gy: f64, isb: f64, r_m2: f64) -> f64 {
    let v = innovation_variance(&s.p, gx, gy, r_m2);
    match s.isb {
        Some(i) if isb != 0.0 => {
            let c = gx * i.cross[IX] + gy * i.cross[IY] + i.cross[IB];
            v + isb * (2.0 * c + isb * i.var)
        }
        _ => v,
    }
}

/// Variance of the predicted pseudo-range with row h = [gx, 0, gy, 0, 1, 0] plus `r_m2`:
/// h Sigma h^T + r (the full row, clock column included).
#[inline]
pub fn innovation_variance(p: &Cov, gx: f64, gy: f64, r_m2: f64) -> f64 {
    let h = [(IX, gx), (IY, gy), (IB, 1.0)];
    let mut s = r_m2;
    for &(i, hi) in &h {
        for &(j, hj) in &h {
            s += hi * p[(i, j)] * hj;
        }
    }
    s
}

/// One scalar pseudo-range for [`sequential_update`]: row h = [gx, 0, gy, 0, 1, 0], innovation
/// `nu_m` at the state the rows were linearised at, and noise variance `r_m2`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScalarObs {
    /// dZ/dx.
    pub gx: f64,
    /// dZ/dy.
    pub gy: f64,
    /// Innovation at the linearisation state (m).
    pub nu_m: f64,
    /// Noise variance (m^2).
    pub r_m2: f64,
    /// The row's inter-system-bias column: 1 for a Galileo pseudo-range, 0 for GPS. A row
    /// with 1 needs a filter with an ISB ([`Ekf::ensure_isb`]); without one it is taken as 0.
    pub isb: f64,
}

/// Scalar update in the Joseph form P' = (I - k h) P (I - k h)^T + k r k^T (paper eq. 12-14
/// for one pseudo-range) with row h = [gx, 0, gy, 0, 1, 0], innovation `nu_m` and noise
/// variance `r_m2`; the state changes in place. Returns the innovation variance S.
///
/// The two products are computed as products (not expanded into P - k (P h^T)^T, which equals
/// them only in exact arithmetic): the congruence keeps P' symmetric and positive definite
/// where the short form cancels terms of the size of an uninformative variance and leaves a
/// negative one (a cold receiver clock of 1e8 m sd beside 1 m positions).
#[inline]
pub fn scalar_update_joseph(s: &mut Ekf, gx: f64, gy: f64, nu_m: f64, r_m2: f64) -> f64 {
    if s.isb.is_some() {
        return seven_states(s, |x, p| joseph(x, p, gx, gy, 0.0, nu_m, r_m2));
    }
    joseph(&mut s.x, &mut s.p, gx, gy, 0.0, nu_m, r_m2)
}

/// `f` on the seven-state form of a filter with an ISB, written back. Kept out of line, so
/// that the six-state path (every GPS-only filter) is compiled as it was without the ISB.
#[inline(never)]
fn seven_states<T>(s: &mut Ekf, f: impl FnOnce(&mut State7, &mut Cov7) -> T) -> T {
    let i = s.isb.expect("called with an ISB");
    let (mut x, mut p) = s.full(&i);
    let out = f(&mut x, &mut p);
    *s = Ekf::from_full(&x, &p);
    out
}

/// [`scalar_update_joseph`] on an `N`-state mean and covariance (6, or 7 with the ISB), with
/// `isb` in the row's [`IISB`] column (used only when `N` > 6). For `N` = 6 these are the
/// six-state filter's operations, in its order.
#[inline]
fn joseph<const N: usize>(
    x: &mut SVector<f64, N>,
    p: &mut SMatrix<f64, N, N>,
    gx: f64,
    gy: f64,
    isb: f64,
    nu_m: f64,
    r_m2: f64,
) -> f64 {
    let with_isb = N > IISB && isb != 0.0;
    let mut ph: SVector<f64, N> = p.column(IX) * gx + p.column(IY) * gy + p.column(IB);
    if with_isb {
        ph += p.column(IISB) * isb;
    }
    let mut hph = gx * ph[IX] + gy * ph[IY] + ph[IB];
    if with_isb {
        hph += isb * ph[IISB];
    }
    let sv = hph + r_m2;
    let k = ph / sv;
    *x += k * nu_m;
    // M = (I - k h) P, then M (I - k h)^T = M - (M h^T) k^T.
    let m = *p - k * ph.transpose();
    let mut mh: SVector<f64, N> = m.column(IX) * gx + m.column(IY) * gy + m.column(IB);
    if with_isb {
        mh += m.column(IISB) * isb;
    }
    let n = m - mh * k.transpose();
    for j in 0..N {
        for i in j..N {
            let v = 0.5 * (n[(i, j)] + n[(j, i)]) + r_m2 * k[i] * k[j];
            p[(i, j)] = v;
            p[(j, i)] = v;
        }
    }
    sv
}

/// The batch update of pseudo-ranges linearised at one state (paper eq. 12-14) as sequential
/// [`scalar_update_joseph`]s, each innovation moved to the running state (nu - h (x - x0)):
/// the same posterior as the batch form for diagonal noise. `each(S, nu)` receives every
/// update's innovation variance and innovation, in order (the RBPF's exact weight).
///
/// A filter with an ISB is updated in its seven-state form (assembled once for all rows).
#[inline]
pub fn sequential_update(
    s: &mut Ekf,
    obs: impl IntoIterator<Item = ScalarObs>,
    each: impl FnMut(f64, f64),
) {
    if s.isb.is_some() {
        return seven_states(s, |x, p| sequential(x, p, obs, each));
    }
    sequential(&mut s.x, &mut s.p, obs, each)
}

#[inline]
fn sequential<const N: usize>(
    xs: &mut SVector<f64, N>,
    p: &mut SMatrix<f64, N, N>,
    obs: impl IntoIterator<Item = ScalarObs>,
    mut each: impl FnMut(f64, f64),
) {
    let x0 = *xs;
    for o in obs {
        let x = &*xs;
        let mut lin = o.gx * (x[IX] - x0[IX]) + o.gy * (x[IY] - x0[IY]) + (x[IB] - x0[IB]);
        if N > IISB && o.isb != 0.0 {
            lin += o.isb * (x[IISB] - x0[IISB]);
        }
        let nu = o.nu_m - lin;
        let sv = joseph(xs, p, o.gx, o.gy, o.isb, nu, o.r_m2);
        each(sv, nu);
    }
}

/// Batch update with rows `h` (gx, gy and the ISB column, 1 for Galileo and 0 for GPS, per row;
/// clock column 1), innovations `nu` and diagonal
/// noise `r_m2`, through [`sequential_update`]. Returns false (state unchanged) if an
/// innovation variance is not positive and finite.
pub fn batch_update(s: &mut Ekf, rows: &[(f64, f64, f64)], nu: &[f64], r_m2: f64) -> bool {
    let mut next = *s;
    let mut ok = true;
    let obs = rows
        .iter()
        .zip(nu)
        .map(|(&(gx, gy, isb), &nu_m)| ScalarObs {
            gx,
            gy,
            nu_m,
            r_m2,
            isb,
        });
    sequential_update(&mut next, obs, |sv, _| ok &= sv.is_finite() && sv > 0.0);
    if ok {
        *s = next;
    }
    ok
}

/// Kalman update with a measurement of (vx, vy, clock drift) of covariance `r` (a Doppler
/// velocity fix, [`super::geom::VelocityFix`]), in the Joseph form. Returns the squared
/// Mahalanobis distance of the innovation, or `None` (state unchanged) where the innovation
/// covariance is not positive definite.
pub fn velocity_update(
    s: &mut Ekf,
    z: &nalgebra::Vector3<f64>,
    r: &nalgebra::Matrix3<f64>,
) -> Option<f64> {
    if s.isb.is_some() {
        return velocity_update_isb(s, z, r);
    }
    velocity(&mut s.x, &mut s.p, z, r)
}

#[cold]
#[inline(never)]
fn velocity_update_isb(
    s: &mut Ekf,
    z: &nalgebra::Vector3<f64>,
    r: &nalgebra::Matrix3<f64>,
) -> Option<f64> {
    let mut next = *s;
    let d2 = seven_states(&mut next, |x, p| velocity(x, p, z, r))?;
    *s = next;
    Some(d2)
}

/// The velocity update (Doppler fix of vx, vy and the clock drift) of an N-state form: the
/// six states, or seven with the inter-system bias.
#[inline(always)]
fn velocity<const N: usize>(
    xs: &mut SVector<f64, N>,
    p: &mut SMatrix<f64, N, N>,
    z: &nalgebra::Vector3<f64>,
    r: &nalgebra::Matrix3<f64>,
) -> Option<f64> {
    const IDX: [usize; 3] = [IVX, IVY, ID];
    let mut ph = SMatrix::<f64, N, 3>::zeros();
    for (c, &j) in IDX.iter().enumerate() {
        ph.set_column(c, &p.column(j));
    }
    let mut sm = *r;
    let mut nu = *z;
    for (a, &i) in IDX.iter().enumerate() {
        nu[a] -= xs[i];
        for (b, &j) in IDX.iter().enumerate() {
            sm[(a, b)] += p[(i, j)];
        }
    }
    let chol = sm.cholesky()?;
    let k = ph * chol.inverse();
    let d2 = nu.dot(&chol.solve(&nu));
    *xs += k * nu;
    // (I - K H) P (I - K H)^T + K R K^T.
    let mut ikh = SMatrix::<f64, N, N>::identity();
    for (c, &j) in IDX.iter().enumerate() {
        for i in 0..N {
            ikh[(i, j)] -= k[(i, c)];
        }
    }
    let n = ikh * *p * ikh.transpose() + k * r * k.transpose();
    *p = 0.5 * (n + n.transpose());
    Some(d2)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// GPS rows (ISB column 0) for [`batch_update`].
    fn gps_rows(rows: &[(f64, f64)]) -> Vec<(f64, f64, f64)> {
        rows.iter().map(|&(gx, gy)| (gx, gy, 0.0)).collect()
    }

    fn q() -> ProcessNoise {
        ProcessNoise {
            sigma_ax2_m2s4: 1.0,
            sigma_ay2_m2s4: 0.01,
            clock_random_walk_m2_per_s: 0.1,
            sigma_d2_m2s4: 1.0,
            min_heading_speed_mps: 0.5,
        }
    }

    #[test]
    fn predict_matches_hand_computed_a_p_at_plus_r() {
        let s = Ekf {
            x: State::from_column_slice(&[1.0, 2.0, 3.0, -1.0, 10.0, 0.5]),
            p: Cov::identity(),
            isb: None,
        };
        let dt = 0.1;
        // Heading along +x (vx = 2, vy = -1 is not axis aligned: use vy = 0 for the hand case).
        let mut s0 = s;
        s0.x[IVY] = 0.0;
        let n = predict(&s0, &q(), dt);
        assert!((n.x[IX] - 1.2).abs() < 1e-12 && (n.x[IB] - 10.05).abs() < 1e-12);
        // P_xx = 1 + dt^2 + sigma_ax^2 dt^4/4; P_x,vx = dt + sigma_ax^2 dt^3/2.
        assert!((n.p[(IX, IX)] - (1.0 + 0.01 + 0.0001 / 4.0)).abs() < 1e-12);
        assert!((n.p[(IX, IVX)] - (0.1 + 0.001 / 2.0)).abs() < 1e-12);
        assert!((n.p[(IY, IY)] - (1.0 + 0.01 + 0.01 * 0.0001 / 4.0)).abs() < 1e-12);
        // Clock: 1 + dt^2 + sigma_d^2 dt^4/4 + q_b dt.
        assert!((n.p[(IB, IB)] - (1.0 + 0.01 + 0.0001 / 4.0 + 0.01)).abs() < 1e-12);
        // Cross-heading noise: heading along +y swaps the roles of x and y.
        let r = process_noise(&q(), 0.0, 3.0, dt);
        assert!((r[(IX, IX)] - 0.01 * 0.0001 / 4.0).abs() < 1e-15);
        assert!((r[(IY, IY)] - 0.0001 / 4.0).abs() < 1e-15);
        // 45 degrees: off-diagonal (sax - say)/2 * dt^4/4.
        let r = process_noise(&q(), 1.0, 1.0, dt);
        assert!((r[(IX, IY)] - 0.99 / 2.0 * 0.0001 / 4.0).abs() < 1e-15);
    }

    /// The velocity gains the same variance over a second from ten predictions of 0.1 s as
    /// from one of 1 s, and so does the clock drift.
    #[test]
    fn velocity_diffusion_does_not_depend_on_the_epoch_interval() {
        let s0 = Ekf {
            x: State::from_column_slice(&[0.0, 3.0, 0.0, 4.0, 0.0, 0.0]),
            p: Cov::zeros(),
            isb: None,
        };
        let mut fine = s0;
        for _ in 0..10 {
            fine = predict(&fine, &q(), 0.1);
        }
        let coarse = predict(&s0, &q(), 1.0);
        for k in [IVX, IVY, ID] {
            let (a, b) = (fine.p[(k, k)], coarse.p[(k, k)]);
            assert!(
                (a - b).abs() < 1e-9 * b.abs().max(1.0),
                "state {k}: {a} vs {b}"
            );
        }
        // And it is sigma^2 x 0.1 s per second: along the heading (3, 4)/5, sigma_ax^2 = 1.
        let along = (9.0 * coarse.p[(IVX, IVX)]
            + 24.0 * coarse.p[(IVX, IVY)]
            + 16.0 * coarse.p[(IVY, IVY)])
            / 25.0;
        assert!((along - 0.1).abs() < 1e-12, "{along}");
    }

    /// The clock bias's random walk gains the same variance over a second whether it is
    /// predicted in ten steps of 0.1 s or one of 1 s (drift noise off: its kinematic terms
    /// are the paper's piecewise-constant discretisation, as the accelerations').
    #[test]
    fn clock_random_walk_does_not_depend_on_the_epoch_interval() {
        let q = ProcessNoise {
            sigma_d2_m2s4: 0.0,
            ..q()
        };
        let s0 = Ekf {
            x: State::zeros(),
            p: Cov::zeros(),
            isb: None,
        };
        let mut fine = s0;
        for _ in 0..10 {
            fine = predict(&fine, &q, 0.1);
        }
        let coarse = predict(&s0, &q, 1.0);
        let want = q.clock_random_walk_m2_per_s * 1.0;
        assert!((coarse.p[(IB, IB)] - want).abs() < 1e-15);
        assert!(
            (fine.p[(IB, IB)] - want).abs() < 1e-15,
            "{}",
            fine.p[(IB, IB)]
        );
    }

    #[test]
    fn scalar_update_matches_hand_computed_one_d_case() {
        // Only the clock is uncertain (variance 4), measurement noise 1, innovation 2:
        // K = 4/5, new clock = b + 1.6, new variance 4/5.
        let mut p = Cov::identity() * 1e-12;
        p[(IB, IB)] = 4.0;
        let mut s = Ekf {
            x: State::zeros(),
            p,
            isb: None,
        };
        let sv = scalar_update_joseph(&mut s, 0.0, 0.0, 2.0, 1.0);
        assert!((sv - 5.0).abs() < 1e-9);
        assert!((s.x[IB] - 1.6).abs() < 1e-9);
        assert!((s.p[(IB, IB)] - 0.8).abs() < 1e-9);
    }

    /// The batch posterior in information form: P' = (P^-1 + H^T H / r)^-1,
    /// x' = x + P' H^T nu / r.
    fn information_form(s: &Ekf, rows: &[(f64, f64)], nu: &[f64], r: f64) -> Ekf {
        let n = rows.len();
        let mut h = nalgebra::DMatrix::<f64>::zeros(n, 6);
        for (k, &(gx, gy)) in rows.iter().enumerate() {
            h[(k, IX)] = gx;
            h[(k, IY)] = gy;
            h[(k, IB)] = 1.0;
        }
        let p = nalgebra::DMatrix::from_column_slice(6, 6, s.p.as_slice());
        let info = p.try_inverse().unwrap() + h.transpose() * &h / r;
        let pn = info.try_inverse().unwrap();
        let dx = &pn * h.transpose() * nalgebra::DVector::from_column_slice(nu) / r;
        Ekf {
            x: s.x + State::from_column_slice(dx.as_slice()),
            p: Cov::from_column_slice(pn.as_slice()),
            isb: None,
        }
    }

    #[test]
    fn sequential_scalar_updates_equal_the_batch_posterior() {
        let mut p = Cov::identity() * 3.0;
        p[(IX, IY)] = 0.5;
        p[(IY, IX)] = 0.5;
        let s0 = Ekf {
            x: State::zeros(),
            p,
            isb: None,
        };
        let rows = [(0.3, -0.8), (-0.7, 0.1), (0.2, 0.6), (0.9, 0.3)];
        let nu = [1.0, -0.5, 0.25, 2.0];
        let want = information_form(&s0, &rows, &nu, 1.0);
        let mut b = s0;
        assert!(batch_update(&mut b, &gps_rows(&rows), &nu, 1.0));
        assert!((b.x - want.x).norm() < 1e-9, "{} vs {}", b.x, want.x);
        assert!((b.p - want.p).norm() < 1e-9);
    }

    /// An uninformative receiver clock (variance 1e16 m^2, a cold start) beside unit
    /// variances, four pseudo-ranges of variance 0.1 m^2: the short form P - p p^T / S cancels
    /// terms of 1e16 and leaves negative variances; the Joseph form stays positive definite
    /// and equals the information-form posterior.
    #[test]
    fn joseph_update_keeps_an_ill_conditioned_covariance_positive_definite() {
        let mut p = Cov::identity();
        p[(IB, IB)] = 1e16;
        let s0 = Ekf {
            x: State::zeros(),
            p,
            isb: None,
        };
        let rows = [(0.6, -0.5), (-0.7, 0.2), (0.1, 0.8), (0.5, 0.5)];
        let nu = [0.0; 4];
        let r = 0.1;
        // The case is ill-conditioned for the short form (what the RBPF used before).
        let mut short = s0.p;
        for &(gx, gy) in &rows {
            let ph: SVector<f64, 6> =
                short.column(IX) * gx + short.column(IY) * gy + short.column(IB);
            let sv = gx * ph[IX] + gy * ph[IY] + ph[IB] + r;
            short -= ph * ph.transpose() / sv;
        }
        assert!(
            (0..6).any(|i| short[(i, i)] < 0.0),
            "short form stayed positive: {short}"
        );
        let mut j = s0;
        assert!(batch_update(&mut j, &gps_rows(&rows), &nu, r));
        assert_eq!(j.p, j.p.transpose());
        assert!(j.p.cholesky().is_some(), "Joseph form lost PD: {}", j.p);
        let want = information_form(&s0, &rows, &nu, r);
        assert!((j.p - want.p).norm() < 1e-9, "{} vs {}", j.p, want.p);
    }

    /// The velocity update is the Kalman update of a 3-D measurement of (vx, vy, drift): the
    /// same posterior as the information form, and a covariance that stays symmetric
    /// positive definite.
    #[test]
    fn velocity_update_matches_the_information_form() {
        use nalgebra::{Matrix3, SMatrix, Vector3};
        let mut s = Ekf {
            x: State::from_column_slice(&[1.0, 10.0, -2.0, 3.0, 50.0, 0.4]),
            p: Cov::identity() * 0.5,
            isb: None,
        };
        s.p[(IX, IVX)] = 0.2;
        s.p[(IVX, IX)] = 0.2;
        s.p[(IVY, ID)] = -0.1;
        s.p[(ID, IVY)] = -0.1;
        s.p[(IVX, IVX)] = 4.0;
        let z = Vector3::new(11.0, 2.5, 0.0);
        let r = Matrix3::new(0.04, 0.01, 0.0, 0.01, 0.05, 0.002, 0.0, 0.002, 0.03);
        let mut h = SMatrix::<f64, 3, 6>::zeros();
        h[(0, IVX)] = 1.0;
        h[(1, IVY)] = 1.0;
        h[(2, ID)] = 1.0;
        let rinv = r.try_inverse().unwrap();
        let info = s.p.try_inverse().unwrap() + h.transpose() * rinv * h;
        let p_want = info.try_inverse().unwrap();
        let x_want = p_want * (s.p.try_inverse().unwrap() * s.x + h.transpose() * rinv * z);
        let mut got = s;
        let d2 = velocity_update(&mut got, &z, &r).unwrap();
        assert!(
            (got.x - x_want).abs().max() < 1e-9,
            "{:?} vs {:?}",
            got.x,
            x_want
        );
        assert!((got.p - p_want).abs().max() < 1e-9);
        assert_eq!(got.p, got.p.transpose());
        assert!(got.p.cholesky().is_some());
        let nu = z - h * s.x;
        let sm = h * s.p * h.transpose() + r;
        let want_d2 = (nu.transpose() * sm.try_inverse().unwrap() * nu)[0];
        assert!((d2 - want_d2).abs() < 1e-9);
    }
}
