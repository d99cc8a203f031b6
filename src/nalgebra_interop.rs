//! Conversions to [nalgebra](https://nalgebra.org) 0.35 (cargo feature `nalgebra`): the
//! midpoints of the crate's enclosures as `Vector3<f64>`, `Matrix3<f64>`,
//! `UnitQuaternion<f64>` and `Rotation3<f64>`.
//!
//! These are *floats*, the midpoints of certified enclosures rounded to the nearest `f64`
//! (for a [`RationalInterval`], the exact midpoint rounded once): the guarantee stays with the
//! enclosure, not with the converted value.
//!
//! # Quaternion order
//!
//! The crate's quaternions are `[w, x, y, z]`, scalar first, Hamilton, `w >= 0`, of the rotation
//! orbital frame -> body frame (`v_body = q v_orbital q^-1`). nalgebra's constructor
//! `Quaternion::new(w, i, j, k)` is scalar first too, but its *storage*
//! (`q.coords`, `as_vector()`) is `[i, j, k, w]`, scalar last. [`unit_quaternion`] maps by name
//! (`Quaternion::new(q[0], q[1], q[2], q[3])`), so `(uq * v_orbital)` is the body vector; never
//! copy our array into `coords`.
//!
//! ```
//! use resultant_toolkit::gyrostat::{InputOptions, Problem, SolveOptions};
//! use resultant_toolkit::nalgebra_interop::Attitude;
//! let p = Problem::from_numbers(["1", "2", "3"].map(Into::into), ["2/7", "3/7", "6/7"].map(Into::into),
//!     ["1/9", "4/9", "8/9"].map(Into::into), InputOptions::default()).unwrap();
//! let (list, _) = p.orientations(&SolveOptions::for_digits(20));
//! let o = &list[0];
//! let q = o.unit_quaternion();
//! // the rotation takes the orbital axes to their body coordinates: e1 -> alpha, e3 -> gamma
//! let alpha = q * nalgebra::Vector3::x();
//! assert!((alpha - o.alpha_vector()).norm() < 1e-15);
//! assert!((o.rotation().matrix() - o.dcm()).norm() < 1e-15);
//! // storage order: coords = [i, j, k, w]
//! assert_eq!(q.coords[3], q.w);
//! ```

use crate::exact::{rational_to_f64_nearest, Rational, RationalInterval};
use crate::gyrostat::{
    FloatOrientation, Orientation, PreciseOrientation, PrintedOrientation, SolvedOrientation,
};
use crate::interval::{Dd, Interval};
use nalgebra::{Matrix3, Quaternion, Rotation3, UnitQuaternion, Vector3};

/// A value with an `f64` midpoint.
pub trait Midpoint {
    /// The midpoint, rounded to the nearest `f64` (a printed decimal: its value).
    fn midpoint_f64(&self) -> f64;
}

impl Midpoint for RationalInterval {
    fn midpoint_f64(&self) -> f64 {
        rational_to_f64_nearest(&self.midpoint())
    }
}

impl Midpoint for Rational {
    fn midpoint_f64(&self) -> f64 {
        rational_to_f64_nearest(self)
    }
}

impl Midpoint for Interval {
    fn midpoint_f64(&self) -> f64 {
        self.mid()
    }
}

impl Midpoint for Dd {
    fn midpoint_f64(&self) -> f64 {
        self.hi() + self.lo()
    }
}

impl Midpoint for f64 {
    fn midpoint_f64(&self) -> f64 {
        *self
    }
}

impl Midpoint for String {
    /// The printed decimal's value (`NaN` if it does not parse).
    fn midpoint_f64(&self) -> f64 {
        self.parse().unwrap_or(f64::NAN)
    }
}

/// The midpoints of a 3-vector.
pub fn vector3<T: Midpoint>(v: &[T; 3]) -> Vector3<f64> {
    Vector3::new(
        v[0].midpoint_f64(),
        v[1].midpoint_f64(),
        v[2].midpoint_f64(),
    )
}

/// The midpoints of a row-major 3x3 matrix `m[row][column]` (the crate's layout, e.g. `C` and
/// `G` of [`ExactEquilibrium::enclosures`](crate::gyrostat::stability::ExactEquilibrium::enclosures)
/// and [`matrices_enclosed`](crate::gyrostat::stability::matrices_enclosed)).
pub fn matrix3<T: Midpoint>(m: &[[T; 3]; 3]) -> Matrix3<f64> {
    Matrix3::from_fn(|r, c| m[r][c].midpoint_f64())
}

/// The unit quaternion of our scalar-first `[w, x, y, z]` (see the module documentation on the
/// storage order), renormalised.
pub fn unit_quaternion<T: Midpoint>(q: &[T; 4]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(
        q[0].midpoint_f64(),
        q[1].midpoint_f64(),
        q[2].midpoint_f64(),
        q[3].midpoint_f64(),
    ))
}

/// An equilibrium orientation as nalgebra values (midpoints). The frame vectors are body
/// coordinates of the orbital axes (along-track `alpha`, orbit normal `beta`, local vertical
/// `gamma`); `k` is the gyrostatic moment divided by the orbital rate.
pub trait Attitude {
    /// The frame `[alpha, beta, gamma, k]` and the quaternion, as midpoints.
    fn midpoints(&self) -> ([Vector3<f64>; 4], UnitQuaternion<f64>);

    /// `alpha`, body coordinates.
    fn alpha_vector(&self) -> Vector3<f64> {
        self.midpoints().0[0]
    }
    /// `beta`, body coordinates.
    fn beta_vector(&self) -> Vector3<f64> {
        self.midpoints().0[1]
    }
    /// `gamma`, body coordinates.
    fn gamma_vector(&self) -> Vector3<f64> {
        self.midpoints().0[2]
    }
    /// `k`, body coordinates.
    fn k_vector(&self) -> Vector3<f64> {
        self.midpoints().0[3]
    }
    /// The rotation orbital -> body as a unit quaternion (`uq * v_orbital = v_body`).
    fn unit_quaternion(&self) -> UnitQuaternion<f64> {
        self.midpoints().1
    }
    /// The same rotation as a rotation matrix (from the quaternion: orthonormal to rounding).
    fn rotation(&self) -> Rotation3<f64> {
        self.unit_quaternion().to_rotation_matrix()
    }
    /// The DCM `[alpha | beta | gamma]` from the frame's own midpoints (orthonormal up to the
    /// enclosures' widths).
    fn dcm(&self) -> Matrix3<f64> {
        let [a, b, g, _] = self.midpoints().0;
        Matrix3::from_columns(&[a, b, g])
    }
}

macro_rules! attitude {
    ($t:ty) => {
        impl Attitude for $t {
            fn midpoints(&self) -> ([Vector3<f64>; 4], UnitQuaternion<f64>) {
                (
                    [
                        vector3(&self.alpha),
                        vector3(&self.beta),
                        vector3(&self.gamma),
                        vector3(&self.k),
                    ],
                    unit_quaternion(&self.quaternion),
                )
            }
        }
    };
}

attitude!(Orientation);
attitude!(FloatOrientation);
attitude!(PreciseOrientation);
attitude!(PrintedOrientation);

impl Attitude for SolvedOrientation {
    fn midpoints(&self) -> ([Vector3<f64>; 4], UnitQuaternion<f64>) {
        match self {
            SolvedOrientation::Float(o) => o.midpoints(),
            SolvedOrientation::Precise(o) => o.midpoints(),
            SolvedOrientation::Exact(o) => o.midpoints(),
        }
    }
}
