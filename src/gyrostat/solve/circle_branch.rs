//! The circle method as a branch of the pipeline: for exactly unit inputs every frame with
//! `a` along `b` lies on one circle, whose equilibria are the real roots of a quartic in the
//! circle's rational parameter `t` (complete in every branch; the cross-check of the others).

use super::super::circle::Circle;
use super::super::frame::{
    cross, gyrostatic_moment, igyrostatic_moment, iquaternion, max_residual, round_out, round_out3,
    short_point, IVec3, Vec3,
};
use super::super::input::{Problem, Symmetry};
use super::super::roots_bridge::{isolate, try_refine, IsolatedRoot};
use super::ipoint;
use super::resultant_pipeline::factor_root_shared;
use super::{Branch, Orientation, Realises, SolveOptions};
use crate::exact::{Rational, RationalInterval};
use crate::poly::{QPoly, ZPoly};

impl Problem {
    /// The orientations realising `b` by the circle method (exactly unit inputs only; empty
    /// otherwise), each marked as realising `b` (or `both` when `a_beta = 0`). The second
    /// value is `true` if the whole circle is a continuum of equilibria.
    pub fn circle_orientations(&self, options: &SolveOptions) -> (Vec<Orientation>, bool) {
        let Ok(circle) = Circle::new(self) else {
            return (Vec::new(), false);
        };
        if circle.is_continuum() {
            return (Vec::new(), true);
        }
        let realises = if self.b()[1] == 0u32 {
            Realises::Both
        } else {
            Realises::B
        };
        // a symmetric body has no R (its orientations report multiplicity 0)
        let rz = if self.symmetry() == Symmetry::Triaxial {
            self.resultant().to_primitive_zpoly()
        } else {
            ZPoly::zero()
        };
        let roots_r = if rz.is_zero() {
            Vec::new()
        } else {
            rz.squarefree_decomposition()
        };
        let g = circle.quartic().to_primitive_zpoly();
        let mut out = Vec::new();
        let mut ts: Vec<Option<(ZPoly, IsolatedRoot)>> = Vec::new();
        if g.degree().unwrap_or(0) > 0 {
            for root in isolate(&g.squarefree_part()) {
                ts.push(Some((g.squarefree_part(), root)));
            }
        }
        if circle.infinity_is_root() {
            ts.push(None);
        }
        for t in ts {
            let mut bits = options.bits;
            for _ in 0..6 {
                if let Some(o) =
                    self.circle_at(&circle, t.as_ref(), bits, options, realises, &roots_r)
                {
                    out.push(o);
                    break;
                }
                bits *= 2;
            }
        }
        (out, false)
    }

