//! Named local orbital frames and the attitude conventions of the output (issue 21): the
//! orientation of the body relative to VNC (the paper's frame `(alpha, beta, gamma)`),
//! RSW/QSW/LVLH/NTW (`(gamma, alpha, beta)`), LVLH-CCSDS (`(alpha, -beta, -gamma)`) or TNW
//! (`(alpha, -gamma, beta)`), as a DCM, a quaternion (scalar first or last) and Euler angles.
//!
//! # Conventions (`docs/conventions.md` states them all in one place)
//!
//! - The frames are signed permutations of VNC, [`OrbitalFrame::axes`]; `P` (its
//!   [`OrbitalFrame::matrix`]) has the frame's axes as columns in VNC coordinates, so
//!   `v_vnc = P v_frame`.
//! - The DCM of the body relative to a frame `F` is `C_F` with `v_body = C_F v_F`: column `j`
//!   is the frame's axis `j` in body coordinates, row `i` is body axis `i` in frame
//!   coordinates. For VNC, `C = [alpha | beta | gamma]`; for `F`, `C_F = C P`.
//! - The quaternion `q_F` is Hamilton's (`ij = k`), of the rotation matrix `R(q_F) = C_F`:
//!   `v_body = q_F v_F q_F^-1` (a passive transformation: frame coordinates to body coordinates),
//!   normalised to `w >= 0`. Hence `q_F = q_vnc (x) q_P` with `R(q_P) = P`
//!   ([`OrbitalFrame::quaternion_from_vnc`]).
//! - Euler angles ([`EulerSequence`]) are the rotations about body axes taking the frame to the
//!   body: `321` is `C_F = R1(phi) R2(theta) R3(psi)` (yaw `psi`, pitch `theta`, roll `phi`,
//!   printed in that order), `313` is `R3(psi) R1(theta) R3(phi)` printed `(phi, theta, psi)`,
//!   `123` is `R3(psi) R2(theta) R1(phi)` printed `(phi, theta, psi)`; `Ri(x)` is the
//!   frame-rotation matrix about axis `i` (`R3(x) = [[c, s, 0], [-s, c, 0], [0, 0, 1]]`).
//!
//! # Guarantee
//!
//! The permutations have entries `0, +-1`, so the DCM of any frame is the printed `alpha`,
//! `beta`, `gamma` permuted and negated: the same certified strings. Quaternions are computed
//! from the solution's enclosures by exact rational arithmetic (`q_P` has entries `0, +-1/2,
//! +-1`, or `+-1/sqrt 2` enclosed to the working precision for TNW), and Euler angles by the
//! certified `f64` interval `atan` of [`crate::interval`]; every printed digit is certified, and
//! a value whose enclosure cannot certify the requested digits is printed with fewer
//! ([`crate::gyrostat::direct::report::decimal`]).

use super::frame::IVec3;
use super::solution::SolvedOrientation;
use crate::exact::{
    f64_exact, rational_to_f64_ceil, rational_to_f64_floor, Rational, RationalInterval,
};
use crate::interval::{Dd, Interval};
use serde::Serialize;
use std::fmt;
use std::str::FromStr;

/// A local orbital frame, as a signed permutation of VNC `(alpha, beta, gamma)` (PROBLEM.md
/// section 6; Orekit's `LOFType` definitions on a circular orbit).
///
/// ```
/// use resultant_toolkit::gyrostat::OrbitalFrame;
/// let f: OrbitalFrame = "lvlh-ccsds".parse().unwrap();
/// // x = alpha, y = -beta, z = -gamma
/// assert_eq!(f.axes(), [(0, 1), (1, -1), (2, -1)]);
/// assert_eq!(f.matrix(), [[1, 0, 0], [0, -1, 0], [0, 0, -1]]);
/// assert_eq!(f.to_string(), "lvlh-ccsds");
/// assert!("LVLH".parse::<OrbitalFrame>().is_err()); // the names are exact
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum OrbitalFrame {
    /// Velocity, Normal, Co-normal: `(alpha, beta, gamma)`, the paper's frame (the default).
    #[default]
    Vnc,
    /// Radial, along-track, cross-track (RTN, RIC, Hill): `(gamma, alpha, beta)`.
    Rsw,
    /// Orekit's QSW, the same axes as RSW: `(gamma, alpha, beta)`.
    Qsw,
    /// Orekit's `LOFType.LVLH` (x radial outward, z along the orbital momentum):
    /// `(gamma, alpha, beta)`.
    Lvlh,
    /// CCSDS LVLH (= VVLH: z nadir, y along minus the orbital momentum):
    /// `(alpha, -beta, -gamma)`.
    LvlhCcsds,
    /// x along the velocity, z along the orbital momentum: `(alpha, -gamma, beta)`.
    Tnw,
    /// x normal to the velocity in the orbital plane, y along the velocity, z along the
    /// orbital momentum: `(gamma, alpha, beta)`.
    Ntw,
}

