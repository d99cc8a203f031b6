//! Stabilisation regimes: equilibria of (1.4) on which the axis `z` follows the averaged field
//! cone (type 1) or leads it (type 2), for `phi0 = n pi` and `phi0 = (2n+1) pi / 2`.
//!
//! # The conditions
//! At `rho0 = nu - I`, `theta0 = nu`, `Sigma0 = 3 pi / 2`, `kappa0 = 3 pi / 2` (type 1) or
//! `pi / 2` (type 2), `phi0 in {0, pi/2}`, the force function is even in the deviations of
//! `(Sigma, kappa, phi)` from their regime values (with `delta2 = 0` for `phi0 = 0`,
//! `delta3 = 0` for `phi0 = pi/2`), so `U_Sigma = U_kappa = U_phi = 0` there automatically. The
//! remaining equations of (1.4) are, exactly:
//!
//! - `Sigma' = 0`:  `U_rho = 0`, i.e. `W_rho = 0` (linear in the `delta_i`, free of `eps`);
//! - `phi' = 0`:    `L0^2 sin theta0 cos theta0 (1/C - sin^2 phi0/A - cos^2 phi0/B) + U_theta = 0`;
//! - `kappa' = 0`:  then equivalent to `L0` given by (2.1).
//!
//! To leading order in `eps = (A-C)/A`, `L0 = 2 omega0 A` and the second condition becomes
//! `W_theta + (32/3)(1 - delta1 cos^2 phi0) sin theta0 cos theta0 = 0`: linear too. Halved, the
//! two conditions are the printed linear systems (2.3), (2.4), (2.5) (whose first `delta4` is
//! `delta1`) and (2.6), with `p = delta3 cos phi0` (resp. `delta2 sin phi0`).
//!
//! [`leading_order_regime`] solves those linear systems (Cramer's rule on certified enclosures);
//! [`regime`] solves the exact conditions for a given `eps != 0` (with `A = 1`, `omega0 = 1`):
//! `delta4` is eliminated exactly through `W_rho = 0`, and the root `delta1` of the scalar
//! condition `phi' = 0` nearest to the leading-order value is *certified* by a sign change of its
//! interval enclosure at the two ends of a bracket (intermediate value theorem).

use super::force::{idx, rhs, scaled_force_gradient, ModelParams};
use super::geometry::{geometry, Geometry};
use super::MagneticError;
use crate::interval::Interval;
use std::fmt;
use std::str::FromStr;

/// The four families of regimes, named by the paper's linear system.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum System {
    /// (2.3): type 1 (`kappa0 = 3pi/2`), `phi0 = n pi`, `delta2 = 0`, `p = delta3 cos phi0`.
    S23,
    /// (2.4): type 1, `phi0 = (2n+1) pi/2`, `delta3 = 0`, `p = delta2 sin phi0`.
    S24,
    /// (2.5): type 2 (`kappa0 = pi/2`), `phi0 = n pi`, `delta2 = 0`, `p = delta3 cos phi0`.
    S25,
    /// (2.6): type 2, `phi0 = (2n+1) pi/2`, `delta3 = 0`, `p = delta2 sin phi0`.
    S26,
}

impl System {
    /// All four systems.
    pub const ALL: [System; 4] = [System::S23, System::S24, System::S25, System::S26];

