//! The inner loops of multivariate multiplication and exact division, written once over the
//! monomial key type (a fixed array of packed words for up to 15 variables, a boxed slice
//! beyond) and, for multiplication, over the coefficient accumulator (`i128` fast path or
//! malachite `Integer`).

use crate::exact::traits::AddMulAssign;
use crate::exact::Integer;
use std::collections::{BinaryHeap, HashMap};
use std::hash::{BuildHasherDefault, Hash, Hasher};

/// A folded-multiply hasher: each word is mixed by the 64x64 -> 128-bit product with an odd
/// constant, folded (high half xor low half) so that every input bit reaches both the low bits
/// (the bucket index of the hash table) and the high bits (its tag). Monomial keys differ mostly
/// in the high bits of a word (the total-degree field), which a plain multiply would never move
/// into the bucket index. SipHash's protection against adversarial keys buys nothing here and
/// would cost most of the multiplication time.
#[derive(Default, Clone, Copy)]
pub(crate) struct FxHasher {
    hash: u64,
}

const FX_SEED: u64 = 0x9e37_79b9_7f4a_7c15;

#[inline]
fn fold_mul(a: u64, b: u64) -> u64 {
    let p = (a as u128) * (b as u128);
    (p as u64) ^ ((p >> 64) as u64)
}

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
        self.hash = fold_mul(self.hash ^ i, FX_SEED);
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

/// A monomial of exactly `W` packed words, hashed word by word (the standard array hash would
/// add a length prefix and go through the byte-slice path).
#[derive(Clone, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) struct Fixed<const W: usize>([u64; W]);

impl<const W: usize> Hash for Fixed<W> {
    #[inline]
    fn hash<H: Hasher>(&self, state: &mut H) {
        for &x in &self.0 {
            state.write_u64(x);
        }
    }
}

