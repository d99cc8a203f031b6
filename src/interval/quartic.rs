//! Closed-form approximations of the roots of a real quartic (Ferrari's method), in plain
//! `f64`: **no guarantee**. They serve as starting points of the Aberth iteration when a
//! caller knows a polynomial's roots as images of quartic roots (the float filter: `R`'s
//! roots are the images of the circle quartics' roots, see `docs/filter.md`), and
//! [`certify_roots_midrad_from`](super::certify_roots_midrad_from) proves whatever comes out.
//!
//! The method, for `c4 x^4 + c3 x^3 + c2 x^2 + c1 x + c0`, `c4 != 0`:
//!
//! 1. Divide by `c4` and shift `x = z - b/4` (`b = c3/c4`): `z^4 + p z^2 + q z + r`.
//! 2. For any `m`, `z^4 + p z^2 + q z + r = (z^2 + p/2 + m)^2 - (2m z^2 - q z + m^2 + p m +
//!    p^2/4 - r)`; the bracket is the perfect square `2m (z - q/(4m))^2` exactly when `m` is a
//!    root of the resolvent cubic `m^3 + p m^2 + (p^2/4 - r) m - q^2/8`. Take its largest real
//!    root (Cardano, or the trigonometric form for three real roots, then one Newton step); it
//!    is positive when `q != 0` (the cubic is `-q^2/8 < 0` at `m = 0`).
//! 3. With `s = sqrt(2m)`, the quartic factors as
//!    `(z^2 - s z + p/2 + m + q/(2s)) (z^2 + s z + p/2 + m - q/(2s))`; each quadratic is solved
//!    by the stable formula (real roots) or as a conjugate pair.
//! 4. When `m` is (numerically) zero, `q` is negligible and the quartic is biquadratic:
//!    `z^2 = (-p +- sqrt(p^2 - 4r)) / 2`.
//!
//! Accuracy: near machine precision relative to the largest root for well-separated roots
//! (a root much smaller than the largest keeps only part of it: one of size 1e-1 next to one
//! of size 1e3 comes out to about 1e-7), about the square root of it near a double root --
//! ample for starting points, which Aberth's cubic convergence finishes in a sweep or two (a
//! Newton step per root would repair the small roots, but costs the float filter more than the
//! rare second sweep it saves).

/// The four roots `(re, im)` of `c[4] x^4 + ... + c[0]` by Ferrari's method (see the module
/// documentation), or `None` when `c[4] = 0` or a step is not finite. Non-real roots come in
/// exactly conjugate pairs. **Not certified.**
///
/// ```
/// use resultant_toolkit::interval::quartic_roots;
/// // (x - 1)(x - 2)(x^2 + 1) = x^4 - 3x^3 + 3x^2 - 3x + 2
/// let z = quartic_roots(&[2.0, -3.0, 3.0, -3.0, 1.0]).unwrap();
/// for want in [(1.0, 0.0), (2.0, 0.0), (0.0, 1.0), (0.0, -1.0)] {
///     assert!(z.iter().any(|&(re, im)| (re - want.0).abs() + (im - want.1).abs() < 1e-12));
/// }
/// ```
pub fn quartic_roots(c: &[f64; 5]) -> Option<[(f64, f64); 4]> {
    if c[4] == 0.0 {
        return None;
    }
    let (b, cc, d, e) = (c[3] / c[4], c[2] / c[4], c[1] / c[4], c[0] / c[4]);
    let b2 = b * b;
    let p = cc - 0.375 * b2;
    let q = d - 0.5 * b * cc + 0.125 * b2 * b;
    let r = e - 0.25 * b * d + 0.0625 * b2 * cc - (3.0 / 256.0) * b2 * b2;
    let shift = -0.25 * b;
    let m = resolvent_root(p, q, r);
    // a size of z^2 (p and sqrt r scale as z^2): m below 1e-20 of it is the rounding noise
    // of a q that vanishes (when p = r = 0, any m > 0 takes the factored form)
    let size = p.abs() + r.abs().sqrt();
    let z = if m > 1e-20 * size && m.is_finite() {
        let s = (2.0 * m).sqrt();
        let t = q / (2.0 * s);
        let h = 0.5 * p + m;
        let [z0, z1] = quadratic_roots(-s, h + t);
        let [z2, z3] = quadratic_roots(s, h - t);
        [z0, z1, z2, z3]
    } else {
        // biquadratic: z^2 = w for the two roots w of w^2 + p w + r
        let [w0, w1] = quadratic_roots(p, r);
        let [s0, s1] = [complex_sqrt(w0), complex_sqrt(w1)];
        // (a real w gives +-sqrt(w), real or a conjugate pair; for a pair w, conj(w),
        // complex_sqrt(conj w) = conj(complex_sqrt(w)) bit for bit: two conjugate pairs)
        [s0, (-s0.0, -s0.1), s1, (-s1.0, -s1.1)]
    };
    let mut out = z;
    for (re, _) in out.iter_mut() {
        *re += shift;
    }
    out.iter()
        .all(|(re, im)| re.is_finite() && im.is_finite())
        .then_some(out)
}