impl OrbitalFrame {
    /// Every frame, in the order of `--frame`'s help.
    pub const ALL: [OrbitalFrame; 7] = [
        OrbitalFrame::Vnc,
        OrbitalFrame::Rsw,
        OrbitalFrame::Qsw,
        OrbitalFrame::Lvlh,
        OrbitalFrame::LvlhCcsds,
        OrbitalFrame::Tnw,
        OrbitalFrame::Ntw,
    ];

    /// The name of `--frame` and of the JSON output: `vnc`, `rsw`, `qsw`, `lvlh`,
    /// `lvlh-ccsds`, `tnw`, `ntw`.
    pub fn as_str(self) -> &'static str {
        match self {
            OrbitalFrame::Vnc => "vnc",
            OrbitalFrame::Rsw => "rsw",
            OrbitalFrame::Qsw => "qsw",
            OrbitalFrame::Lvlh => "lvlh",
            OrbitalFrame::LvlhCcsds => "lvlh-ccsds",
            OrbitalFrame::Tnw => "tnw",
            OrbitalFrame::Ntw => "ntw",
        }
    }

    /// The frame's axes `x, y, z` as `(index, sign)` of VNC's: index 0 is `alpha`
    /// (along-track), 1 `beta` (orbit normal), 2 `gamma` (radial, away from the Earth); axis
    /// `j` is `sign * VNC axis index`.
    pub fn axes(self) -> [(usize, i8); 3] {
        match self {
            OrbitalFrame::Vnc => [(0, 1), (1, 1), (2, 1)],
            OrbitalFrame::Rsw | OrbitalFrame::Qsw | OrbitalFrame::Lvlh | OrbitalFrame::Ntw => {
                [(2, 1), (0, 1), (1, 1)]
            }
            OrbitalFrame::LvlhCcsds => [(0, 1), (1, -1), (2, -1)],
            OrbitalFrame::Tnw => [(0, 1), (2, -1), (1, 1)],
        }
    }

    /// `P`, the frame's axes as columns in VNC coordinates (`v_vnc = P v_frame`): a signed
    /// permutation matrix with determinant `+1`, `P[i][j]` the VNC component `i` of axis `j`.
    pub fn matrix(self) -> [[i8; 3]; 3] {
        let mut p = [[0i8; 3]; 3];
        for (j, (i, s)) in self.axes().into_iter().enumerate() {
            p[i][j] = s;
        }
        p
    }

    /// The unit quaternion `q_P = s (w, x, y, z)` of `P` (Hamilton, `R(q_P) = P`, `w >= 0`),
    /// returned as the integer vector `(w, x, y, z)` and the exact scale `s^2` (`1`, `1/4` or
    /// `1/2`): `q_P = (1, 0, 0, 0)`, `(1, -1, -1, -1)/2` (a turn of -120 degrees about
    /// `(1, 1, 1)`), `(0, 1, 0, 0)` (a half-turn about `alpha`) or `(1, -1, 0, 0)/sqrt 2` (-90
    /// degrees about `alpha`).
    pub fn quaternion_from_vnc(self) -> ([i8; 4], Rational) {
        match self {
            OrbitalFrame::Vnc => ([1, 0, 0, 0], Rational::from(1u32)),
            OrbitalFrame::Rsw | OrbitalFrame::Qsw | OrbitalFrame::Lvlh | OrbitalFrame::Ntw => {
                ([1, -1, -1, -1], Rational::from_signeds(1i64, 4i64))
            }
            OrbitalFrame::LvlhCcsds => ([0, 1, 0, 0], Rational::from(1u32)),
            OrbitalFrame::Tnw => ([1, -1, 0, 0], Rational::from_signeds(1i64, 2i64)),
        }
    }

    /// What the frame's axes are, for `--help` and the documentation.
    pub fn describe(self) -> &'static str {
        match self {
            OrbitalFrame::Vnc => "x along-track (velocity), y orbit normal (h = r x v), z radial outward (the paper's alpha, beta, gamma)",
            OrbitalFrame::Rsw | OrbitalFrame::Qsw | OrbitalFrame::Lvlh => {
                "x radial outward, y along-track, z orbit normal"
            }
            OrbitalFrame::Ntw => "x radial outward (normal to the velocity), y along-track, z orbit normal",
            OrbitalFrame::LvlhCcsds => "x along-track, y minus the orbit normal, z nadir",
            OrbitalFrame::Tnw => "x along-track, y minus radial (towards the Earth), z orbit normal",
        }
    }
}