impl<const W: usize> MonoKey for Fixed<W> {
    #[inline]
    fn product(a: &[u64], b: &[u64]) -> Self {
        let mut k = [0u64; W];
        for i in 0..W {
            k[i] = a[i] + b[i];
        }
        Fixed(k)
    }
    #[inline]
    fn words(&self) -> &[u64] {
        &self.0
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

/// One product `a * b` of two term lists: `(a_exps, a_coeffs, b_exps, b_coeffs)`.
pub(crate) type TermProduct<'a, C> = (&'a [u64], &'a [C], &'a [u64], &'a [C]);

/// The sum of products of pairs of term lists given by packed monomials (`w` words each) and integer
/// coefficients: returns the nonzero terms (packed monomials, integer coefficients) sorted
/// in decreasing monomial order, or `None` if the accumulator overflowed.
///
/// Every product monomial is looked up in a hash map from monomial to output slot, so the cost
/// is `|a| |b|` multiply-adds plus the sort of the distinct output monomials.
pub(crate) fn mul_terms<K: MonoKey, A: Accum>(
    w: usize,
    products: &[TermProduct<'_, A::C>],
) -> Option<(Vec<u64>, Vec<Integer>)> {
    let pairs: usize = products.iter().map(|p| p.1.len() * p.3.len()).sum();
    let cap = pairs.min(1 << 16);
    let mut map: HashMap<K, usize, FxBuild> =
        HashMap::with_capacity_and_hasher(cap, FxBuild::default());
    let mut keys: Vec<K> = Vec::with_capacity(cap);
    let mut acc: Vec<A> = Vec::with_capacity(cap);
    for &(a_exps, a_coeffs, b_exps, b_coeffs) in products {
        for (i, ac) in a_coeffs.iter().enumerate() {
            let am = &a_exps[i * w..(i + 1) * w];
            for (j, bc) in b_coeffs.iter().enumerate() {
                let key = K::product(am, &b_exps[j * w..(j + 1) * w]);
                let slot = *map.entry(key).or_insert_with_key(|k| {
                    keys.push(k.clone());
                    acc.push(A::zero());
                    acc.len() - 1
                });
                if !acc[slot].mul_add(ac, bc) {
                    return None;
                }
            }
        }
    }
    drop(map);
    // Sort (key, coefficient) pairs directly: better locality than sorting indices.
    let mut items: Vec<(K, A)> = keys
        .into_iter()
        .zip(acc)
        .filter(|(_, c)| !c.is_zero())
        .collect();
    items.sort_unstable_by(|x, y| y.0.cmp(&x.0));
    let mut exps = Vec::with_capacity(items.len() * w);
    let mut coeffs = Vec::with_capacity(items.len());
    for (k, c) in items {
        exps.extend_from_slice(k.words());
        coeffs.push(c.into_integer());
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

/// A coefficient accumulator for exact division over `Z` (see [`div_terms`]).
pub(crate) trait DivAccum: Sized {
    /// The type of one input (and quotient) coefficient.
    type C: Clone;
    /// Zero.
    fn zero() -> Self;
    /// `self += c`; `false` on overflow.
    fn add_c(&mut self, c: &Self::C) -> bool;
    /// `self -= a * b`; `false` on overflow.
    fn sub_mul(&mut self, a: &Self::C, b: &Self::C) -> bool;
    /// `self == 0`.
    fn is_zero(&self) -> bool;
    /// `Ok(Some(self / d))` if `d` divides `self`, `Ok(None)` if it does not, `Err(())` if the
    /// quotient does not fit in `C`.
    fn div_by(&self, d: &Self::C) -> Result<Option<Self::C>, ()>;
}

impl DivAccum for i128 {
    type C = i64;
    fn zero() -> Self {
        0
    }
    #[inline]
    fn add_c(&mut self, c: &i64) -> bool {
        match self.checked_add(*c as i128) {
            Some(s) => {
                *self = s;
                true
            }
            None => false,
        }
    }
    #[inline]
    fn sub_mul(&mut self, a: &i64, b: &i64) -> bool {
        match self.checked_sub(*a as i128 * *b as i128) {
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
    fn div_by(&self, d: &i64) -> Result<Option<i64>, ()> {
        let d = *d as i128;
        match self.checked_rem(d) {
            None => Err(()),
            Some(0) => {
                let q = self.checked_div(d).ok_or(())?;
                i64::try_from(q).map(Some).map_err(|_| ())
            }
            Some(_) => Ok(None),
        }
    }
}

impl DivAccum for Integer {
    type C = Integer;
    fn zero() -> Self {
        Integer::from(0)
    }
    fn add_c(&mut self, c: &Integer) -> bool {
        *self += c;
        true
    }
    fn sub_mul(&mut self, a: &Integer, b: &Integer) -> bool {
        use crate::exact::traits::SubMulAssign;
        self.sub_mul_assign(a, b);
        true
    }
    fn is_zero(&self) -> bool {
        *self == 0
    }
    fn div_by(&self, d: &Integer) -> Result<Option<Integer>, ()> {
        use crate::exact::traits::{DivExact, DivisibleBy};
        if self.divisible_by(d) {
            Ok(Some(self.div_exact(d)))
        } else {
            Ok(None)
        }
    }
}

/// The outcome of [`div_terms`].
pub(crate) enum DivOutcome<C> {
    /// The exact quotient: packed monomials and coefficients, sorted decreasingly.
    Quotient(Vec<u64>, Vec<C>),
    /// The divisor does not divide the dividend.
    NotDivisible,
    /// A machine-word accumulator overflowed; redo with big integers.
    Overflow,
}

/// Exact division of `f` by `g` over `Z` (term lists sorted decreasingly, `g` nonzero and
/// primitive, so that by Gauss's lemma an exact quotient over `Q` has integer coefficients),
/// with the heap algorithm of Monagan and Pearce: the terms of `f - q g` are produced in
/// decreasing order by merging `f` with the products `q_i g_j` (`j >= 1`) through a max-heap
/// holding one pending product per quotient term, so the cost is `O(|q| |g| log |q|)`
/// coefficient operations.
///
/// Every quotient coefficient is `c / lc(g)` for the current remainder coefficient `c`; if
/// `lc(g)` does not divide `c`, or the remainder's leading monomial is not divisible by `lm(g)`,
/// or a quotient term would exceed `max_q[v] = deg_v f - deg_v g` in some variable, the division
/// is not exact.
pub(crate) fn div_terms<K: MonoKey, A: DivAccum>(
    w: usize,
    f_exps: &[u64],
    f_coeffs: &[A::C],
    g_exps: &[u64],
    g_coeffs: &[A::C],
    max_q: &[u32],
) -> DivOutcome<A::C> {
    let nf = f_coeffs.len();
    let ng = g_coeffs.len();
    let g0 = &g_exps[0..w];
    let lc = &g_coeffs[0];
    let mut q_exps: Vec<u64> = Vec::new();
    let mut q_coeffs: Vec<A::C> = Vec::new();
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
        match f_key {
            Some(fk) if take_f => cur.copy_from_slice(fk),
            _ => cur.copy_from_slice(heap.peek().expect("nonempty").key.words()),
        }
        let mut c = A::zero();
        if take_f {
            if !c.add_c(&f_coeffs[k]) {
                return DivOutcome::Overflow;
            }
            k += 1;
        }
        while heap.peek().is_some_and(|t| t.key.words() == cur.as_slice()) {
            let HeapItem { i, j, .. } = heap.pop().expect("peeked");
            if !c.sub_mul(&q_coeffs[i], &g_coeffs[j]) {
                return DivOutcome::Overflow;
            }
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
        if c.is_zero() {
            continue;
        }
        // The leading term of the current remainder is c * cur: it must be divisible by lt(g).
        let start = q_exps.len();
        q_exps.resize(start + w, 0);
        if !super::mono_div_into(&cur, g0, &mut q_exps[start..], max_q) {
            return DivOutcome::NotDivisible;
        }
        match c.div_by(lc) {
            Ok(Some(t)) => q_coeffs.push(t),
            Ok(None) => return DivOutcome::NotDivisible,
            Err(()) => return DivOutcome::Overflow,
        }
        let qi = q_coeffs.len() - 1;
        if ng > 1 {
            heap.push(HeapItem {
                key: K::product(&q_exps[start..start + w], &g_exps[w..2 * w]),
                i: qi,
                j: 1,
            });
        }
    }
    DivOutcome::Quotient(q_exps, q_coeffs)
}
