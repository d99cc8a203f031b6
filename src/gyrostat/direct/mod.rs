//! The direct problem: every relative equilibrium of a gyrostat on a circular orbit for given
//! principal moments `J` and gyrostatic moment `k`, with a certified count.
//!
//! An equilibrium is a right-handed orthonormal frame `(alpha, beta, gamma)` (orbital axes in
//! body coordinates: along-track, orbit normal, radial) with
//! `beta x (J beta + k) = 3 gamma x J gamma`.
//!
//! Method (derivation and failure modes in `docs/direct.md`): the equations are reduced to the
//! along-track axis `alpha`. If `alpha` is not an eigenvector of `J`, then with
//! `m = alpha x J alpha`, `n = m x alpha`, the frame is an equilibrium iff
//! `G1 = |m|^2 - (alpha.k)^2 = 0` and `G2 = 4 m.J.n - (alpha.k)(m.k) = 0` on the unit sphere,
//! and then `gamma = -m/(alpha.k)`, `beta = gamma x alpha` (the *generic branch*, every point a
//! different equilibrium, `alpha` and `-alpha` both). The curves are projected from a generic
//! rational point of the projective plane, the resultant (degree 20 = 8 complex isotropic
//! points, removed exactly, + 12) is isolated exactly, the real eigenvector points that satisfy
//! the equations without being generic equilibria are divided out exactly, and each real root
//! is lifted through the first subresultant, whose leading coefficient is proved nonzero there.
//! Every check that fails rejects the projection and another one is tried. If `alpha` is an
//! eigenvector (the *eigenvector branch*: `k` with a zero component, or a symmetric body), the
//! remaining condition is one polynomial equation of degree at most 4 on a circle.
//!
//! ```
//! use resultant_toolkit::gyrostat::direct::{DirectOptions, DirectProblem};
//! let p = DirectProblem::new(["1.1", "1.5", "1.9"].map(Into::into),
//!     ["0.3", "-0.2", "0.25"].map(Into::into)).unwrap();
//! let s = p.solve(&DirectOptions::default()).unwrap();
//! assert_eq!(s.count(), Some(16));
//! // k = 0: the 24 axis-aligned equilibria
//! let p0 = DirectProblem::new(["1", "2", "3"].map(Into::into), ["0", "0", "0"].map(Into::into)).unwrap();
//! assert_eq!(p0.solve(&DirectOptions::default()).unwrap().count(), Some(24));
//! ```

mod attitude;
mod bifurcation;
mod continua;
mod dyadic;
mod eliminant;
mod lyapunov;
mod reconstruct;
pub mod report;
mod special;

pub use attitude::{apply_conventions_direct, direct_attitudes, Attitude};
pub use bifurcation::{bifurcations, kappa_enclosure, BifurcationInterval, Bifurcations};
pub use continua::ContinuumFamily;
pub use lyapunov::LyapunovTest;

use crate::exact::{f64_exact, parse_number, Integer, Rational, RationalInterval};
use crate::gyrostat::frame::{IVec3, Vec3};
use crate::gyrostat::input::Number;
use thiserror::Error;

/// Validated data of the direct problem: `0 < J1 <= J2 <= J3` and any `k`, exact rationals.
/// Serde (write only): `{"j": [..], "k": [..]}`, exact strings.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct DirectProblem {
    #[serde(with = "crate::exact::serde_rational::array3")]
    j: Vec3,
    #[serde(with = "crate::exact::serde_rational::array3")]
    k: Vec3,
}

/// A bad input of the direct problem: the field (`"J"` or `"k"`) and the reason.
#[derive(Debug, Clone, PartialEq, Eq, Error, serde::Serialize)]
#[error("{field}: {reason}")]
pub struct DirectInputError {
    /// `"J"` or `"k"`.
    pub field: &'static str,
    /// What is wrong.
    pub reason: String,
}

/// Why no certified answer was given (serde: `{"undecided": {"reason": ..}}`).
#[derive(Debug, Clone, PartialEq, Eq, Error, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum DirectError {
    /// Every projection tried was rejected, or an enclosure could not be made tight enough.
    #[error("undecided: {reason}")]
    Undecided {
        /// What failed.
        reason: String,
    },
}

/// Options of [`DirectProblem::solve`].
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct DirectOptions {
    /// Bits of the enclosures (absolute width about `2^-bits` for well-conditioned cases).
    pub bits: u64,
    /// Projections tried before giving up (each is a different random change of coordinates).
    pub max_projections: u32,
}

impl Default for DirectOptions {
    fn default() -> Self {
        DirectOptions {
            bits: 128,
            max_projections: 12,
        }
    }
}

