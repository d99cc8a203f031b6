//! The inner loops of multivariate multiplication and exact division, written once over the
//! monomial key type (a fixed array of packed words for up to 15 variables, a boxed slice
//! beyond) and, for multiplication, over the coefficient accumulator (`i128` fast path or
//! malachite `Integer`).

use malachite::base::num::arithmetic::traits::AddMulAssign;
use malachite::{Integer, Rational};
use std::collections::{BinaryHeap, HashMap};
use std::hash::{BuildHasherDefault, Hash, Hasher};

/// A multiply-rotate hasher (the Fx hash of rustc): monomial keys are a few machine words whose
/// bits are already well spread, so SipHash's protection against adversarial keys buys nothing
/// here and costs most of the multiplication time.
#[derive(Default, Clone, Copy)]
pub(crate) struct FxHasher {
    hash: u64,
}

const FX_SEED: u64 = 0x51_7c_c1_b7_27_22_0a_95;

impl Hasher for FxHasher {
    #[inline]
    fn write(&mut self, bytes: &[u8]) {
        for chunk in bytes.chunks(8) {
            let mut buf = [0u8; 8];
            buf[..chunk.len()].copy_from_slice(chunk);
            self.write_u64(u64::from_le_bytes(buf));
        }
    }
    #[inline]
    fn write_u64(&mut self, i: u64) {
        self.hash = (self.hash.rotate_left(5) ^ i).wrapping_mul(FX_SEED);
    }
    #[inline]
    fn write_usize(&mut self, i: usize) {
        self.write_u64(i as u64);
    }
    #[inline]
    fn finish(&self) -> u64 {
        self.hash
    }
}

pub(crate) type FxBuild = BuildHasherDefault<FxHasher>;

/// A monomial key: packed exponent words compared lexicographically as `u64`s (which is the
/// graded lexicographic order of the module documentation).
pub(crate) trait MonoKey: Clone + Ord + Hash + Eq {
    /// The key of the product of the packed monomials `a` and `b` (word-wise sum; the caller
    /// has checked that no 16-bit field overflows).
    fn product(a: &[u64], b: &[u64]) -> Self;
    /// The packed words.
    fn words(&self) -> &[u64];
}

impl<const W: usize> MonoKey for [u64; W] {
    #[inline]
    fn product(a: &[u64], b: &[u64]) -> Self {
        let mut k = [0u64; W];
        for i in 0..W {
            k[i] = a[i] + b[i];
        }
        k
    }
    #[inline]
    fn words(&self) -> &[u64] {
        self
    }
}

impl MonoKey for Box<[u64]> {
    fn product(a: &[u64], b: &[u64]) -> Self {
        a.iter().zip(b).map(|(x, y)| x + y).collect()
    }
    fn words(&self) -> &[u64] {
        self
    }
}

/// A coefficient accumulator for products of (denominator-cleared) integer coefficients.
pub(crate) trait Accum: Sized {
    /// The type of one input coefficient.
    type C;
    /// Zero.
    fn zero() -> Self;
    /// `self += a * b`; `false` if the accumulator overflowed (the caller restarts on a wider
    /// type).
    fn mul_add(&mut self, a: &Self::C, b: &Self::C) -> bool;
    /// `self == 0`.
    fn is_zero(&self) -> bool;
    /// The value as an `Integer`.
    fn into_integer(self) -> Integer;
}

impl Accum for i128 {
    type C = i64;
    #[inline]
    fn zero() -> Self {
        0
    }
    #[inline]
    fn mul_add(&mut self, a: &i64, b: &i64) -> bool {
        match self.checked_add(*a as i128 * *b as i128) {
            Some(s) => {
                *self = s;
                true
            }
            None => false,
        }
    }
    fn is_zero(&self) -> bool {
        *self == 0
    }
    fn into_integer(self) -> Integer {
        Integer::from(self)
    }
}

impl Accum for Integer {
    type C = Integer;
    fn zero() -> Self {
        Integer::from(0)
    }
    #[inline]
    fn mul_add(&mut self, a: &Integer, b: &Integer) -> bool {
        self.add_mul_assign(a, b);
        true
    }
    fn is_zero(&self) -> bool {
        *self == 0
    }
    fn into_integer(self) -> Integer {
        self
    }
}