    /// The paper's name, `"2.3"` .. `"2.6"`.
    pub fn name(&self) -> &'static str {
        match self {
            System::S23 => "2.3",
            System::S24 => "2.4",
            System::S25 => "2.5",
            System::S26 => "2.6",
        }
    }

    /// Type 1 (the axis follows the field) or type 2 (leads it).
    pub fn regime_type(&self) -> u8 {
        match self {
            System::S23 | System::S24 => 1,
            System::S25 | System::S26 => 2,
        }
    }

    /// Whether `phi0 = n pi` (else `(2n+1) pi / 2`).
    pub fn phi_n_pi(&self) -> bool {
        matches!(self, System::S23 | System::S25)
    }

    /// `kappa0`: `3 pi / 2` for type 1, `pi / 2` for type 2 (enclosure).
    pub fn kappa0(&self) -> Interval {
        if self.regime_type() == 1 {
            Interval::half_pi() * Interval::point(3.0)
        } else {
            Interval::half_pi()
        }
    }

    /// `Sigma0 = 3 pi / 2` (enclosure).
    pub fn sigma0(&self) -> Interval {
        Interval::half_pi() * Interval::point(3.0)
    }

    /// `phi0`: `0` for `n pi` (n = 0 taken; other n flip the sign of `p`), `pi / 2` otherwise.
    pub fn phi0(&self) -> Interval {
        if self.phi_n_pi() {
            Interval::point(0.0)
        } else {
            Interval::half_pi()
        }
    }

    /// `[delta2, delta3]` of the family for the parameter `p` (at `n = 0`).
    pub fn delta23(&self, p: f64) -> [f64; 2] {
        if self.phi_n_pi() {
            [0.0, p]
        } else {
            [p, 0.0]
        }
    }
}