impl DirectOptions {
    /// Enough bits to certify `digits` significant digits in well-conditioned cases.
    pub fn for_digits(digits: usize) -> Self {
        DirectOptions {
            bits: (digits as f64 * std::f64::consts::LOG2_10).ceil() as u64 + 48,
            ..Default::default()
        }
    }
}

/// Which branch of the method found an equilibrium (serde: `"generic"`, `"eigenvector"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum EquilibriumBranch {
    /// `alpha` is not an eigenvector of `J` (the resultant pipeline).
    Generic,
    /// `alpha` is an eigenvector of `J` (the circle equation).
    Eigenvector,
}

/// One relative equilibrium, as rigorous enclosures (every interval contains the true value).
///
/// Serde (write only): every field, each enclosure `{"lo", "hi"}` as exact strings (the
/// certified decimal contract of `equilibria --format json` is
/// [`report::EquilibriaReport`]).
#[derive(Debug, Clone, serde::Serialize)]
pub struct Equilibrium {
    /// The branch that found it.
    pub branch: EquilibriumBranch,
    /// `true` if it is a multiple solution (on the bifurcation set: a double root of the
    /// eliminant); it is still one proved, isolated equilibrium.
    pub degenerate: bool,
    /// Along-track axis in body coordinates.
    pub alpha: IVec3,
    /// Orbit normal in body coordinates.
    pub beta: IVec3,
    /// Local vertical in body coordinates (`gamma = alpha x beta`).
    pub gamma: IVec3,
    /// `C = [alpha | beta | gamma]` (row `i`: body axis `i`), orbital -> body.
    pub dcm: [IVec3; 3],
    /// Unit quaternion `(w, x, y, z)`, scalar first, of `C` (`v_body = q v_orbital q^-1`), as
    /// the crate's [`crate::gyrostat::Orientation`].
    pub quaternion: [RationalInterval; 4],
    /// Maximum absolute residual of the equation and of orthonormality at the midpoints of
    /// the enclosures (exact rational).
    #[serde(with = "crate::exact::serde_rational")]
    pub residual: Rational,
    /// Enclosure of `beta x (J beta + k) - 3 gamma x J gamma` over the enclosures: contains 0.
    pub equation_enclosure: IVec3,
    /// Sylvester's criterion on the enclosure of the stiffness matrix `C` (PROBLEM.md 4).
    pub lyapunov: LyapunovTest,
    /// The verdict of the classifier of [`crate::gyrostat::stability`] (lyapunov, gyroscopic,
    /// unstable, undecided) on the enclosures, with its reason.
    pub stability: crate::gyrostat::stability::Verdict,
}

/// The answer of [`DirectProblem::solve`]. Serde (write only): every field, enclosures
/// exactly (the JSON contract of `equilibria` is [`report::EquilibriaReport`]).
#[derive(Debug, Clone, serde::Serialize)]
pub struct DirectSolution {
    /// `Some(reason)` if the equilibria are not isolated (a continuum): no count is given.
    pub continuum: Option<String>,
    /// For a continuum: every family of equilibria, exactly enumerated (docs/direct.md,
    /// "Symmetric bodies"; none of them is isolated). Empty otherwise.
    pub continua: Vec<ContinuumFamily>,
    /// Every equilibrium (empty for a continuum), in a deterministic order.
    pub equilibria: Vec<Equilibrium>,
    /// How many projections were tried (1 unless a projection was rejected).
    pub projections_tried: u32,
}

impl DirectSolution {
    /// The certified number of equilibria, `None` for a continuum.
    pub fn count(&self) -> Option<usize> {
        self.continuum.is_none().then_some(self.equilibria.len())
    }
}

fn resolve(n: &Number, field: &'static str, i: usize) -> Result<Rational, DirectInputError> {
    let bad = |reason: String| DirectInputError { field, reason };
    match n {
        Number::Exact(q) => Ok(q.clone()),
        Number::Text(s) => parse_number(s).map_err(|e| bad(format!("component {}: {e}", i + 1))),
        Number::Float(x) => {
            f64_exact(*x).ok_or_else(|| bad(format!("component {} is not finite ({x})", i + 1)))
        }
    }
}

impl DirectProblem {
    /// Parses and validates `J` (`0 < J1 <= J2 <= J3`) and `k` (decimals and floats taken at
    /// their exact values). Errors name the field.
    pub fn new(j: [Number; 3], k: [Number; 3]) -> Result<Self, DirectInputError> {
        let jv = [0, 1, 2]
            .map(|i| resolve(&j[i], "J", i))
            .into_iter()
            .collect::<Result<Vec<_>, _>>()?;
        let kv = [0, 1, 2]
            .map(|i| resolve(&k[i], "k", i))
            .into_iter()
            .collect::<Result<Vec<_>, _>>()?;
        Self::from_rationals(
            [jv[0].clone(), jv[1].clone(), jv[2].clone()],
            [kv[0].clone(), kv[1].clone(), kv[2].clone()],
        )
    }

