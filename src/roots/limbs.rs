//! The homogenised Horner scheme of [`super::dyadic::eval_dyadic`] on raw 64-bit limbs, for
//! the common case of a short point (`c` of at most [`MAX_POINT_LIMBS`] limbs), `k >= 0`.
//!
//! The value `2^(k n) p(c / 2^k) = sum a_i c^i 2^(k (n - i))` is an integer; Horner's scheme
//! `acc <- acc c + a_i 2^(k (n - i))` computes it exactly. Here the accumulator is a
//! sign-magnitude number on one reused limb buffer: the product by `c` is a schoolbook
//! multiply-accumulate into a second buffer (the two are swapped), and each coefficient is added
//! or subtracted **in place** at its limb offset, with no shifted temporary and no allocation
//! per step (the general big-integer path allocates a shifted copy of every coefficient and a
//! new product each step). Every operation is exact integer arithmetic; the tests compare it
//! with the general path.

use crate::exact::{Integer, Natural};
use std::cmp::Ordering;

/// Longest point `|c|`, in limbs, handled here (the product's cost grows with it; the
/// general path's subquadratic multiplication is not needed below this).
pub(super) const MAX_POINT_LIMBS: usize = 8;

/// `2^(k n) p(c / 2^k)` for `k >= 0` (`n = a.len() - 1 >= 1`), exactly; `None` when `|c|` has
/// more than [`MAX_POINT_LIMBS`] limbs (the caller uses the general path).
pub(super) fn eval_dyadic_limbs(a: &[Integer], c: &Integer, k: u64) -> Option<Integer> {
    let cm = c.unsigned_abs_ref();
    let m = cm.limb_count() as usize;
    if m > MAX_POINT_LIMBS || a.len() < 2 {
        return None;
    }
    let mut cl = [0u64; MAX_POINT_LIMBS];
    for (x, l) in cl.iter_mut().zip(cm.limbs()) {
        *x = l;
    }
    let cl = &cl[..m];
    let cneg = *c < 0;
    thread_local! {
        // the accumulator, the product buffer and the shifted coefficient, reused across calls
        static BUFS: std::cell::RefCell<(Vec<u64>, Vec<u64>, Vec<u64>)> =
            const { std::cell::RefCell::new((Vec::new(), Vec::new(), Vec::new())) };
    }
    BUFS.with(|b| {
        let mut b = b.borrow_mut();
        let (acc, tmp, scratch) = &mut *b;
        Some(horner(a, cl, cneg, k, acc, tmp, scratch))
    })
}

/// The scheme of [`eval_dyadic_limbs`] on the given buffers.
fn horner(
    a: &[Integer],
    cl: &[u64],
    cneg: bool,
    k: u64,
    acc: &mut Vec<u64>,
    tmp: &mut Vec<u64>,
    scratch: &mut Vec<u64>,
) -> Integer {
    let n = a.len() - 1;
    acc.clear();
    acc.extend(a[n].unsigned_abs_ref().limbs());
    let mut neg = a[n] < 0;
    for (j, ai) in a[..n].iter().rev().enumerate() {
        // acc <- acc * c
        if cl.is_empty() {
            acc.clear();
        } else if !acc.is_empty() {
            mul_into(acc, cl, tmp);
            std::mem::swap(acc, tmp);
            neg ^= cneg;
        }
        if *ai != 0 {
            let s = k * (j as u64 + 1);
            add_shifted(acc, &mut neg, ai.unsigned_abs_ref(), *ai < 0, s, scratch);
        }
        if acc.is_empty() {
            neg = false;
        }
    }
    let mag = Natural::from_limbs_asc(acc);
    Integer::from_sign_and_abs(!neg, mag)
}

/// `out = x * y` (magnitudes, limbs lowest first, `x`, `y` nonempty, trimmed output).
fn mul_into(x: &[u64], y: &[u64], out: &mut Vec<u64>) {
    out.clear();
    out.resize(x.len() + y.len(), 0);
    let xl = x.len();
    for (j, &yj) in y.iter().enumerate() {
        if yj == 0 {
            continue;
        }
        let mut carry: u64 = 0;
        let (body, rest) = out[j..].split_at_mut(xl);
        for (o, &xi) in body.iter_mut().zip(x) {
            let t = (xi as u128) * (yj as u128) + (*o as u128) + (carry as u128);
            *o = t as u64;
            carry = (t >> 64) as u64;
        }
        rest[0] = carry;
    }
    trim(out);
}

fn trim(v: &mut Vec<u64>) {
    while v.last() == Some(&0) {
        v.pop();
    }
}

/// `(neg, acc) <- (neg, acc) + (bneg, |b| 2^s)`: signed sum of magnitudes, in place.
fn add_shifted(
    acc: &mut Vec<u64>,
    neg: &mut bool,
    b: &Natural,
    bneg: bool,
    s: u64,
    bl: &mut Vec<u64>,
) {
    let off = (s / 64) as usize;
    let sh = (s % 64) as u32;
    // the limbs of |b| 2^sh (one more than |b|)
    bl.clear();
    let mut carry = 0u64;
    for l in b.limbs() {
        if sh == 0 {
            bl.push(l);
        } else {
            bl.push((l << sh) | carry);
            carry = l >> (64 - sh);
        }
    }
    if carry != 0 {
        bl.push(carry);
    }
    trim(bl);
    let bl: &[u64] = bl;
    if bl.is_empty() {
        return;
    }
    if acc.is_empty() {
        acc.resize(off, 0);
        acc.extend_from_slice(bl);
        *neg = bneg;
        return;
    }
    if *neg == bneg {
        add_at(acc, bl, off);
        return;
    }
    match cmp_at(acc, bl, off) {
        Ordering::Equal => {
            acc.clear();
            *neg = false;
        }
        Ordering::Greater => sub_at(acc, bl, off),
        Ordering::Less => {
            // acc <- |b| 2^s - acc (in place), the sign of b
            rsub_at(acc, bl, off);
            *neg = bneg;
        }
    }
}