impl fmt::Display for System {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for System {
    type Err = MagneticError;
    fn from_str(s: &str) -> Result<System, MagneticError> {
        match s.trim() {
            "2.3" => Ok(System::S23),
            "2.4" => Ok(System::S24),
            "2.5" => Ok(System::S25),
            "2.6" => Ok(System::S26),
            other => Err(MagneticError::UnknownSystem {
                value: other.to_string(),
            }),
        }
    }
}

/// A linear equation `c[0] delta1 + c[1] delta4 + c[2] p + c[3] = 0` (coefficient enclosures).
pub type LinearEquation = [Interval; 4];

/// The trigonometric values at a regime that the printed systems use.
struct Trig {
    sr: Interval,
    cr: Interval,
    st: Interval,
    ct: Interval,
    si: Interval,
    ci: Interval,
    c2r: Interval,
    c2t: Interval,
}

fn trig(g: &Geometry) -> Trig {
    let two = Interval::point(2.0);
    Trig {
        sr: g.rho0.sin(),
        cr: g.rho0.cos(),
        st: g.theta0.sin(),
        ct: g.theta0.cos(),
        si: g.sin_i,
        ci: g.cos_i,
        c2r: (two * g.rho0).cos(),
        c2t: (two * g.theta0).cos(),
    }
}

/// The paper's printed linear system for the family at the given geometry, with (2.5)'s
/// misprinted first `delta4` read as `delta1`. Returns the two equations as coefficient vectors
/// `(delta1, delta4, p, 1)`.
pub fn printed_system(system: System, g: &Geometry) -> [LinearEquation; 2] {
    let t = trig(g);
    let (sr, cr, st, ct, si, ci) = (t.sr, t.cr, t.st, t.ct, t.si, t.ci);
    let one = Interval::point(1.0);
    let three = Interval::point(3.0);
    let q34 = Interval::ratio(3, 4);
    let half = Interval::ratio(1, 2);
    let q163 = Interval::ratio(16, 3);
    let opc = one + cr;
    let sc = st * ct;
    let a = sr * cr * (three * ct.sqr() - one); // sin rho cos rho (3 cos^2 theta - 1)
    let b = sc * (cr + t.c2r); // sin theta cos theta (cos rho + cos 2rho)
    let c = sc * (one - three * cr.sqr()); // sin theta cos theta (1 - 3 cos^2 rho)
    let d = t.c2t * sr * opc; // cos 2theta sin rho (1 + cos rho)
    let zero = Interval::point(0.0);
    match system {
        System::S23 => [
            [
                sr * cr * (three * st.sqr() - one) - b,
                -q34 * si * st * sr + half * si * cr * ct - ci * sr * ct,
                q34 * si * sr * ct + half * si * cr * st - ci * sr * st,
                a + b,
            ],
            [
                d - c + q163 * sc,
                -q34 * si * opc * ct + half * si * sr * st + ci * cr * st,
                -q34 * si * opc * st - half * si * sr * ct - ci * cr * ct,
                c - d - q163 * sc,
            ],
        ],
        System::S24 => [
            [
                -(sr * cr),
                -q34 * si * sr * st + half * si * cr * ct - ci * ct * sr,
                q34 * si * sr * ct + half * si * cr * st - ci * st * sr,
                a + b,
            ],
            [
                zero,
                -q34 * si * opc * ct + half * si * sr * st + ci * st * cr,
                -q34 * si * opc * st - half * si * sr * ct - ci * ct * cr,
                c - d - q163 * sc,
            ],
        ],
        System::S25 => [
            [
                sr * cr * (three * st.sqr() - one) + b,
                q34 * si * sr * st + half * si * cr * ct - ci * ct * sr,
                -q34 * si * sr * ct + half * si * cr * st - ci * st * sr,
                a - b,
            ],
            [
                c + d - q163 * sc,
                -(q34 * si * ct * opc + half * si * sr * st + ci * cr * st),
                -q34 * si * st * opc + half * si * sr * ct + ci * cr * ct,
                -c - d + q163 * sc,
            ],
        ],
        System::S26 => [
            [
                -(sr * cr),
                q34 * si * sr * st + half * si * cr * ct - ci * ct * sr,
                -q34 * si * sr * ct + half * si * cr * st - ci * st * sr,
                a - b,
            ],
            [
                zero,
                -(q34 * si * opc * ct + half * si * sr * st + ci * st * cr),
                -q34 * si * opc * st + half * si * sr * ct + ci * ct * cr,
                -c - d + q163 * sc,
            ],
        ],
    }
}

/// Model parameters of a regime family at geometry `g` (with `A = 1`, `omega0 = 1`).
pub fn model_params(
    system: System,
    g: &Geometry,
    p: f64,
    delta1: Interval,
    delta4: Interval,
    eps: f64,
) -> ModelParams {
    let [d2, d3] = system.delta23(p);
    ModelParams {
        sin_i: g.sin_i,
        cos_i: g.cos_i,
        delta: [delta1, Interval::point(d2), Interval::point(d3), delta4],
        eps: Interval::point(eps),
        a: Interval::point(1.0),
        omega0: Interval::point(1.0),
    }
}

/// The regime angles `[rho0, Sigma0, theta0, kappa0, phi0]`.
pub fn regime_angles(system: System, g: &Geometry) -> [Interval; 5] {
    [
        g.rho0,
        system.sigma0(),
        g.theta0,
        system.kappa0(),
        system.phi0(),
    ]
}

/// The two leading-order regime conditions derived from the force function itself (not from
/// the printed systems): `E1 = W_rho / 2` and
/// `E2 = -(W_theta + (32/3)(1 - delta1 cos^2 phi0) sin theta0 cos theta0) / 2`, at the regime
/// angles, for the given `delta1`, `delta4`, `p`.
pub fn derived_conditions(
    system: System,
    g: &Geometry,
    p: f64,
    delta1: Interval,
    delta4: Interval,
) -> [Interval; 2] {
    let prm = model_params(system, g, p, delta1, delta4, 0.0);
    let ang = regime_angles(system, g);
    let (_, grad) = scaled_force_gradient(&prm, &ang);
    let half = Interval::ratio(1, 2);
    let cos2phi = if system.phi_n_pi() {
        Interval::point(1.0)
    } else {
        Interval::point(0.0)
    };
    let sc = g.theta0.sin() * g.theta0.cos();
    let e2 = -(half
        * (grad[2] + Interval::ratio(32, 3) * (Interval::point(1.0) - delta1 * cos2phi) * sc));
    [half * grad[0], e2]
}

/// The derived conditions as linear equations (coefficients by evaluation at basis points:
/// exact because the conditions are affine in `delta1`, `delta4`, `p`).
pub fn derived_system(system: System, g: &Geometry) -> [LinearEquation; 2] {
    let z = Interval::point(0.0);
    let o = Interval::point(1.0);
    let e00 = derived_conditions(system, g, 0.0, z, z);
    let e10 = derived_conditions(system, g, 0.0, o, z);
    let e01 = derived_conditions(system, g, 0.0, z, o);
    let ep = derived_conditions(system, g, 1.0, z, z);
    std::array::from_fn(|k| [e10[k] - e00[k], e01[k] - e00[k], ep[k] - e00[k], e00[k]])
}

/// A stabilisation regime: the parameters `delta1 .. delta4` and the equilibrium state.
#[derive(Clone, Debug, PartialEq)]
pub struct Regime {
    /// The family.
    pub system: System,
    /// The geometry at the inclination.
    pub geometry: Geometry,
    /// The family parameter `p` (`delta3 cos phi0` or `delta2 sin phi0`).
    pub p: f64,
    /// `eps = (A - C)/A`; `0` for the leading-order regime.
    pub eps: f64,
    /// Enclosures of `[delta1, delta2, delta3, delta4]`.
    pub delta: [Interval; 4],
    /// The equilibrium state `[rho0, Sigma0, L0, theta0, kappa0, phi0]` (with `A = 1`,
    /// `omega0 = 1`; `L0` from (2.1), `= 2` at leading order).
    pub state: [Interval; 6],
}

impl Regime {
    /// The model parameters (`A = 1`, `omega0 = 1`).
    pub fn params(&self) -> ModelParams {
        model_params(
            self.system,
            &self.geometry,
            self.p,
            self.delta[0],
            self.delta[3],
            self.eps,
        )
    }