impl fmt::Display for OrbitalFrame {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A name that is not one of the choices of a convention.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{field}: unknown value {value:?}; expected one of {expected}")]
pub struct ConventionError {
    /// The option (`frame`, `quaternion`, `euler`).
    pub field: &'static str,
    /// What was given.
    pub value: String,
    /// The choices.
    pub expected: &'static str,
}

impl FromStr for OrbitalFrame {
    type Err = ConventionError;
    /// The exact names of [`OrbitalFrame::as_str`] (lower case).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        OrbitalFrame::ALL
            .into_iter()
            .find(|f| f.as_str() == s)
            .ok_or_else(|| ConventionError {
                field: "frame",
                value: s.to_string(),
                expected: "vnc, rsw, qsw, lvlh, lvlh-ccsds, tnw, ntw",
            })
    }
}

/// The storage order of a printed quaternion (the quaternion itself is the same Hamilton one).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum QuaternionOrder {
    /// `(w, x, y, z)`, scalar first (the default; Basilisk's Euler parameters, Orekit's
    /// `Rotation(q0, q1, q2, q3)`).
    #[default]
    Wxyz,
    /// `(x, y, z, w)`, scalar last (scipy's `Rotation.as_quat`, ROS, Eigen's `coeffs()`).
    Xyzw,
}

impl QuaternionOrder {
    /// `wxyz` or `xyzw`.
    pub fn as_str(self) -> &'static str {
        match self {
            QuaternionOrder::Wxyz => "wxyz",
            QuaternionOrder::Xyzw => "xyzw",
        }
    }

    /// `q = [w, x, y, z]` in this order.
    pub fn arrange<T>(self, q: [T; 4]) -> [T; 4] {
        match self {
            QuaternionOrder::Wxyz => q,
            QuaternionOrder::Xyzw => {
                let [w, x, y, z] = q;
                [x, y, z, w]
            }
        }
    }
}

impl fmt::Display for QuaternionOrder {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for QuaternionOrder {
    type Err = ConventionError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "wxyz" => Ok(QuaternionOrder::Wxyz),
            "xyzw" => Ok(QuaternionOrder::Xyzw),
            _ => Err(ConventionError {
                field: "quaternion",
                value: s.to_string(),
                expected: "wxyz, xyzw",
            }),
        }
    }
}

/// An Euler-angle sequence of rotations about body axes, from the frame to the body (see the
/// [module documentation](self) for the matrices). Angles in degrees.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum EulerSequence {
    /// Yaw-pitch-roll, `C_F = R1(phi) R2(theta) R3(psi)`, printed `(psi, theta, phi)`:
    /// `psi, phi` in `(-180, 180]`, `theta` in `[-90, 90]`.
    S321,
    /// `C_F = R3(psi) R1(theta) R3(phi)`, printed `(phi, theta, psi)` (the first rotation
    /// first): `phi, psi` in `(-180, 180]`, `theta` in `[0, 180]`.
    S313,
    /// `C_F = R3(psi) R2(theta) R1(phi)`, printed `(phi, theta, psi)`: `phi, psi` in
    /// `(-180, 180]`, `theta` in `[-90, 90]`.
    S123,
}

