//! Attitude conventions and initial conditions for a simulator in a solve report (issue 21):
//! [`apply_conventions`] re-expresses every orientation relative to a named orbital frame
//! ([`super::frames`]) with the chosen quaternion order and Euler angles; [`apply_export`]
//! adds, per orientation, the state a simulator starts from on a circular Earth orbit
//! (`solve --export`):
//!
//! ```text
//! "export": {"frame": "lvlh", "quaternion": [..], "omega_body_rad_s": [..],
//!            "rotor_momentum_Nms": [..], "orbit_rate_rad_s": "..", "quaternion_inertial": [..]}
//! ```
//!
//! # The physics
//!
//! At a relative equilibrium the body turns with the orbital frame: its inertial angular
//! velocity is `omega beta` (body frame, rad/s) and the rotor's angular momentum is `omega k`
//! (`k = K / omega` in the units of `J`: kg m^2 gives N m s). The orbit rate `omega` of a
//! circular orbit of radius `r` is `sqrt(mu / r^3)` with `mu = 398600.4418 km^3/s^2`; from an
//! altitude `h`, `r = R_E + h` with `R_E = 6378.137 km`. From an inertial state `(r, v)` the
//! orbital frame is `gamma = r/|r|`, `beta = h/|h|` (`h = r x v`), `alpha = beta x gamma`,
//! and `omega = |h| / |r|^2`, the rate at which that frame turns; the state must be circular
//! to [`MAX_ECCENTRICITY`] (the equilibria are those of a circular orbit).
//!
//! # Guarantee
//!
//! Every decimal is certified from an enclosure: `omega` is enclosed exactly (a rational, or a
//! square root on the grid `2^-bits`), products with the solution's enclosures of `beta` and
//! `k` are exact rational interval arithmetic, and the inertial quaternion is Shepperd's
//! method on the enclosure of `C_BN = C_B,vnc C_vnc,N`. A value its enclosure cannot certify to
//! the requested digits is printed with fewer ([`crate::exact::decimal_of_enclosure`]).

use super::frame::{icross, idot, iquaternion, round_out3, IVec3};
use super::frames::{
    dcm_from_axes, decimal_of_interval, euler_angles_deg, frame_quaternion, negate_decimal,
    Conventions, FrameOptions, OrbitalFrame, QuaternionOrder,
};
use super::report::{ExportReport, SolveReport};
use super::solution::Solution;
use crate::exact::decimal_of_enclosure as decimal;
use crate::exact::{parse_number, rational_to_f64_nearest, Rational, RationalInterval};

/// The Earth's gravitational parameter, km^3/s^2 (as a decimal, taken exactly).
pub const MU_EARTH_KM3_S2: &str = "398600.4418";
/// The Earth's equatorial radius, km.
pub const EARTH_RADIUS_KM: &str = "6378.137";
/// The largest eccentricity of `(r, v)` accepted by [`Orbit::from_state`].
pub const MAX_ECCENTRICITY: f64 = 1e-3;

/// A bad input of the export, naming the option.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("--{field}: {reason}")]
pub struct ExportError {
    /// The option: `mean-motion`, `altitude-km`, `r`, `v`, `export`.
    pub field: &'static str,
    /// Why it is rejected.
    pub reason: String,
}

fn bad(field: &'static str, reason: impl Into<String>) -> ExportError {
    ExportError {
        field,
        reason: reason.into(),
    }
}

/// The circular orbit of an export: its rate and, from an inertial state, the orbital axes in
/// inertial coordinates.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Orbit {
    /// An enclosure of the orbit rate `omega`, rad/s.
    pub rate: RationalInterval,
    /// `[alpha, beta, gamma]` in the inertial frame of `(r, v)` (enclosures), when given.
    pub inertial: Option<[IVec3; 3]>,
}

fn rational(field: &'static str, s: &str) -> Result<Rational, ExportError> {
    parse_number(s.trim()).map_err(|e| bad(field, e.to_string()))
}

fn rational3(field: &'static str, s: &str) -> Result<[Rational; 3], ExportError> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 3 {
        return Err(bad(
            field,
            format!(
                "needs three comma-separated numbers, got {} in {s:?}",
                parts.len()
            ),
        ));
    }
    Ok([
        rational(field, parts[0])?,
        rational(field, parts[1])?,
        rational(field, parts[2])?,
    ])
}

/// Working precision in bits for `digits` significant digits.
pub fn bits_for(digits: usize) -> u64 {
    (digits as u64) * 10 / 3 + 64
}