/// `x <- x + y 2^(64 off)`.
fn add_at(x: &mut Vec<u64>, y: &[u64], off: usize) {
    if x.len() < off + y.len() {
        x.resize(off + y.len(), 0);
    }
    let mut carry = false;
    for (i, &yi) in y.iter().enumerate() {
        let (s1, c1) = x[off + i].overflowing_add(yi);
        let (s2, c2) = s1.overflowing_add(carry as u64);
        x[off + i] = s2;
        carry = c1 || c2;
    }
    let mut i = off + y.len();
    while carry {
        if i == x.len() {
            x.push(1);
            break;
        }
        let (s, c) = x[i].overflowing_add(1);
        x[i] = s;
        carry = c;
        i += 1;
    }
}

/// `x <- x - y 2^(64 off)`, given `x >= y 2^(64 off)`; trimmed.
fn sub_at(x: &mut Vec<u64>, y: &[u64], off: usize) {
    let mut borrow = false;
    for (i, &yi) in y.iter().enumerate() {
        let (d1, b1) = x[off + i].overflowing_sub(yi);
        let (d2, b2) = d1.overflowing_sub(borrow as u64);
        x[off + i] = d2;
        borrow = b1 || b2;
    }
    let mut i = off + y.len();
    while borrow {
        let (d, b) = x[i].overflowing_sub(1);
        x[i] = d;
        borrow = b;
        i += 1;
    }
    trim(x);
}

/// `x <- y 2^(64 off) - x`, given `x < y 2^(64 off)`; trimmed.
fn rsub_at(x: &mut Vec<u64>, y: &[u64], off: usize) {
    let len = off + y.len();
    x.resize(len, 0);
    let mut borrow = false;
    for (i, xi) in x.iter_mut().enumerate() {
        let yi = if i >= off { y[i - off] } else { 0 };
        let (d1, b1) = yi.overflowing_sub(*xi);
        let (d2, b2) = d1.overflowing_sub(borrow as u64);
        *xi = d2;
        borrow = b1 || b2;
    }
    debug_assert!(!borrow);
    trim(x);
}

/// The order of `x` (trimmed) and `y 2^(64 off)` (`y` trimmed, nonempty).
fn cmp_at(x: &[u64], y: &[u64], off: usize) -> Ordering {
    let ylen = off + y.len();
    if x.len() != ylen {
        return x.len().cmp(&ylen);
    }
    for i in (0..ylen).rev() {
        let yi = if i >= off { y[i - off] } else { 0 };
        match x[i].cmp(&yi) {
            Ordering::Equal => continue,
            o => return o,
        }
    }
    Ordering::Equal
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// The general path of `eval_dyadic` (`k > 0`).
    fn reference(a: &[Integer], c: &Integer, k: u64) -> Integer {
        let n = a.len();
        let mut acc = a[n - 1].clone();
        for (j, ai) in a[..n - 1].iter().rev().enumerate() {
            acc *= c;
            if *ai != 0 {
                acc += ai << (k * (j as u64 + 1));
            }
        }
        acc
    }

    fn random_integer(rng: &mut rand::rngs::StdRng, bits: u32) -> Integer {
        let mut x = Integer::from(0);
        let mut left = bits;
        while left > 0 {
            let b = left.min(60);
            x = (x << u64::from(b)) + Integer::from(rng.random::<u64>() >> (64 - b));
            left -= b;
        }
        if rng.random::<bool>() {
            -x
        } else {
            x
        }
    }

    #[test]
    fn limb_horner_is_the_general_horner() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(18);
        for case in 0..3000 {
            let n = 1 + rng.random_range(0..30usize);
            let cbits = [1u32, 5, 63, 64, 65, 127, 128, 129, 200, 256][case % 10];
            let abits = rng.random_range(0..140u32);
            let mut a: Vec<Integer> = (0..=n)
                .map(|_| {
                    if rng.random_range(0..4) == 0 {
                        Integer::from(0)
                    } else {
                        random_integer(&mut rng, abits)
                    }
                })
                .collect();
            if a[n] == 0 {
                a[n] = Integer::from(1);
            }
            let c = random_integer(&mut rng, cbits);
            let k = [1u64, 2, 63, 64, 65, 100, 128, 300][rng.random_range(0..8)];
            assert_eq!(
                eval_dyadic_limbs(&a, &c, k),
                Some(reference(&a, &c, k)),
                "case {case}: n {n}, c {c}, k {k}"
            );
        }
        // exact roots: the value is zero (cancellation to nothing in the middle of the scheme)
        // (2x - 3)(x + 5)^3 at 3/2 = 6/4, and at c = 0
        let p: Vec<Integer> = [-375i64, 25, 105, 27, 2]
            .iter()
            .map(|&x| Integer::from(x))
            .collect();
        assert_eq!(
            eval_dyadic_limbs(&p, &Integer::from(6), 2),
            Some(Integer::from(0))
        );
        assert_eq!(
            eval_dyadic_limbs(&p, &Integer::from(0), 3),
            Some(reference(&p, &Integer::from(0), 3))
        );
        // a point too long for the limb path
        let big = Integer::from(1) << 600u64;
        assert_eq!(eval_dyadic_limbs(&p, &big, 3), None);
    }
}