impl EulerSequence {
    /// `321`, `313` or `123`.
    pub fn as_str(self) -> &'static str {
        match self {
            EulerSequence::S321 => "321",
            EulerSequence::S313 => "313",
            EulerSequence::S123 => "123",
        }
    }

    /// The DCM `C_F` of angles in radians (in the printed order), in `f64`: the reference
    /// used by the tests and by anyone checking the convention.
    pub fn dcm_f64(self, angles: [f64; 3]) -> [[f64; 3]; 3] {
        let mul = |a: [[f64; 3]; 3], b: [[f64; 3]; 3]| {
            let mut c = [[0.0; 3]; 3];
            for i in 0..3 {
                for j in 0..3 {
                    c[i][j] = (0..3).map(|m| a[i][m] * b[m][j]).sum();
                }
            }
            c
        };
        let r = |axis: usize, x: f64| {
            let (s, c) = x.sin_cos();
            match axis {
                1 => [[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]],
                2 => [[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]],
                _ => [[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]],
            }
        };
        let [a, b, c] = angles;
        match self {
            EulerSequence::S321 => mul(mul(r(1, c), r(2, b)), r(3, a)),
            EulerSequence::S313 => mul(mul(r(3, c), r(1, b)), r(3, a)),
            EulerSequence::S123 => mul(mul(r(3, c), r(2, b)), r(1, a)),
        }
    }
}

impl fmt::Display for EulerSequence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for EulerSequence {
    type Err = ConventionError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "321" => Ok(EulerSequence::S321),
            "313" => Ok(EulerSequence::S313),
            "123" => Ok(EulerSequence::S123),
            _ => Err(ConventionError {
                field: "euler",
                value: s.to_string(),
                expected: "321, 313, 123",
            }),
        }
    }
}

/// What the attitude output of a report is expressed in (`--frame`, `--quaternion`,
/// `--euler`, and whether the DCM is printed).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct FrameOptions {
    /// The frame the attitude is relative to.
    pub frame: OrbitalFrame,
    /// The order of the printed quaternion.
    pub order: QuaternionOrder,
    /// Euler angles in degrees, if asked for.
    pub euler: Option<EulerSequence>,
    /// Print the DCM `C_F` (rows: body axes in frame coordinates).
    pub dcm: bool,
}

/// The `"conventions"` object of a report: every convention of its numbers, stated.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Conventions {
    /// The frame of `quaternion`, `dcm` and `euler_deg` (`vnc`, ...).
    pub frame: &'static str,
    /// The frame's axes in words.
    pub frame_axes: &'static str,
    /// `wxyz` or `xyzw`.
    pub quaternion_order: &'static str,
    /// What the quaternion is.
    pub quaternion: &'static str,
    /// What `dcm` is.
    pub dcm: &'static str,
    /// The Euler sequence of `euler_deg`, or `null` when not asked for.
    pub euler: Option<&'static str>,
    /// What `alpha`, `beta`, `gamma` and `k` are.
    pub vectors: &'static str,
    /// The units.
    pub units: &'static str,
}

impl Conventions {
    /// The conventions of a report made with `options`.
    pub fn new(options: &FrameOptions) -> Self {
        Conventions {
            frame: options.frame.as_str(),
            frame_axes: options.frame.describe(),
            quaternion_order: options.order.as_str(),
            quaternion: "Hamilton (ij = k), unit, w >= 0: the attitude of the body relative to the frame, v_body = q v_frame q^-1 (R(q) = dcm: frame coordinates to body coordinates)",
            dcm: "v_body = dcm v_frame; row i is body axis i in frame coordinates, column j is frame axis j in body coordinates",
            euler: options.euler.map(EulerSequence::as_str),
            vectors: "alpha (along-track), beta (orbit normal), gamma (radial outward) and k in body coordinates; k = rotor angular momentum / orbital rate, in the units of J",
            units: "angles in degrees; rates in rad/s; J in the units given (kg m^2 for the export: momentum in N m s)",
        }
    }
}

impl Default for Conventions {
    fn default() -> Self {
        Conventions::new(&FrameOptions::default())
    }
}

/// The enclosures of one orientation as exact rational intervals: the orbital axes and `k` in
/// body coordinates, and the VNC quaternion `(w, x, y, z)`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OrientationEnclosure {
    /// `alpha` (along-track), body frame.
    pub alpha: IVec3,
    /// `beta` (orbit normal), body frame.
    pub beta: IVec3,
    /// `gamma` (radial outward), body frame.
    pub gamma: IVec3,
    /// The gyrostatic moment `k`, body frame.
    pub k: IVec3,
    /// The quaternion of `C = [alpha | beta | gamma]`, `(w, x, y, z)`.
    pub quaternion: [RationalInterval; 4],
}

