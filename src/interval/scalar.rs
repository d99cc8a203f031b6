//! Number types the models are evaluated in (the magnetic model's formulas, `src/magnetic/force.rs`): `f64` (fast, uncertified), [`Interval`] (certified
//! enclosures) and forward-mode dual numbers [`Dual`] over either (exact derivatives).
//!
//! Every formula of the model is written once, generic over [`Scalar`]; evaluating it on
//! `Dual<Dual<Interval, N>, M>` gives certified enclosures of the value, the gradient and the
//! second derivatives, with no finite differences (those appear only as a cross-check in tests).

use super::Interval;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// A number type closed under the field operations, `sin` and `cos`.
///
/// For [`Interval`] every operation returns an enclosure of the exact result; for [`Dual`] the
/// derivative parts are propagated by the chain rule exactly (over the base type).
pub trait Scalar:
    Clone
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// The constant `c` (an exact double).
    fn cst(c: f64) -> Self;
    /// An enclosure of the rational `n / d` (exact for `f64` up to rounding).
    fn ratio(n: i64, d: i64) -> Self;
    /// The sine.
    fn sin(&self) -> Self;
    /// The cosine.
    fn cos(&self) -> Self;
    /// The value part as an [`Interval`] (the value itself for `Interval`, a point for `f64`).
    fn value_interval(&self) -> Interval;
    /// Lifts an enclosure into this type: the interval itself for `Interval`, its midpoint for
    /// `f64` (the uncertified fast path), a constant for [`Dual`].
    fn from_interval(x: Interval) -> Self;
    /// `(sin, cos)` together (one argument reduction where the type allows it).
    fn sin_cos(&self) -> (Self, Self) {
        (self.sin(), self.cos())
    }
    /// `self^2`.
    fn sq(&self) -> Self {
        self.clone() * self.clone()
    }
}

impl Scalar for f64 {
    fn cst(c: f64) -> f64 {
        c
    }
    fn ratio(n: i64, d: i64) -> f64 {
        n as f64 / d as f64
    }
    fn sin(&self) -> f64 {
        f64::sin(*self)
    }
    fn cos(&self) -> f64 {
        f64::cos(*self)
    }
    fn value_interval(&self) -> Interval {
        Interval::point(*self)
    }
    fn from_interval(x: Interval) -> f64 {
        x.mid()
    }
}

impl Scalar for Interval {
    fn cst(c: f64) -> Interval {
        Interval::point(c)
    }
    fn ratio(n: i64, d: i64) -> Interval {
        Interval::ratio(n, d)
    }
    fn sin(&self) -> Interval {
        Interval::sin(self)
    }
    fn cos(&self) -> Interval {
        Interval::cos(self)
    }
    fn value_interval(&self) -> Interval {
        *self
    }
    fn from_interval(x: Interval) -> Interval {
        x
    }
    fn sq(&self) -> Interval {
        self.sqr()
    }
    fn sin_cos(&self) -> (Interval, Interval) {
        Interval::sin_cos(self)
    }
}

/// A first-order forward dual number `v + sum_i d_i e_i` in `N` directions over a base scalar
/// `S`, with `e_i e_j = 0`. Nesting (`Dual<Dual<S, N>, M>`) gives second derivatives.
#[derive(Clone, Debug, PartialEq)]
pub struct Dual<S, const N: usize> {
    /// The value.
    pub v: S,
    /// The partial derivatives.
    pub d: [S; N],
}

impl<S: Scalar, const N: usize> Dual<S, N> {
    /// A constant (all derivatives zero).
    pub fn constant(v: S) -> Self {
        Dual {
            v,
            d: std::array::from_fn(|_| S::cst(0.0)),
        }
    }
    /// The `i`-th independent variable with value `v` (derivative 1 in direction `i`).
    pub fn variable(v: S, i: usize) -> Self {
        let mut x = Self::constant(v);
        x.d[i] = S::cst(1.0);
        x
    }
}

impl<S: Scalar, const N: usize> Add for Dual<S, N> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        let mut d = self.d;
        for (a, b) in d.iter_mut().zip(o.d) {
            *a = a.clone() + b;
        }
        Dual { v: self.v + o.v, d }
    }
}

impl<S: Scalar, const N: usize> Sub for Dual<S, N> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        let mut d = self.d;
        for (a, b) in d.iter_mut().zip(o.d) {
            *a = a.clone() - b;
        }
        Dual { v: self.v - o.v, d }
    }
}

impl<S: Scalar, const N: usize> Neg for Dual<S, N> {
    type Output = Self;
    fn neg(self) -> Self {
        Dual {
            v: -self.v,
            d: self.d.map(|a| -a),
        }
    }
}

#[allow(clippy::suspicious_arithmetic_impl)] // the product rule
impl<S: Scalar, const N: usize> Mul for Dual<S, N> {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        let d = std::array::from_fn(|i| {
            self.d[i].clone() * o.v.clone() + self.v.clone() * o.d[i].clone()
        });
        Dual { v: self.v * o.v, d }
    }
}

#[allow(clippy::suspicious_arithmetic_impl)] // the quotient rule
impl<S: Scalar, const N: usize> Div for Dual<S, N> {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        let v = self.v.clone() / o.v.clone();
        let d =
            std::array::from_fn(|i| (self.d[i].clone() - v.clone() * o.d[i].clone()) / o.v.clone());
        Dual { v, d }
    }
}

impl<S: Scalar, const N: usize> Scalar for Dual<S, N> {
    fn cst(c: f64) -> Self {
        Self::constant(S::cst(c))
    }
    fn ratio(n: i64, d: i64) -> Self {
        Self::constant(S::ratio(n, d))
    }
    fn sin(&self) -> Self {
        self.sin_cos().0
    }
    fn cos(&self) -> Self {
        self.sin_cos().1
    }
    fn sin_cos(&self) -> (Self, Self) {
        let (s, c) = self.v.sin_cos();
        let ds = std::array::from_fn(|i| c.clone() * self.d[i].clone());
        let dc = std::array::from_fn(|i| -(s.clone() * self.d[i].clone()));
        (Dual { v: s, d: ds }, Dual { v: c, d: dc })
    }
    fn value_interval(&self) -> Interval {
        self.v.value_interval()
    }
    fn from_interval(x: Interval) -> Self {
        Self::constant(S::from_interval(x))
    }
}

/// Lifting a model parameter of type `T` into the scalar type `Self` the model is evaluated in:
/// the identity for `Interval -> Interval` and `Fx -> Fx`, the midpoint for `Interval -> f64`
/// (the uncertified fast path), a constant for dual numbers.
pub trait Lift<T>: Scalar {
    /// `t` as a value of `Self`.
    fn lift(t: &T) -> Self;
}

impl Lift<Interval> for f64 {
    fn lift(t: &Interval) -> f64 {
        t.mid()
    }
}

impl Lift<Interval> for Interval {
    fn lift(t: &Interval) -> Interval {
        *t
    }
}

impl<T, S: Lift<T>, const N: usize> Lift<T> for Dual<S, N> {
    fn lift(t: &T) -> Self {
        Self::constant(S::lift(t))
    }
}