impl Orbit {
    /// The orbit of mean motion `n` rad/s (`n > 0`), exactly.
    pub fn from_mean_motion(n: &Rational) -> Result<Self, ExportError> {
        if *n <= 0u32 {
            return Err(bad("mean-motion", format!("must be positive, got {n}")));
        }
        Ok(Orbit {
            rate: RationalInterval::point(n.clone()),
            inertial: None,
        })
    }

    /// The circular orbit at altitude `h` km above `R_E`: `omega = sqrt(mu / (R_E + h)^3)`,
    /// enclosed on the grid `2^-(bits + 40)`; `h > -R_E`.
    pub fn from_altitude_km(h: &Rational, bits: u64) -> Result<Self, ExportError> {
        let re = parse_number(EARTH_RADIUS_KM).expect("a decimal");
        let mu = parse_number(MU_EARTH_KM3_S2).expect("a decimal");
        let r = &re + h;
        if r <= 0u32 {
            return Err(bad(
                "altitude-km",
                format!("the orbit radius R_E + h must be positive (R_E = {EARTH_RADIUS_KM} km), got h = {h}"),
            ));
        }
        let w2 = mu / (&r * &r * &r);
        let rate = RationalInterval::point(w2)
            .sqrt(bits + 40)
            .expect("positive");
        Ok(Orbit {
            rate,
            inertial: None,
        })
    }

    /// The orbit of the inertial state `r` (km), `v` (km/s): the orbital axes `gamma = r/|r|`,
    /// `beta = h/|h|`, `alpha = beta x gamma` and the rate `|h| / |r|^2`, enclosed. Rejects
    /// `r = 0`, `r` parallel to `v` and an eccentricity above [`MAX_ECCENTRICITY`] (for
    /// `mu = 398600.4418 km^3/s^2`).
    pub fn from_state(
        r: &[Rational; 3],
        v: &[Rational; 3],
        bits: u64,
    ) -> Result<Self, ExportError> {
        let dot = |a: &[Rational; 3], b: &[Rational; 3]| -> Rational {
            &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]
        };
        let rr = dot(r, r);
        if rr == 0u32 {
            return Err(bad("r", "the position is zero"));
        }
        let h = [
            &r[1] * &v[2] - &r[2] * &v[1],
            &r[2] * &v[0] - &r[0] * &v[2],
            &r[0] * &v[1] - &r[1] * &v[0],
        ];
        let hh = dot(&h, &h);
        if hh == 0u32 {
            return Err(bad(
                "v",
                "the velocity is zero or parallel to r (no orbit plane)",
            ));
        }
        // the eccentricity vector e = ((v^2 - mu/|r|) r - (r.v) v) / mu, checked in f64 (a
        // tolerance, not a proof)
        let f = |q: &Rational| rational_to_f64_nearest(q);
        let mu = f(&parse_number(MU_EARTH_KM3_S2).expect("a decimal"));
        let (rf, vf) = (r.each_ref().map(f), v.each_ref().map(f));
        let rn = f(&rr).sqrt();
        let v2 = f(&dot(v, v));
        let rv = f(&dot(r, v));
        let e: Vec<f64> = (0..3)
            .map(|i| ((v2 - mu / rn) * rf[i] - rv * vf[i]) / mu)
            .collect();
        let ecc = (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt();
        if ecc.is_nan() || ecc > MAX_ECCENTRICITY {
            return Err(bad(
                "v",
                format!("the orbit of (r, v) is not circular: eccentricity {ecc:.3e} > {MAX_ECCENTRICITY:e} (for mu = {MU_EARTH_KM3_S2} km^3/s^2; the circular speed at |r| = {rn:.6} km is {:.9} km/s)", (mu / rn).sqrt()),
            ));
        }
        let prec = bits + 40;
        let norm_r = RationalInterval::point(rr.clone())
            .sqrt(prec)
            .expect("positive");
        let norm_h = RationalInterval::point(hh).sqrt(prec).expect("positive");
        let unit = |v: &[Rational; 3], n: &RationalInterval| -> Option<IVec3> {
            Some([
                RationalInterval::point(v[0].clone()).div(n)?,
                RationalInterval::point(v[1].clone()).div(n)?,
                RationalInterval::point(v[2].clone()).div(n)?,
            ])
        };
        let positive = || bad("r", "a norm enclosure contains 0");
        let gamma = round_out3(&unit(r, &norm_r).ok_or_else(positive)?, prec);
        let beta = round_out3(&unit(&h, &norm_h).ok_or_else(positive)?, prec);
        let alpha = round_out3(&icross(&beta, &gamma), prec);
        let rate = norm_h
            .div(&RationalInterval::point(rr))
            .ok_or_else(positive)?;
        Ok(Orbit {
            rate,
            inertial: Some([alpha, beta, gamma]),
        })
    }