fn of_interval(v: &Interval) -> Option<RationalInterval> {
    Some(RationalInterval::new(f64_exact(v.lo)?, f64_exact(v.hi)?))
}

fn of_dd(v: &Dd) -> Option<RationalInterval> {
    let (lo, hi) = v.bounds_rational()?;
    Some(RationalInterval::new(lo, hi))
}

fn three<T>(v: &[T; 3], f: impl Fn(&T) -> Option<RationalInterval>) -> Option<IVec3> {
    Some([f(&v[0])?, f(&v[1])?, f(&v[2])?])
}

fn four<T>(
    v: &[T; 4],
    f: impl Fn(&T) -> Option<RationalInterval>,
) -> Option<[RationalInterval; 4]> {
    Some([f(&v[0])?, f(&v[1])?, f(&v[2])?, f(&v[3])?])
}

impl SolvedOrientation {
    /// The enclosures of this orientation as exact rational intervals (exactly the same sets
    /// as the path's own `f64`, double-double or rational enclosures); `None` only if an
    /// enclosure is unbounded.
    pub fn enclosures(&self) -> Option<OrientationEnclosure> {
        match self {
            SolvedOrientation::Float(o) => Some(OrientationEnclosure {
                alpha: three(&o.alpha, of_interval)?,
                beta: three(&o.beta, of_interval)?,
                gamma: three(&o.gamma, of_interval)?,
                k: three(&o.k, of_interval)?,
                quaternion: four(&o.quaternion, of_interval)?,
            }),
            SolvedOrientation::Precise(o) => Some(OrientationEnclosure {
                alpha: three(&o.alpha, of_dd)?,
                beta: three(&o.beta, of_dd)?,
                gamma: three(&o.gamma, of_dd)?,
                k: three(&o.k, of_dd)?,
                quaternion: four(&o.quaternion, of_dd)?,
            }),
            SolvedOrientation::Exact(o) => Some(OrientationEnclosure {
                alpha: o.alpha.clone(),
                beta: o.beta.clone(),
                gamma: o.gamma.clone(),
                k: o.k.clone(),
                quaternion: o.quaternion.clone(),
            }),
        }
    }
}

/// The frame's axes in body coordinates, `[x, y, z]`, from the VNC axes `[alpha, beta,
/// gamma]` (body coordinates): the columns of `C_F`. Exact (a signed permutation).
pub fn frame_axes_in_body<T: Clone>(
    frame: OrbitalFrame,
    vnc: [&[T; 3]; 3],
    neg: impl Fn(&T) -> T,
) -> [[T; 3]; 3] {
    frame.axes().map(|(i, s)| {
        let v = vnc[i];
        if s > 0 {
            v.clone()
        } else {
            [neg(&v[0]), neg(&v[1]), neg(&v[2])]
        }
    })
}

/// The DCM `C_F` (rows `i`: body axis `i` in frame coordinates, `v_body = C_F v_F`) from the
/// VNC axes in body coordinates. Exact.
pub fn dcm_from_axes<T: Clone>(
    frame: OrbitalFrame,
    vnc: [&[T; 3]; 3],
    neg: impl Fn(&T) -> T,
) -> [[T; 3]; 3] {
    let cols = frame_axes_in_body(frame, vnc, neg);
    [0, 1, 2].map(|i| [cols[0][i].clone(), cols[1][i].clone(), cols[2][i].clone()])
}

/// The negation of a printed decimal: the rounding of `-x` is minus the rounding of `x`
/// (rounding to nearest, ties to even, is odd-symmetric), so a certified string stays
/// certified. Zero stays `0`.
pub(crate) fn negate_decimal(s: &str) -> String {
    if let Some(rest) = s.strip_prefix('-') {
        return rest.to_string();
    }
    let mantissa = s.split('e').next().unwrap_or(s);
    if mantissa.bytes().all(|b| b == b'0' || b == b'.') {
        return s.to_string();
    }
    format!("-{s}")
}