    /// Validates exact data.
    pub fn from_rationals(j: Vec3, k: Vec3) -> Result<Self, DirectInputError> {
        if j.iter().any(|x| *x <= 0u32) {
            return Err(DirectInputError {
                field: "J",
                reason: "principal moments must be positive".into(),
            });
        }
        if !(j[0] <= j[1] && j[1] <= j[2]) {
            return Err(DirectInputError {
                field: "J",
                reason: "principal moments must be ordered J1 <= J2 <= J3".into(),
            });
        }
        Ok(DirectProblem { j, k })
    }

    /// The moments.
    pub fn j(&self) -> &Vec3 {
        &self.j
    }

    /// The gyrostatic moment.
    pub fn k(&self) -> &Vec3 {
        &self.k
    }

    /// The common denominator `D` of `J` and `k`, as a rational.
    fn denominator(&self) -> Rational {
        let mut d = Integer::from(1u32);
        for q in self.j.iter().chain(self.k.iter()) {
            d = lcm(&d, &Integer::from(q.denominator_ref().clone()));
        }
        Rational::from(d)
    }

    /// Integer data `D (J - J1 I)`, `D k` with `D` the common denominator.
    fn integer_data(&self) -> ([Integer; 3], [Integer; 3]) {
        let shifted: Vec3 = [0, 1, 2].map(|i| &self.j[i] - &self.j[0]);
        let mut d = Integer::from(1u32);
        for q in shifted.iter().chain(self.k.iter()) {
            let den = Integer::from(q.denominator_ref().clone());
            d = lcm(&d, &den);
        }
        let dq = Rational::from(d);
        let toi = |q: &Rational| -> Integer {
            let v = q * &dq;
            Integer::try_from(v).expect("integral after scaling")
        };
        (shifted.map(|q| toi(&q)), self.k.clone().map(|q| toi(&q)))
    }

    /// Every relative equilibrium of the gyrostat with moments `J` and gyrostatic moment `k`
    /// on the circular orbit, certified, with its stability verdict.
    ///
    /// What it computes (`docs/direct.md`): the orbit normal `beta` of each equilibrium from the
    /// two equations `E4`, `E5` on the unit sphere, by resultants after a random rational
    /// change of coordinates, the secular points (`J beta + k` parallel to `beta`) removed
    /// exactly; then `gamma`, `alpha`, the DCM and the quaternion. The special classes (`k = 0`:
    /// the 24 axis-aligned equilibria; `k` along an axis or in a principal plane; symmetric
    /// bodies, where continua appear) are recognised exactly first.
    ///
    /// Guarantee: [`DirectSolution::count`] is the exact number of equilibria (8 to 24 for a
    /// generic `k`), every enclosure contains its equilibrium, and each verdict is proved
    /// ([`crate::gyrostat::stability`]); a continuum is reported as such, with its families
    /// and no count.
    ///
    /// Cost: about 1 ms for small rational data on one core (`cargo bench --bench direct`;
    /// `docs/performance.md`), growing with the bit size of `J` and `k` and with
    /// `opts.bits`.
    ///
    /// Errors: [`DirectError::Undecided`] with the reason when no projection passed every
    /// exact check within `opts.max_projections` (a projection that does not separate the
    /// solutions is rejected, never used). Panics: none for a validated [`DirectProblem`].
    ///
    /// # Examples
    ///
    /// ```
    /// use resultant_toolkit::gyrostat::direct::{DirectOptions, DirectProblem};
    /// use resultant_toolkit::gyrostat::Number;
    /// let n = |s: &str| Number::Text(s.into());
    /// // k = 0: the 24 axis-aligned equilibria of the rigid body
    /// let rigid = DirectProblem::new([n("1"), n("2"), n("3")], [n("0"), n("0"), n("0")]).unwrap();
    /// assert_eq!(rigid.solve(&DirectOptions::default()).unwrap().count(), Some(24));
    /// // a generic small k: between 8 and 24, each with a proved verdict
    /// let p = DirectProblem::new([n("1"), n("2"), n("3")], [n("1/10"), n("1/5"), n("3/10")]).unwrap();
    /// let s = p.solve(&DirectOptions::default()).unwrap();
    /// let count = s.count().unwrap();
    /// assert!((8..=24).contains(&count));
    /// assert_eq!(s.equilibria.len(), count);
    /// ```
    pub fn solve(&self, opts: &DirectOptions) -> Result<DirectSolution, DirectError> {
        self.solve_with(opts, true)
    }

    /// [`DirectProblem::solve`] with the generic branch reconstructed by the rational-interval
    /// code only (the reference that the dyadic reconstruction reproduces value for value; see
    /// `docs/direct.md`). For the tests that compare the two; slower, same answer.
    #[doc(hidden)]
    pub fn solve_rational_reconstruction(
        &self,
        opts: &DirectOptions,
    ) -> Result<DirectSolution, DirectError> {
        self.solve_with(opts, false)
    }