    /// `delta1` enclosure.
    pub fn delta1(&self) -> Interval {
        self.delta[0]
    }

    /// `delta4` enclosure.
    pub fn delta4(&self) -> Interval {
        self.delta[3]
    }

    /// `L0` enclosure.
    pub fn l0(&self) -> Interval {
        self.state[idx::L]
    }
}

/// `L0` from (2.1): `2 omega0 / [sin^2 theta0 (sin^2 phi0 / A + cos^2 phi0 / B) + cos^2 theta0 / C]`.
pub fn l0(prm: &ModelParams, theta0: Interval, phi0: Interval) -> Interval {
    let (a, b, c) = prm.moments::<Interval>();
    let den =
        theta0.sin().sqr() * (phi0.sin().sqr() / a + phi0.cos().sqr() / b) + theta0.cos().sqr() / c;
    Interval::point(2.0) * prm.omega0 / den
}

fn solve_2x2(eqs: &[LinearEquation; 2], p: f64) -> Result<(Interval, Interval), MagneticError> {
    let pi = Interval::point(p);
    let [e1, e2] = eqs;
    let det = e1[0] * e2[1] - e1[1] * e2[0];
    if det.sign().is_none() || det.sign() == Some(0) {
        return Err(MagneticError::NoRegime {
            reason: "the linear system for (delta1, delta4) is singular or its determinant's \
                     sign is undecided at this precision",
        });
    }
    let r1 = -(e1[2] * pi + e1[3]);
    let r2 = -(e2[2] * pi + e2[3]);
    let d1 = (r1 * e2[1] - e1[1] * r2) / det;
    let d4 = (e1[0] * r2 - r1 * e2[0]) / det;
    Ok((d1, d4))
}

fn state_of(system: System, g: &Geometry, l: Interval) -> [Interval; 6] {
    [
        g.rho0,
        system.sigma0(),
        l,
        g.theta0,
        system.kappa0(),
        system.phi0(),
    ]
}

/// The leading-order regime (`eps -> 0`): the printed linear system solved for
/// `(delta1, delta4)` by Cramer's rule on enclosures.
///
/// ```
/// use resultant_toolkit::magnetic::{leading_order_regime, System};
/// let r = leading_order_regime(System::S23, 45.0, 0.0).unwrap();
/// // enclosures a few thousand ulps wide (relative width ~5e-13 for delta4 ~ -2.33)
/// assert!(r.delta1().width() < 1e-11 && r.delta4().width() < 1e-11);
/// ```
pub fn leading_order_regime(system: System, i_deg: f64, p: f64) -> Result<Regime, MagneticError> {
    check_p(p)?;
    let g = geometry(i_deg)?;
    let (d1, d4) = solve_2x2(&printed_system(system, &g), p)?;
    let [d2, d3] = system.delta23(p);
    Ok(Regime {
        system,
        geometry: g,
        p,
        eps: 0.0,
        delta: [d1, Interval::point(d2), Interval::point(d3), d4],
        state: state_of(system, &g, Interval::point(2.0)),
    })
}

fn check_p(p: f64) -> Result<(), MagneticError> {
    if !p.is_finite() {
        return Err(MagneticError::Parameter {
            name: "p",
            value: p,
            reason: "must be finite",
        });
    }
    Ok(())
}

/// Largest |eps| accepted: the averaged model assumes a nearly spherical body.
pub const MAX_EPS: f64 = 0.5;

/// The exact regime of (1.4) for `eps = (A - C)/A != 0` (with `A = 1`, `omega0 = 1`):
/// `delta1` is a certified enclosure of a root of the exact condition `phi' = 0` (the one found
/// nearest to the leading-order value), `delta4` follows exactly from `W_rho = 0`, `L0` from (2.1).
/// `eps = 0` returns [`leading_order_regime`].
///
/// Every component of the right-hand side of (1.4) then contains `0` at the returned state (the
/// tests check it).
pub fn regime(system: System, i_deg: f64, p: f64, eps: f64) -> Result<Regime, MagneticError> {
    if !(eps.is_finite() && eps.abs() <= MAX_EPS) {
        return Err(MagneticError::Parameter {
            name: "eps",
            value: eps,
            reason: "(A - C)/A must be finite with |eps| <= 0.5 (nearly spherical body)",
        });
    }
    let lead = leading_order_regime(system, i_deg, p)?;
    if eps == 0.0 {
        return Ok(lead);
    }
    let g = lead.geometry;
    let [e1, _] = derived_system(system, &g);
    if e1[1].sign().is_none() || e1[1].sign() == Some(0) {
        return Err(MagneticError::NoRegime {
            reason: "W_rho does not determine delta4 (its coefficient's sign is undecided)",
        });
    }
    let pi = Interval::point(p);
    let delta4_of = |d1: Interval| -(e1[0] * d1 + e1[2] * pi + e1[3]) / e1[1];
    let phi_residual = |d1: Interval| -> Interval {
        let prm = model_params(system, &g, p, d1, delta4_of(d1), eps);
        let l = l0(&prm, g.theta0, system.phi0());
        let x = state_of(system, &g, l);
        rhs(&prm, &x)[idx::PHI]
    };
    let d1 = certify_root(&phi_residual, lead.delta1().mid())?;
    let d4 = delta4_of(d1);
    let prm = model_params(system, &g, p, d1, d4, eps);
    check_physical(&prm)?;
    let l = l0(&prm, g.theta0, system.phi0());
    let [d2, d3] = system.delta23(p);
    Ok(Regime {
        system,
        geometry: g,
        p,
        eps,
        delta: [d1, Interval::point(d2), Interval::point(d3), d4],
        state: state_of(system, &g, l),
    })
}

/// Certifies that the moments `A = 1`, `B = 1 - delta1 eps`, `C = 1 - eps` are those of a body:
/// positive and satisfying the triangle inequalities strictly (roughly `|delta1 eps| < 1`; the
/// paper's (2.4) at `p = +-5, +-10` has `|delta1| >= 120`, hence `|eps| < 1/120` there).
fn check_physical(prm: &ModelParams) -> Result<(), MagneticError> {
    let (a, b, c) = prm.moments::<Interval>();
    let tests = [b, c, b + c - a, a + c - b, a + b - c];
    if tests.iter().all(|t| t.is_positive()) {
        Ok(())
    } else if tests.iter().any(|t| t.hi <= 0.0) {
        Err(MagneticError::NoRegime {
            reason: NONPHYSICAL,
        })
    } else {
        Err(MagneticError::Undecided {
            what: "whether the moments of inertia of the regime are physical (a triangle \
                   inequality or B > 0 straddles its boundary)",
        })
    }
}

/// The reason of [`MagneticError::NoRegime`] when the moments are certified non-physical (the
/// only certified absence of a regime used by the interval search).
pub const NONPHYSICAL: &str = "the regime needs moments of inertia that are not physical for \
                               this eps (B = A (1 - delta1 eps) <= 0 or a triangle inequality \
                               fails)";

/// A float root estimate by the secant method from `x0` (no guarantee; only a starting point
/// for the certified bracketing). `None` if it does not settle.
fn secant(g: &dyn Fn(f64) -> f64, x0: f64, scale: f64) -> Option<f64> {
    let (mut a, mut b) = (x0, x0 + 1e-4 * scale);
    let (mut ga, mut gb) = (g(a), g(b));
    for _ in 0..40 {
        if !(ga.is_finite() && gb.is_finite()) || gb == ga {
            return None;
        }
        let c = b - gb * (b - a) / (gb - ga);
        if !c.is_finite() || (c - x0).abs() > 1e4 * scale {
            return None;
        }
        if (c - b).abs() <= 1e-15 * scale {
            return Some(c);
        }
        (a, ga) = (b, gb);
        b = c;
        gb = g(b);
    }
    None
}

/// Finds a bracket `[a, b]` around `x0` on whose ends the interval enclosure of `f` has
/// certified opposite signs, and shrinks it by bisection. Returns the bracket (it contains a
/// root of `f` by the intermediate value theorem, `f` being continuous there).
fn certify_root(f: &dyn Fn(Interval) -> Interval, x0: f64) -> Result<Interval, MagneticError> {
    let sign_at = |x: f64| f(Interval::point(x)).sign();
    let scale = x0.abs().max(1.0);
    // a float estimate first (secant on the midpoints), then a certified bracket around it
    let x0 = secant(&|x| f(Interval::point(x)).mid(), x0, scale).unwrap_or(x0);
    let mut h = 1e-14 * scale;
    let mut bracket = None;
    for _ in 0..80 {
        let (a, b) = (x0 - h, x0 + h);
        match (sign_at(a), sign_at(b)) {
            (Some(sa), Some(sb)) if sa != 0 && sb != 0 && sa != sb => {
                bracket = Some((a, b, sa));
                break;
            }
            _ => h *= 2.0,
        }
        if h > 1e4 * scale {
            break;
        }
    }
    let (mut a, mut b, sa) = bracket.ok_or(MagneticError::NoRegime {
        reason: "no certified sign change of the exact phi' condition near the leading-order \
                 delta1",
    })?;
    for _ in 0..200 {
        let m = 0.5 * a + 0.5 * b;
        if m <= a || m >= b {
            break;
        }
        match sign_at(m) {
            Some(s) if s == sa => a = m,
            Some(s) if s == -sa => b = m,
            _ => break,
        }
    }
    Ok(Interval { lo: a, hi: b })
}

/// The polar orbit (`I = 90 deg`): there `rho0 = 0` and `Sigma` is undefined; in the variables
/// `rho1, Sigma1` of (2.7)-(2.8) the regimes `rho1 = pi/2, Sigma1 = 3pi/2, theta0 = pi/2,
/// kappa0 = 3pi/2` (type 1) or `pi/2` (type 2) exist **iff** `delta2 = delta3 = 0`, for any
/// `delta1`, `delta4`. Returns `Ok(())` when the family parameter allows the polar regime
/// (`p = 0`), and the reason otherwise.
pub fn polar_regime_exists(system: System, p: f64) -> Result<(), MagneticError> {
    let _ = system;
    check_p(p)?;
    if p == 0.0 {
        Ok(())
    } else {
        Err(MagneticError::NoRegime {
            reason: "on a polar orbit the regimes exist only with delta2 = delta3 = 0 (p = 0)",
        })
    }
}