/// The Hamilton product `p q` of enclosures.
pub fn quaternion_product(
    p: &[RationalInterval; 4],
    q: &[RationalInterval; 4],
) -> [RationalInterval; 4] {
    let m = |i: usize, j: usize| p[i].mul(&q[j]);
    [
        m(0, 0).sub(&m(1, 1)).sub(&m(2, 2)).sub(&m(3, 3)),
        m(0, 1).add(&m(1, 0)).add(&m(2, 3)).sub(&m(3, 2)),
        m(0, 2).sub(&m(1, 3)).add(&m(2, 0)).add(&m(3, 1)),
        m(0, 3).add(&m(1, 2)).sub(&m(2, 1)).add(&m(3, 0)),
    ]
}

/// Makes `w >= 0` when the sign of `w` is decided; when `w`'s enclosure contains 0, the
/// component of largest midpoint magnitude is made positive instead (as the crate's VNC
/// quaternion does).
fn normalise_sign(q: [RationalInterval; 4]) -> [RationalInterval; 4] {
    let flip = match q[0].sign() {
        Some(s) if s != 0 => s < 0,
        _ => {
            let abs = |x: &RationalInterval| {
                let m = x.midpoint();
                if m < 0u32 {
                    -m
                } else {
                    m
                }
            };
            let best = (0..4)
                .max_by(|&i, &j| abs(&q[i]).cmp(&abs(&q[j])))
                .expect("4");
            q[best].midpoint() < 0u32
        }
    };
    if flip {
        q.map(|x| x.neg())
    } else {
        q
    }
}

/// The quaternion `q_F = q_vnc (x) q_P` (`w, x, y, z`; Hamilton; `v_body = q_F v_F q_F^-1`;
/// `w >= 0`) of the body relative to `frame`, from an enclosure of the VNC quaternion; exact
/// rational arithmetic, with `1/sqrt 2` enclosed on the grid `2^-bits` for TNW.
pub fn frame_quaternion(
    frame: OrbitalFrame,
    q_vnc: &[RationalInterval; 4],
    bits: u64,
) -> [RationalInterval; 4] {
    if frame == OrbitalFrame::Vnc {
        return q_vnc.clone();
    }
    let (u, s2) = frame.quaternion_from_vnc();
    let qp = u.map(|c| RationalInterval::point(Rational::from(c)));
    let raw = quaternion_product(q_vnc, &qp);
    let scale = if s2 == Rational::from_signeds(1i64, 4i64) {
        RationalInterval::point(Rational::from_signeds(1i64, 2i64))
    } else if s2 == 1u32 {
        RationalInterval::point(Rational::from(1u32))
    } else {
        RationalInterval::point(s2).sqrt(bits).expect("1/2 > 0")
    };
    normalise_sign(raw.map(|c| c.mul(&scale)))
}

/// `atan2(y, x)` enclosed, in `(-pi, pi]`; `None` when the enclosures do not decide the angle
/// (both contain 0, or `x < 0` with `y` straddling 0: the angle near +-pi).
fn atan2(y: Interval, x: Interval) -> Option<Interval> {
    if y.lo == 0.0 && y.hi == 0.0 {
        if x.is_positive() {
            return Some(Interval::point(0.0));
        }
        if x.is_negative() {
            return Some(Interval::pi());
        }
        return None;
    }
    if x.is_positive() && x.mig() >= y.mag() {
        return Some((y / x).atan());
    }
    if y.is_positive() {
        return Some(Interval::half_pi() - (x / y).atan());
    }
    if y.is_negative() {
        return Some(-Interval::half_pi() - (x / y).atan());
    }
    if x.is_positive() {
        return Some((y / x).atan());
    }
    None
}

/// The enclosure of a rational interval with `f64` ends (rounded outward).
pub(crate) fn to_f64_interval(v: &RationalInterval) -> Interval {
    Interval {
        lo: rational_to_f64_floor(&v.lo),
        hi: rational_to_f64_ceil(&v.hi),
    }
}