/// The product of two term lists given by packed monomials (`w` words each) and integer
/// coefficients: returns the nonzero terms (packed monomials, integer coefficients) sorted
/// in decreasing monomial order, or `None` if the accumulator overflowed.
///
/// Every product monomial is looked up in a hash map from monomial to output slot, so the cost
/// is `|a| |b|` multiply-adds plus the sort of the distinct output monomials.
pub(crate) fn mul_terms<K: MonoKey, A: Accum>(
    w: usize,
    a_exps: &[u64],
    a_coeffs: &[A::C],
    b_exps: &[u64],
    b_coeffs: &[A::C],
) -> Option<(Vec<u64>, Vec<Integer>)> {
    let (na, nb) = (a_coeffs.len(), b_coeffs.len());
    let cap = (na * nb).min(1 << 16);
    let mut map: HashMap<K, usize, FxBuild> =
        HashMap::with_capacity_and_hasher(cap, FxBuild::default());
    let mut keys: Vec<K> = Vec::with_capacity(cap);
    let mut acc: Vec<A> = Vec::with_capacity(cap);
    for i in 0..na {
        let am = &a_exps[i * w..(i + 1) * w];
        let ac = &a_coeffs[i];
        for j in 0..nb {
            let key = K::product(am, &b_exps[j * w..(j + 1) * w]);
            let slot = match map.get(&key) {
                Some(&s) => s,
                None => {
                    let s = acc.len();
                    map.insert(key.clone(), s);
                    keys.push(key);
                    acc.push(A::zero());
                    s
                }
            };
            if !acc[slot].mul_add(ac, &b_coeffs[j]) {
                return None;
            }
        }
    }
    drop(map);
    let mut order: Vec<usize> = (0..acc.len()).filter(|&s| !acc[s].is_zero()).collect();
    order.sort_unstable_by(|&x, &y| keys[y].cmp(&keys[x]));
    let mut exps = Vec::with_capacity(order.len() * w);
    let mut slots: Vec<Option<A>> = acc.into_iter().map(Some).collect();
    let mut coeffs = Vec::with_capacity(order.len());
    for s in order {
        exps.extend_from_slice(keys[s].words());
        coeffs.push(
            slots[s]
                .take()
                .expect("each slot taken once")
                .into_integer(),
        );
    }
    Some((exps, coeffs))
}

/// A pending product `q_i * g_j` in the division heap, ordered by its monomial.
struct HeapItem<K> {
    key: K,
    i: usize,
    j: usize,
}

impl<K: Ord> PartialEq for HeapItem<K> {
    fn eq(&self, o: &Self) -> bool {
        self.key == o.key
    }
}
impl<K: Ord> Eq for HeapItem<K> {}
impl<K: Ord> PartialOrd for HeapItem<K> {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl<K: Ord> Ord for HeapItem<K> {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        self.key.cmp(&o.key)
    }
}

/// Exact division of `f` by `g` (term lists sorted decreasingly, `g` nonzero) with the heap
/// algorithm of Monagan and Pearce: the terms of `f - q g` are produced in decreasing order by
/// merging `f` with the products `q_i g_j` (`j >= 1`) through a max-heap holding one pending
/// product per quotient term, so the cost is `O(|q| |g| log |q|)` coefficient operations.
///
/// `max_q` gives, per variable field (index 1..), the largest exponent a quotient term may have
/// (`deg_v f - deg_v g`); a larger one proves that `g` does not divide `f`. Returns `None` when
/// the division is not exact.
pub(crate) fn div_terms<K: MonoKey>(
    w: usize,
    f_exps: &[u64],
    f_coeffs: &[Rational],
    g_exps: &[u64],
    g_coeffs: &[Rational],
    max_q: &[u32],
) -> Option<(Vec<u64>, Vec<Rational>)> {
    let nf = f_coeffs.len();
    let ng = g_coeffs.len();
    let g0 = &g_exps[0..w];
    let lc = &g_coeffs[0];
    let mut q_exps: Vec<u64> = Vec::new();
    let mut q_coeffs: Vec<Rational> = Vec::new();
    let mut heap: BinaryHeap<HeapItem<K>> = BinaryHeap::new();
    let mut k = 0usize;
    let mut cur = vec![0u64; w];
    loop {
        let f_key = (k < nf).then(|| &f_exps[k * w..(k + 1) * w]);
        let take_f = match (f_key, heap.peek()) {
            (None, None) => break,
            (Some(fk), Some(top)) => fk >= top.key.words(),
            (Some(_), None) => true,
            (None, Some(_)) => false,
        };
        if take_f {
            cur.copy_from_slice(f_key.expect("checked"));
        } else {
            cur.copy_from_slice(heap.peek().expect("checked").key.words());
        }
        let mut c = Rational::from(0u32);
        if take_f {
            c += &f_coeffs[k];
            k += 1;
        }
        while heap.peek().is_some_and(|t| t.key.words() == cur.as_slice()) {
            let HeapItem { i, j, .. } = heap.pop().expect("peeked");
            c -= &q_coeffs[i] * &g_coeffs[j];
            if j + 1 < ng {
                heap.push(HeapItem {
                    key: K::product(
                        &q_exps[i * w..(i + 1) * w],
                        &g_exps[(j + 1) * w..(j + 2) * w],
                    ),
                    i,
                    j: j + 1,
                });
            }
        }
        if c == 0u32 {
            continue;
        }
        // The leading term of the current remainder is c * cur: it must be divisible by lt(g).
        let start = q_exps.len();
        q_exps.resize(start + w, 0);
        if !super::mono_div_into(&cur, g0, &mut q_exps[start..], max_q) {
            return None;
        }
        q_coeffs.push(c / lc);
        let qi = q_coeffs.len() - 1;
        if ng > 1 {
            heap.push(HeapItem {
                key: K::product(&q_exps[start..start + w], &g_exps[w..2 * w]),
                i: qi,
                j: 1,
            });
        }
    }
    Some((q_exps, q_coeffs))
}