    fn solve_with(
        &self,
        opts: &DirectOptions,
        dyadic: bool,
    ) -> Result<DirectSolution, DirectError> {
        let cases = match special::cases(&self.j, &self.k) {
            Ok(c) => c,
            Err(reason) => {
                let continua =
                    continua::families(&self.j, &self.k, opts.bits.max(32)).unwrap_or_default();
                return Ok(DirectSolution {
                    continuum: Some(reason),
                    continua,
                    equilibria: Vec::new(),
                    projections_tried: 0,
                });
            }
        };
        let (jz, kz) = self.integer_data();
        // the reconstruction runs on the integer data D J, D k (the equilibria do not change,
        // and dyadic enclosures times integers stay dyadic: no gcds in the interval arithmetic)
        let d = self.denominator();
        let jd: Vec3 = [0, 1, 2].map(|i| &self.j[i] * &d);
        let kd: Vec3 = [0, 1, 2].map(|i| &self.k[i] * &d);
        let spurious: Vec<Vec3> = cases.iter().map(|c| c.dir.clone()).collect();
        let mut reasons = Vec::new();
        let mut proj = None;
        let mut tried = 0;
        for attempt in 0..opts.max_projections {
            tried = attempt + 1;
            match eliminant::project(eliminant::matrix(attempt), &jz, &kz, &spurious) {
                Ok(p) => {
                    proj = Some(p);
                    break;
                }
                Err(eliminant::Rejection::ZeroResultant) if attempt >= 2 => {
                    return Err(DirectError::Undecided {
                        reason: "G1 and G2 share a common component (the resultant vanishes \
                                 in every projection): a continuum of complex or real \
                                 solutions that this method does not classify"
                            .into(),
                    });
                }
                Err(r) => reasons.push(r.as_str()),
            }
        }
        let Some(proj) = proj else {
            return Err(DirectError::Undecided {
                reason: format!(
                    "no generic projection among {} tried: {}",
                    opts.max_projections,
                    reasons.join("; ")
                ),
            });
        };
        let prec = opts.bits.max(32);
        let reconstructions: &[GenericReconstruction] = if dyadic {
            &[dyadic::generic, reconstruct::generic]
        } else {
            &[reconstruct::generic]
        };
        let mut out = Vec::new();
        for pt in &proj.points {
            let mut bits = prec;
            let mut done = None;
            for _ in 0..4 {
                let mut x = pt.x.clone();
                x.refine(bits as i64 + 16);
                let (lo, hi) = x.interval();
                let xi = RationalInterval::new(lo, hi);
                // the dyadic reconstruction (the same enclosures, no gcds), else the rational
                // one (a non-dyadic input, or a failed enclosure that the rational code then
                // reports the same way)
                if let Some(e) = reconstructions.iter().find_map(|generic| {
                    generic(
                        &jd,
                        &kd,
                        &proj.t,
                        &proj.s11,
                        &proj.s10,
                        &xi,
                        pt.multiple,
                        bits,
                        &d,
                    )
                }) {
                    done = Some(e);
                    break;
                }
                bits *= 2;
            }
            let Some([a, b]) = done else {
                return Err(DirectError::Undecided {
                    reason: "an enclosure of a generic equilibrium could not be made to exclude \
                             alpha.k = 0"
                        .into(),
                });
            };
            out.push(a);
            out.push(b);
        }
        for c in &cases {
            for t in special::parameters(c) {
                let Some([a, b]) = special::equilibria(&jd, &kd, c, &t, prec, &d) else {
                    return Err(DirectError::Undecided {
                        reason: "an enclosure on the eigenvector branch failed".into(),
                    });
                };
                out.push(a);
                out.push(b);
            }
        }
        Ok(DirectSolution {
            continuum: None,
            continua: Vec::new(),
            equilibria: out,
            projections_tried: tried,
        })
    }
}

fn lcm(a: &Integer, b: &Integer) -> Integer {
    use crate::exact::traits::Gcd;
    let g = Integer::from(a.unsigned_abs_ref().gcd(b.unsigned_abs_ref()));
    Integer::from((a * b).unsigned_abs_ref().clone()) / g
}

/// A reconstruction of the generic branch (`dyadic::generic`, `reconstruct::generic`: the same
/// arguments, the same answer value for value, or `None`).
type GenericReconstruction = fn(
    &[Rational; 3],
    &[Rational; 3],
    &[[Integer; 3]; 3],
    &crate::poly::ZPoly,
    &crate::poly::ZPoly,
    &RationalInterval,
    bool,
    u64,
    &Rational,
) -> Option<[Equilibrium; 2]>;