/// Euler angles in degrees (in the printed order of [`EulerSequence`]) of the DCM enclosure
/// `c` (`c[i][j]`, `v_body = c v_F`), each a rigorous `f64` enclosure; `None` for an angle
/// the enclosure does not decide (gimbal lock: the middle angle at its limit, or an angle at
/// +-180 degrees).
pub fn euler_angles_deg(
    c: &[[RationalInterval; 3]; 3],
    sequence: EulerSequence,
) -> [Option<Interval>; 3] {
    let m = |i: usize, j: usize| to_f64_interval(&c[i][j]);
    let hyp = |a: Interval, b: Interval| (a.sqr() + b.sqr()).sqrt();
    let (first, middle, last) = match sequence {
        // C = R1(phi) R2(theta) R3(psi): C12 = cth sps, C11 = cth cps, C13 = -sth,
        // C23 = sph cth, C33 = cph cth
        EulerSequence::S321 => (
            atan2(m(0, 1), m(0, 0)),
            hyp(m(0, 0), m(0, 1)).and_then(|h| atan2(-m(0, 2), h)),
            atan2(m(1, 2), m(2, 2)),
        ),
        // C = R3(psi) R1(theta) R3(phi): C31 = sth sph, C32 = -sth cph, C33 = cth,
        // C13 = sps sth, C23 = cps sth
        EulerSequence::S313 => (
            atan2(m(2, 0), -m(2, 1)),
            hyp(m(2, 0), m(2, 1)).and_then(|h| atan2(h, m(2, 2))),
            atan2(m(0, 2), m(1, 2)),
        ),
        // C = R3(psi) R2(theta) R1(phi): C32 = -cth sph, C33 = cth cph, C31 = sth,
        // C21 = -sps cth, C11 = cps cth
        EulerSequence::S123 => (
            atan2(-m(2, 1), m(2, 2)),
            hyp(m(0, 0), m(1, 0)).and_then(|h| atan2(m(2, 0), h)),
            atan2(-m(1, 0), m(0, 0)),
        ),
    };
    let degrees = Interval::point(180.0) / Interval::pi();
    [first, middle, last].map(|a| a.map(|a| a * degrees))
}

/// The certified decimal of an `f64` enclosure (as many of `digits` significant digits as it
/// certifies; see [`crate::gyrostat::direct::report::decimal`]).
pub(crate) fn decimal_of_interval(v: &Interval, digits: usize) -> String {
    match of_interval(v) {
        Some(r) => crate::exact::decimal_of_enclosure(&r, digits),
        None => "undecided".into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each frame's quaternion has the rotation matrix P (computed exactly: every product of
    /// two components of q_P is rational).
    #[test]
    fn frame_quaternions_rotate_by_the_permutation() {
        for f in OrbitalFrame::ALL {
            let (u, s2) = f.quaternion_from_vnc();
            let q = u.map(Rational::from);
            // R(q) = (w^2 - |v|^2) I + 2 v v^T + 2 w [v x], times s^2
            let (w, v) = (&q[0], [&q[1], &q[2], &q[3]]);
            let vv: Rational = v.iter().map(|c| *c * *c).sum();
            let cross = [
                [Rational::from(0u32), -v[2].clone(), v[1].clone()],
                [v[2].clone(), Rational::from(0u32), -v[0].clone()],
                [-v[1].clone(), v[0].clone(), Rational::from(0u32)],
            ];
            let p = f.matrix();
            for i in 0..3 {
                for j in 0..3 {
                    let mut r = Rational::from(2u32) * v[i] * v[j]
                        + Rational::from(2u32) * w * &cross[i][j];
                    if i == j {
                        r += w * w - &vv;
                    }
                    assert_eq!(r * &s2, Rational::from(p[i][j]), "{f} {i} {j}");
                }
            }
            let det = |m: [[i8; 3]; 3]| {
                let m = m.map(|r| r.map(i32::from));
                m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                    - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                    + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
            };
            assert_eq!(det(p), 1, "{f} is right-handed");
            assert_eq!(f.to_string().parse::<OrbitalFrame>(), Ok(f));
        }
        assert!("LVLH".parse::<OrbitalFrame>().is_err());
    }

    #[test]
    fn decimals_negate_exactly() {
        assert_eq!(negate_decimal("-0.25"), "0.25");
        assert_eq!(negate_decimal("0.25"), "-0.25");
        assert_eq!(negate_decimal("0"), "0");
        assert_eq!(negate_decimal("0.000"), "0.000");
        assert_eq!(negate_decimal("1.5e-7"), "-1.5e-7");
    }
}