    fn circle_at(
        &self,
        circle: &Circle,
        t: Option<&(ZPoly, IsolatedRoot)>,
        bits: u64,
        options: &SolveOptions,
        realises: Realises,
        roots_r: &[ZPoly],
    ) -> Option<Orientation> {
        let j = self.moments();
        let (frame_i, frame_m): ([IVec3; 3], [Vec3; 3]) = match t {
            None => {
                let f = circle.frame_at_infinity();
                (f.clone().map(|v| v.map(|c| ipoint(&c))), f)
            }
            Some((g, root)) => {
                // the quartic's isolating interval fails its exact check only if the
                // precondition is broken: no orientation from this `t` at this precision
                let r = try_refine(g, root, bits).ok()?;
                let ti = RationalInterval::new(r.lo.clone(), r.hi.clone());
                let den = RationalInterval::point(Rational::from(1u32)).add(&ti.square());
                let nums = circle.numerators_ref();
                let prec = bits + 32;
                let fi = nums.clone().map(|n| {
                    n.map(|c| round_out(&c.eval_interval(&ti).div(&den).expect("1+t^2 > 0"), prec))
                });
                (fi, circle.frame_at(&short_point(&ti, prec)))
            }
        };
        let frame_i_ref = [frame_i[0].clone(), frame_i[1].clone(), frame_i[2].clone()];
        let [alpha, beta, gamma] = frame_i;
        let k = round_out3(
            &igyrostatic_moment(j, &alpha, &beta, &gamma, &options.k_beta),
            bits + 32,
        );
        let quaternion = iquaternion(&alpha, &beta, &gamma, bits + 8)?;
        // the zero pattern of the frame, decided exactly: a component vanishes at the root t
        // of the square-free quartic iff its numerator shares that root (a gcd), at
        // t = infinity iff the exact rational component is 0
        let zero_at = |col: usize, i: usize| -> bool {
            match t {
                None => frame_m[col][i] == 0u32,
                // an enclosure that excludes 0 decides at once
                Some(_) if frame_i_ref[col][i].sign().is_some_and(|s| s != 0) => false,
                Some((g, root)) => {
                    let n = &circle.numerators_ref()[col][i];
                    n.is_zero() || factor_root_shared(g, root, &n.to_primitive_zpoly())
                }
            }
        };
        let alpha_zero = [0, 1, 2].map(|i| zero_at(0, i));
        let gamma_zero = [0, 1, 2].map(|i| zero_at(2, i));
        // a symmetric body's orientations have exact zeros (alpha_s = 0 or gamma_s = 0, and
        // beta_s = +-1 where both): print them as 0, as the triaxial special groups do
        let (alpha, beta, gamma) = if self.symmetry() == Symmetry::Triaxial {
            (alpha, beta, gamma)
        } else {
            let exact = |col: usize, v: IVec3| -> IVec3 {
                let mut v = v;
                for (i, c) in v.iter_mut().enumerate() {
                    if zero_at(col, i) {
                        *c = ipoint(&Rational::from(0u32));
                    }
                }
                v
            };
            (exact(0, alpha), exact(1, beta), exact(2, gamma))
        };
        // groups 1-4 are the triaxial body's special branches: a symmetric body's orientations
        // are all `circle`
        let branch = if self.symmetry() == Symmetry::Triaxial {
            Branch::special_group(alpha_zero, gamma_zero).unwrap_or(Branch::Circle)
        } else {
            Branch::Circle
        };
        // y = gamma2/gamma1 and x = alpha2/alpha3 where the denominator is not exactly 0 (an
        // enclosure that still contains 0 asks for more bits)
        let ratio = |num: &RationalInterval, den: &RationalInterval, zero: bool| {
            if zero {
                Ok(None)
            } else {
                num.div(den)
                    .map(|v| Some(round_out(&v, bits + 32)))
                    .ok_or(())
            }
        };
        let y = ratio(&gamma[1], &gamma[0], gamma_zero[0]).ok()?;
        let x = ratio(&alpha[1], &alpha[2], alpha_zero[2]).ok()?;
        // the multiplicity of y as a root of R, exactly: y(t) = N_gamma2(t)/N_gamma1(t) is a
        // root of the square-free factor f (degree m) iff t is a root of
        // N_gamma1^m f(N_gamma2/N_gamma1)
        let is_root_of = |f: &ZPoly| -> bool {
            let m = f.degree().unwrap_or(0);
            if m == 0 {
                return false;
            }
            match t {
                None => f.sign_at(&(&frame_m[2][1] / &frame_m[2][0])) == 0,
                Some((g, root)) => {
                    let nums = circle.numerators_ref();
                    let (n1, n2) = (&nums[2][0], &nums[2][1]);
                    let fq = f.to_qpoly();
                    let mut h = QPoly::zero();
                    for k in 0..=m {
                        let c = fq.coeff(k);
                        if c != 0u32 {
                            h = h.add(&n2.pow(k as u32).mul(&n1.pow((m - k) as u32)).scale(&c));
                        }
                    }
                    h.is_zero() || factor_root_shared(g, root, &h.to_primitive_zpoly())
                }
            }
        };
        let nonconstant: Vec<usize> = (0..roots_r.len())
            .filter(|&i| roots_r[i].degree().unwrap_or(0) > 0)
            .collect();
        let multiplicity = if y.is_none() {
            0
        } else if x.is_some() && nonconstant.len() == 1 {
            // alpha3 != 0 and gamma1 != 0: (x, y) is a common root of F1 and F2, so R(y) = 0,
            // (F1, F2 hold for every orientation with finite x, y, even if a_alpha or a_gamma is
            // 0), and R has a single square-free factor: y is its root
            nonconstant[0] + 1
        } else {
            roots_r.iter().position(is_root_of).map_or(0, |i| i + 1)
        };
        let [am, bm, gm] = frame_m;
        let _ = bm;
        let km = gyrostatic_moment(j, &am, &cross(&gm, &am), &gm, &options.k_beta);
        let residual = max_residual(j, self.a(), self.b(), &am, &gm, &km);
        Some(Orientation {
            branch,
            realises,
            y,
            x,
            multiplicity,
            alpha,
            beta,
            gamma,
            k,
            quaternion,
            residual,
        })
    }
}