/// The largest real root of the resolvent `m^3 + p m^2 + (p^2/4 - r) m - q^2/8`, polished by
/// one Newton step.
fn resolvent_root(p: f64, q: f64, r: f64) -> f64 {
    let (a2, a1, a0) = (p, 0.25 * p * p - r, -0.125 * q * q);
    // depressed: m = w - a2/3, w^3 + P w + Q
    let third = a2 / 3.0;
    let pp = a1 - a2 * third;
    let qq = 2.0 * third * third * third - a1 * third + a0;
    let disc = 0.25 * qq * qq + pp * pp * pp / 27.0;
    let w = if disc > 0.0 {
        // one real root (Cardano), the cube roots combined without cancellation
        let big = -0.5 * qq - qq.signum() * disc.sqrt();
        let u = big.cbrt();
        if u == 0.0 {
            0.0
        } else {
            u - pp / (3.0 * u)
        }
    } else {
        // three real roots: the largest by the trigonometric form
        let rho = (-pp / 3.0).max(0.0).sqrt();
        if rho == 0.0 {
            0.0
        } else {
            let cos3 = (-0.5 * qq / (rho * rho * rho)).clamp(-1.0, 1.0);
            2.0 * rho * (cos3.acos() / 3.0).cos()
        }
    };
    let m = w - third;
    // one Newton step on the undepressed cubic
    let f = ((m + a2) * m + a1) * m + a0;
    let df = (3.0 * m + 2.0 * a2) * m + a1;
    if df != 0.0 && (f / df).is_finite() {
        m - f / df
    } else {
        m
    }
}

/// The roots of `z^2 + b z + c` (real roots by the formula without cancellation, else an
/// exactly conjugate pair).
fn quadratic_roots(b: f64, c: f64) -> [(f64, f64); 2] {
    let disc = b * b - 4.0 * c;
    if disc >= 0.0 {
        let big = -0.5 * (b + b.signum() * disc.sqrt());
        if big == 0.0 {
            [(0.0, 0.0), (0.0, 0.0)]
        } else {
            [(big, 0.0), (c / big, 0.0)]
        }
    } else {
        let im = 0.5 * (-disc).sqrt();
        [(-0.5 * b, im), (-0.5 * b, -im)]
    }
}

