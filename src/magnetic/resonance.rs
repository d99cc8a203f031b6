//! The resonance parameter `beta` of (3.4) and the width of the resonance zone.
//!
//! Along `kappa` alone (the other angles at their regime values, `Sigma0 = 3pi/2`) the scaled
//! force function is `W = (beta / 2) sin kappa + const`, so with `L - L0 ~ A omega0 dkappa/du`
//! the pendulum (3.4) `kappa'' + 3 (C - A) / (16 A) beta cos kappa = 0` follows, with
//!
//! ```text
//! phi0 = n pi:        beta = [1 + cos(nu - I)] [2 sin(nu - I)(delta1 - 1) sin 2nu
//!                              + 3 (delta3 cos nu cos phi0 - delta4 sin nu) sin I]
//! phi0 = (2n+1) pi/2: beta = [1 + cos(nu - I)] [-2 sin(nu - I) sin 2nu
//!                              + 3 (delta2 cos nu sin phi0 - delta4 sin nu) sin I]
//! ```
//!
//! (printed with `delta2` in the first line: a misprint, the `phi0 = n pi` families have
//! `delta2 = 0`; the tests derive `beta` from `W` and confirm `delta3`). The separatrix bounds the
//! resonance zone `2 |L - L0| <= omega0 A (3 |C - A| |beta| / A)^(1/2)` (printed with `beta` in
//! the denominator: a misprint, the pendulum's frequency is proportional to `sqrt|beta|`).

use super::regimes::Regime;
use crate::interval::Interval;

/// `beta` at a regime (enclosure), by the formula above with `p = delta3 cos phi0`
/// (resp. `delta2 sin phi0`).
pub fn beta(regime: &Regime) -> Interval {
    let g = &regime.geometry;
    let one = Interval::point(1.0);
    let two = Interval::point(2.0);
    let three = Interval::point(3.0);
    let nu = g.nu;
    let rho = g.rho0;
    let p = Interval::point(regime.p);
    let d4 = regime.delta4();
    let first = if regime.system.phi_n_pi() {
        two * rho.sin() * (regime.delta1() - one) * (two * nu).sin()
    } else {
        -(two * rho.sin() * (two * nu).sin())
    };
    (one + rho.cos()) * (first + three * (p * nu.cos() - d4 * nu.sin()) * g.sin_i)
}

/// The full width `2 max |L - L0|` of the resonance zone, `omega0 A (3 |eps| |beta|)^(1/2)`
/// with `eps = (A - C)/A` (enclosure, in units of `omega0 A`).
pub fn resonance_width(beta: Interval, eps: f64) -> Interval {
    let v = Interval::point(3.0) * Interval::point(eps.abs()) * beta.abs();
    v.sqrt().unwrap_or(Interval::point(0.0))
}