    /// The orbit of the command-line options: exactly one of `mean_motion` (rad/s),
    /// `altitude_km` or the pair `r` (km), `v` (km/s), each `X,Y,Z`.
    pub fn from_flags(
        mean_motion: Option<&str>,
        altitude_km: Option<&str>,
        r: Option<&str>,
        v: Option<&str>,
        bits: u64,
    ) -> Result<Self, ExportError> {
        let state = r.is_some() || v.is_some();
        let given = [mean_motion.is_some(), altitude_km.is_some(), state]
            .iter()
            .filter(|&&g| g)
            .count();
        if given == 0 {
            return Err(bad(
                "export",
                "needs the orbit: --mean-motion RAD_S, --altitude-km H, or --r X,Y,Z with --v X,Y,Z",
            ));
        }
        if given > 1 {
            return Err(bad(
                "export",
                "give only one of --mean-motion, --altitude-km, or --r with --v (each fixes the orbit rate)",
            ));
        }
        if let Some(n) = mean_motion {
            return Orbit::from_mean_motion(&rational("mean-motion", n)?);
        }
        if let Some(h) = altitude_km {
            return Orbit::from_altitude_km(&rational("altitude-km", h)?, bits);
        }
        match (r, v) {
            (Some(r), Some(v)) => Orbit::from_state(&rational3("r", r)?, &rational3("v", v)?, bits),
            (Some(_), None) => Err(bad("v", "--r needs --v (the inertial velocity, km/s)")),
            _ => Err(bad("r", "--v needs --r (the inertial position, km)")),
        }
    }
}

const UNDECIDED: &str = "undecided";

/// Re-expresses every orientation of `report` (made from `solution`) relative to
/// `options.frame` in `options.order`, adds the DCM and Euler angles if asked for, and states
/// the conventions in `report.conventions`. With the default options the report is unchanged.
pub fn apply_conventions(report: &mut SolveReport, solution: &Solution, options: &FrameOptions) {
    report.conventions = Conventions::new(options);
    let digits = solution.digits;
    let bits = bits_for(digits);
    let frame = options.frame;
    // The exact enclosures (rational intervals, costly for float-path orientations) are needed
    // only to rotate the quaternion into another frame or to compute Euler angles.
    let need_enclosures = frame != OrbitalFrame::Vnc || options.euler.is_some();
    for (o, solved) in report.orientations.iter_mut().zip(&solution.orientations) {
        let enclosure = need_enclosures.then(|| solved.enclosures()).flatten();
        if frame != OrbitalFrame::Vnc {
            o.quaternion = match &enclosure {
                Some(e) => {
                    frame_quaternion(frame, &e.quaternion, bits).map(|c| decimal(&c, digits))
                }
                None => [0; 4].map(|_| UNDECIDED.to_string()),
            };
        }
        o.quaternion = options.order.arrange(o.quaternion.clone());
        if options.dcm {
            o.dcm = Some(dcm_from_axes(
                frame,
                [&o.alpha, &o.beta, &o.gamma],
                |s: &String| negate_decimal(s),
            ));
        }
        if let Some(sequence) = options.euler {
            o.euler_deg = Some(match &enclosure {
                Some(e) => {
                    let c = dcm_from_axes(frame, [&e.alpha, &e.beta, &e.gamma], |x| x.neg());
                    euler_angles_deg(&c, sequence)
                        .map(|a| a.map(|a| decimal_of_interval(&a, digits.min(15))))
                }
                None => [None, None, None],
            });
        }
    }
}