/// The principal square root of `re + i im`.
fn complex_sqrt((re, im): (f64, f64)) -> (f64, f64) {
    if im == 0.0 {
        return if re >= 0.0 {
            (re.sqrt(), 0.0)
        } else {
            (0.0, (-re).sqrt())
        };
    }
    let modulus = re.hypot(im);
    let x = (0.5 * (modulus + re.abs())).sqrt();
    if re >= 0.0 {
        (x, 0.5 * im / x)
    } else {
        (0.5 * im.abs() / x, x.copysign(im))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// The coefficients of `prod (x - z_k)` for roots given as real ones and conjugate pairs.
    fn from_roots(roots: &[(f64, f64)]) -> [f64; 5] {
        let mut c = vec![(1.0f64, 0.0f64)];
        for &(re, im) in roots {
            let mut next = vec![(0.0, 0.0); c.len() + 1];
            for (k, &(cr, ci)) in c.iter().enumerate() {
                next[k + 1].0 += cr;
                next[k + 1].1 += ci;
                next[k].0 -= cr * re - ci * im;
                next[k].1 -= cr * im + ci * re;
            }
            c = next;
        }
        [0, 1, 2, 3, 4].map(|k| c[k].0)
    }

    /// Every planted root has a computed root within `tol` (relative to its modulus + 1), and
    /// the matching is one to one.
    fn assert_matches(planted: &[(f64, f64)], got: &[(f64, f64); 4], tol: f64) {
        let mut used = [false; 4];
        for &(re, im) in planted {
            let scale = f64::hypot(re, im) + 1.0;
            let best = (0..4)
                .filter(|&k| !used[k])
                .min_by(|&i, &k| {
                    let d = |j: usize| (got[j].0 - re).hypot(got[j].1 - im);
                    d(i).total_cmp(&d(k))
                })
                .unwrap();
            let dist = (got[best].0 - re).hypot(got[best].1 - im);
            assert!(
                dist <= tol * scale,
                "root {re} + {im}i: nearest {:?} at {dist:e} (all {got:?})",
                got[best]
            );
            used[best] = true;
        }
    }

    #[test]
    fn planted_roots_of_every_kind() {
        let cases: [&[(f64, f64)]; 6] = [
            &[(1.0, 0.0), (-2.0, 0.0), (3.5, 0.0), (0.25, 0.0)],
            &[(1.0, 0.0), (2.0, 0.0), (0.5, 1.5), (0.5, -1.5)],
            &[(-1.0, 2.0), (-1.0, -2.0), (3.0, 0.5), (3.0, -0.5)],
            // biquadratic (q = 0 after the shift): +-1, +-2i about 0.75
            &[(1.75, 0.0), (-0.25, 0.0), (0.75, 2.0), (0.75, -2.0)],
            // very different sizes
            &[(1e-3, 0.0), (10.0, 0.0), (-300.0, 0.0), (7.0, 0.0)],
            // a root at zero
            &[(0.0, 0.0), (1.0, 0.0), (-1.0, 1.0), (-1.0, -1.0)],
        ];
        for roots in cases {
            let got = quartic_roots(&from_roots(roots)).expect("finite");
            assert_matches(roots, &got, 1e-9);
        }
    }

    #[test]
    fn random_quartics_match_their_planted_roots() {
        let mut rng = ChaCha8Rng::seed_from_u64(41);
        for _ in 0..2000 {
            let mut roots: Vec<(f64, f64)> = Vec::new();
            while roots.len() < 4 {
                let re = rng.random_range(-5.0..5.0);
                if roots.len() <= 2 && rng.random_bool(0.5) {
                    let im = rng.random_range(0.1..5.0);
                    roots.push((re, im));
                    roots.push((re, -im));
                } else {
                    roots.push((re, 0.0));
                }
            }
            // keep the roots apart (the closed form loses accuracy near a double root)
            let apart = (0..4).all(|i| {
                (0..i).all(|j| (roots[i].0 - roots[j].0).hypot(roots[i].1 - roots[j].1) > 0.05)
            });
            if !apart {
                continue;
            }
            let scale = rng.random_range(0.1..10.0);
            let c = from_roots(&roots).map(|x| x * scale);
            let got = quartic_roots(&c).expect("finite");
            assert_matches(&roots, &got, 1e-6);
        }
    }

    #[test]
    fn non_real_roots_come_in_exact_conjugate_pairs() {
        let got = quartic_roots(&from_roots(&[
            (0.3, 1.1),
            (0.3, -1.1),
            (-2.0, 0.7),
            (-2.0, -0.7),
        ]))
        .unwrap();
        for &(re, im) in &got {
            assert!(got.iter().any(|&(r2, i2)| r2 == re && i2 == -im));
        }
    }

    #[test]
    fn degenerate_inputs_are_refused() {
        assert_eq!(quartic_roots(&[1.0, 2.0, 3.0, 4.0, 0.0]), None);
        assert_eq!(quartic_roots(&[1.0, f64::NAN, 3.0, 4.0, 1.0]), None);
        assert_eq!(quartic_roots(&[1.0, 2.0, f64::INFINITY, 4.0, 1.0]), None);
    }

    #[test]
    fn a_double_root_is_approximated_to_about_the_square_root_of_precision() {
        let got = quartic_roots(&from_roots(&[
            (1.0, 0.0),
            (1.0, 0.0),
            (-3.0, 0.0),
            (2.0, 0.0),
        ]))
        .unwrap();
        assert_matches(
            &[(1.0, 0.0), (1.0, 0.0), (-3.0, 0.0), (2.0, 0.0)],
            &got,
            1e-6,
        );
    }
}
