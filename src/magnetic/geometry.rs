//! The averaged dipole field (0.3) and its cone: the half-angle `nu(I)` and the regime angles
//! `rho0 = nu - I`, `theta0 = nu`.
//!
//! Averaging the dipole field (0.2) over the Earth's rotation gives (0.3):
//! `<H> = mu_e r^-3 cos(delta) (-3/2 sin 2I sin^2 u, 1 - 3 sin^2 I sin^2 u, -3/2 sin I sin 2u)`
//! in the axes `X1 Y1 Z1`. Its hodograph lies on a cone of half-angle `nu` about the orbit normal
//! with `tan nu = (3/2) sin 2I / (1 - 3 sin^2 I + sqrt(1 + 3 sin^2 I))`, equivalently
//! `nu = (I + atan(2 tan I)) / 2` for `0 <= I < 90 deg` (both are evaluated, and compared in the
//! tests).

use super::MagneticError;
use crate::interval::Interval;

/// Enclosures of the inclination and the cone angles for one orbit inclination.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Geometry {
    /// The inclination in degrees, as given.
    pub i_deg: f64,
    /// The inclination `I` in radians (enclosure of `i_deg * pi / 180`).
    pub i: Interval,
    /// `sin I`.
    pub sin_i: Interval,
    /// `cos I`.
    pub cos_i: Interval,
    /// The cone half-angle `nu = (I + atan(2 tan I)) / 2` (radians).
    pub nu: Interval,
    /// `rho0 = nu - I`.
    pub rho0: Interval,
    /// `theta0 = nu`.
    pub theta0: Interval,
}

/// The inclination in radians: an enclosure of `deg * pi / 180`.
pub fn deg_to_rad(deg: f64) -> Interval {
    Interval::point(deg) * Interval::pi() / Interval::point(180.0)
}

/// An enclosure of the cone half-angle `nu(I) = (I + atan(2 tan I)) / 2` (radians) for an
/// inclination `0 < I < 90` degrees.
///
/// ```
/// use resultant_toolkit::magnetic::nu_deg;
/// // nu(45 deg) = (45 + atan(2) in degrees) / 2 = 54.217...
/// let nu = nu_deg(45.0).unwrap();
/// assert!((nu.mid() - 54.217474411461).abs() < 1e-9 && nu.width() < 1e-12);
/// ```
pub fn nu(i_deg: f64) -> Result<Interval, MagneticError> {
    check_inclination(i_deg)?;
    let i = deg_to_rad(i_deg);
    let t = (Interval::point(2.0) * i.tan()).atan();
    Ok((i + t) / Interval::point(2.0))
}

/// `nu(I)` in degrees (enclosure).
pub fn nu_deg(i_deg: f64) -> Result<Interval, MagneticError> {
    Ok(nu(i_deg)? * Interval::point(180.0) / Interval::pi())
}

/// `tan nu` by the paper's printed formula
/// `(3/2) sin 2I / (1 - 3 sin^2 I + sqrt(1 + 3 sin^2 I))` (enclosure; a twin of [`nu`]).
pub fn tan_nu_printed(i_deg: f64) -> Result<Interval, MagneticError> {
    check_inclination(i_deg)?;
    let i = deg_to_rad(i_deg);
    let s2 = i.sin().sqr();
    let three = Interval::point(3.0);
    let den = Interval::point(1.0) - three * s2
        + (Interval::point(1.0) + three * s2)
            .sqrt()
            .ok_or(MagneticError::Undecided {
                what: "sqrt(1 + 3 sin^2 I)",
            })?;
    Ok(Interval::ratio(3, 2) * (Interval::point(2.0) * i).sin() / den)
}

fn check_inclination(i_deg: f64) -> Result<(), MagneticError> {
    if !(i_deg.is_finite() && i_deg > 0.0 && i_deg < 90.0) {
        return Err(MagneticError::Inclination {
            value: i_deg,
            reason: "the non-polar regimes need 0 < I < 90 degrees (I = 90 is the polar case)",
        });
    }
    Ok(())
}

/// The geometry of the regimes at inclination `i_deg` (`0 < I < 90`).
pub fn geometry(i_deg: f64) -> Result<Geometry, MagneticError> {
    let nu = nu(i_deg)?;
    let i = deg_to_rad(i_deg);
    Ok(Geometry {
        i_deg,
        i,
        sin_i: i.sin(),
        cos_i: i.cos(),
        nu,
        rho0: nu - i,
        theta0: nu,
    })
}

/// The averaged field (0.3) divided by `mu_e r^-3 cos(delta)`, in the axes `X1 Y1 Z1`, at
/// argument of latitude `u` (radians, `f64`; a float evaluation used for plots and tests).
pub fn averaged_field(i_rad: f64, u: f64) -> [f64; 3] {
    let si = i_rad.sin();
    let su = u.sin();
    [
        -1.5 * (2.0 * i_rad).sin() * su * su,
        1.0 - 3.0 * si * si * su * su,
        -1.5 * si * (2.0 * u).sin(),
    ]
}