/// Adds `"export"` to every orientation of `report` (after [`apply_conventions`] with the
/// same `options`): the attitude, body rate, rotor momentum and orbit rate on `orbit`.
pub fn apply_export(
    report: &mut SolveReport,
    solution: &Solution,
    options: &FrameOptions,
    orbit: &Orbit,
) {
    let digits = solution.digits;
    let bits = bits_for(digits);
    let rate = &orbit.rate;
    let show3 = |v: &IVec3| [0, 1, 2].map(|i| decimal(&rate.mul(&v[i]), digits));
    for (o, solved) in report.orientations.iter_mut().zip(&solution.orientations) {
        let undecided3 = || [0; 3].map(|_| UNDECIDED.to_string());
        let enclosure = solved.enclosures();
        let (omega, momentum, inertial) = match &enclosure {
            Some(e) => (
                show3(&e.beta),
                show3(&e.k),
                orbit.inertial.as_ref().map(|n| {
                    inertial_quaternion([&e.alpha, &e.beta, &e.gamma], n, bits)
                        .map(|q| options.order.arrange(q.map(|c| decimal(&c, digits))))
                        .unwrap_or_else(|| [0; 4].map(|_| UNDECIDED.to_string()))
                }),
            ),
            None => (
                undecided3(),
                undecided3(),
                orbit
                    .inertial
                    .as_ref()
                    .map(|_| [0; 4].map(|_| UNDECIDED.to_string())),
            ),
        };
        o.export = Some(ExportReport {
            frame: options.frame.as_str(),
            quaternion: o.quaternion.clone(),
            omega_body_rad_s: omega,
            rotor_momentum_nms: momentum,
            orbit_rate_rad_s: decimal(rate, digits),
            quaternion_inertial: inertial,
        });
    }
}

/// The quaternion `(w, x, y, z)` of the body relative to the inertial frame (`v_B = q v_N
/// q^-1`, Hamilton, `w >= 0`) from the orbital axes in body coordinates (`vnc_body`) and in
/// inertial coordinates (`vnc_inertial`): `C_BN = sum_m axis_m^B (axis_m^N)^T`, whose column `j`
/// is the inertial axis `j` in body coordinates. `None` if Shepperd's pivot is undecided.
pub fn inertial_quaternion(
    vnc_body: [&IVec3; 3],
    vnc_inertial: &[IVec3; 3],
    bits: u64,
) -> Option<[RationalInterval; 4]> {
    let column = |j: usize| -> IVec3 {
        [0, 1, 2].map(|i| {
            (0..3)
                .map(|m| vnc_body[m][i].mul(&vnc_inertial[m][j]))
                .reduce(|a, b| a.add(&b))
                .expect("3 terms")
        })
    };
    let (n0, n1, n2) = (column(0), column(1), column(2));
    // a cheap consistency check of the enclosures: the columns are orthonormal
    let one = Rational::from(1u32);
    if !idot(&n0, &n0).contains(&one) {
        return None;
    }
    iquaternion(&n0, &n1, &n2, bits)
}

/// The CSV header of [`export_csv_rows`] for a quaternion `order`, with the inertial
/// quaternion's columns when `inertial`.
pub fn export_csv_header(order: QuaternionOrder, inertial: bool) -> String {
    let q = |prefix: &str| -> String {
        order
            .arrange(["w", "x", "y", "z"])
            .map(|c| format!("{prefix}{c}"))
            .join(",")
    };
    let mut h = format!(
        "orientation,realises,frame,{},omega_x_rad_s,omega_y_rad_s,omega_z_rad_s,h_rotor_x_Nms,h_rotor_y_Nms,h_rotor_z_Nms,orbit_rate_rad_s",
        q("q")
    );
    if inertial {
        h.push(',');
        h.push_str(&q("qi_"));
    }
    h
}

/// One CSV line per orientation of `report` (after [`apply_export`]), in the columns of
/// [`export_csv_header`]; a field containing a comma (an enclosure printed as `[lo, hi]`) is
/// quoted.
pub fn export_csv_rows(report: &SolveReport) -> Vec<String> {
    let field = |s: &str| {
        if s.contains(',') {
            format!("\"{s}\"")
        } else {
            s.to_string()
        }
    };
    report
        .orientations
        .iter()
        .enumerate()
        .filter_map(|(i, o)| {
            let e = o.export.as_ref()?;
            let mut cells: Vec<String> =
                vec![(i + 1).to_string(), o.realises.into(), e.frame.into()];
            cells.extend(e.quaternion.iter().map(|s| field(s)));
            cells.extend(e.omega_body_rad_s.iter().map(|s| field(s)));
            cells.extend(e.rotor_momentum_nms.iter().map(|s| field(s)));
            cells.push(field(&e.orbit_rate_rad_s));
            if let Some(qi) = &e.quaternion_inertial {
                cells.extend(qi.iter().map(|s| field(s)));
            }
            Some(cells.join(","))
        })
        .collect()
}
