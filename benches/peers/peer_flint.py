#!/usr/bin/env python3
"""python-flint side of the peer benchmarks (benches/peers/run.sh).

Usage: peer_flint.py IN.jsonl OUT.jsonl [--count-budget-s S] [--full-budget-s S]
(budgets in wall-clock seconds per operation; instances are taken in file order until spent)

Per instance (exact arithmetic in FLINT):
  F1, F2 as fmpq_mpoly in (x, y), R = F1.resultant(F2, 'x') (FLINT's multivariate resultant),
  converted to a primitive fmpz_poly in y;
  count: R.complex_roots() at 53 bits (Arb's arb_fmpz_poly_complex_roots: a certified isolation
    of every complex root; real roots come back with an imaginary part exactly 0, which is what
    is counted);
  full: the same isolation at 64 bits (roots to ~1e-19), then at each real root y*:
    x* = -S10(y*)/S11(y*) from the first subresultant, alpha, gamma, beta = gamma x alpha,
    k (k.beta = 0), and b or mirror from the sign of a.beta, in Python floats (not certified).
JSON numbers are parsed by Python's correctly rounded float() and used at their exact binary
value (Fraction(float)); strings such as "3/7" are exact. Times per instance are CPU
time of the thread (time.thread_time_ns), as PARI's getabstime() and our peer_timing measure,
so that the load of a shared machine does not inflate them.
"""
import json
import sys
import time
from fractions import Fraction

import flint
from flint import fmpq, fmpq_mpoly_ctx, fmpz_poly

CTX = fmpq_mpoly_ctx.get(("x", "y"), "lex")
X, Y = CTX.gens()


def q(v):
    f = Fraction(v)
    return fmpq(f.numerator, f.denominator)


def system(d):
    J = [q(c) for c in d["J"]]
    a = [q(c) for c in d["a"]]
    b = [q(c) for c in d["b"]]
    j21 = (J[1] - J[0]) / (J[2] - J[0])
    j32 = (J[2] - J[1]) / (J[2] - J[0])
    f1 = b[2] ** 2 * (1 + Y**2 + (j21 * X * Y) ** 2) - (a[0] + a[1] * Y - a[2] * j21 * X * Y) ** 2
    f2 = b[0] ** 2 * (1 + X**2 + (j32 * X * Y) ** 2) - (a[2] + a[1] * X - a[0] * j32 * X * Y) ** 2
    return J, a, b, j21, j32, f1, f2


def univariate_y(p):
    """fmpq_mpoly in y only -> primitive fmpz_poly (same roots)."""
    terms = p.to_dict()
    deg = max((e[1] for e in terms), default=0)
    coeffs = [fmpq(0)] * (deg + 1)
    for e, c in terms.items():
        assert e[0] == 0
        coeffs[e[1]] = c
    den = 1
    for c in coeffs:
        den = den * c.q // flint.fmpz(den).gcd(c.q)
    return fmpz_poly([int(c * den) for c in coeffs])


def coeff_in_x(p, k):
    """Coefficient of x^k of an fmpq_mpoly in (x, y), as a list of floats in y (low to high)."""
    terms = p.to_dict()
    deg = max((e[1] for e in terms if e[0] == k), default=0)
    out = [fmpq(0)] * (deg + 1)
    for e, c in terms.items():
        if e[0] == k:
            out[e[1]] = c
    return out


def count_one(d):
    flint.ctx.prec = 53
    *_, f1, f2 = system(d)
    r = univariate_y(f1.resultant(f2, "x"))
    return sum(1 for c, _m in r.complex_roots() if c.imag.is_zero())


def fl(c):
    """Nearest double of an fmpq."""
    return float(Fraction(int(c.p), int(c.q)))


def peval(cs, t):
    acc = 0.0
    for c in reversed(cs):
        acc = acc * t + c
    return acc


def orient(Jf, af, bf, j21f, j32f, yy, xs, nb, nm, sols):
    """alpha, gamma, beta, k at (x*, y*) in floats; b or mirror from the sign of a.beta."""
    xy = xs * yy
    g1 = bf[2] / (af[0] + af[1] * yy - af[2] * j21f * xy)
    gam = [g1, g1 * yy, -j21f * xy * g1]
    al3 = bf[0] / (af[2] + af[1] * xs - af[0] * j32f * xy)
    alp = [-j32f * xy * al3, xs * al3, al3]
    bet = [gam[1] * alp[2] - gam[2] * alp[1], gam[2] * alp[0] - gam[0] * alp[2], gam[0] * alp[1] - gam[1] * alp[0]]
    ka = -sum(Jf[i] * alp[i] * bet[i] for i in range(3))
    kg = -4.0 * sum(Jf[i] * gam[i] * bet[i] for i in range(3))
    k = [ka * alp[i] + kg * gam[i] for i in range(3)]
    ab = sum(af[i] * bet[i] for i in range(3))
    if bf[1] == 0:
        nb += 1
        nm += 1
    elif (ab > 0) == (bf[1] > 0):
        nb += 1
    else:
        nm += 1
    sols.append((yy, xs, alp, gam, bet, k))
    return nb, nm


def full_one(d):
    flint.ctx.prec = 64
    J, a, b, j21, j32, f1, f2 = system(d)
    r = univariate_y(f1.resultant(f2, "x"))
    ys = [c.real for c, _m in r.complex_roots() if c.imag.is_zero()]
    a1c, b1c, c1c = (coeff_in_x(f1, k) for k in (2, 1, 0))
    a2c, b2c, c2c = (coeff_in_x(f2, k) for k in (2, 1, 0))
    P = flint.fmpq_poly
    A1, B1, C1, A2, B2, C2 = (P(c) for c in (a1c, b1c, c1c, a2c, b2c, c2c))
    s11 = [fl(c) for c in (A1 * B2 - A2 * B1).coeffs()]
    s10 = [fl(c) for c in (A1 * C2 - A2 * C1).coeffs()]
    Jf = [fl(c) for c in J]
    af = [fl(c) for c in a]
    bf = [fl(c) for c in b]
    j21f, j32f = fl(j21), fl(j32)
    # roots shared with S11 (exact gcd): spurious (x* = infinity) unless S10 vanishes too;
    # then F1(., y*), F2(., y*) are proportional and each real root x of F1(., y*) (or of F2
    # when F1 has no x^2 term there) is an orientation
    S11 = A1 * B2 - A2 * B1
    g = P(r.coeffs()).gcd(S11)
    special, prop = [], False
    if g.degree() > 0:
        special = [float(c.real.mid()) for c, _m in g.numer().complex_roots() if c.imag.is_zero()]
        prop = g.gcd(A1 * C2 - A2 * C1).degree() > 0
    nb = nm = 0
    sols = []
    for yb in ys:
        yy = float(yb.mid())
        if any(abs(s - yy) <= 1e-12 * (1 + abs(yy)) for s in special):
            if not prop:
                continue
            qa, qb, qc = (peval([fl(c) for c in p.coeffs()], yy) for p in (A1, B1, C1))
            if abs(qa) <= 1e-12 * (abs(qb) + abs(qc)):
                qa, qb, qc = (peval([fl(c) for c in p.coeffs()], yy) for p in (A2, B2, C2))
            disc = qb * qb - 4 * qa * qc
            if disc < 0:
                continue
            xsl = [(-qb - disc**0.5) / (2 * qa), (-qb + disc**0.5) / (2 * qa)]
        else:
            xsl = [-peval(s10, yy) / peval(s11, yy)]
        for xs in xsl:
            nb, nm = orient(Jf, af, bf, j21f, j32f, yy, xs, nb, nm, sols)
    return len(ys), nb, nm, sols


def main():
    src, dst = sys.argv[1], sys.argv[2]
    budgets = {"count": float("inf"), "full": float("inf")}
    args = sys.argv[3:]
    for i in range(0, len(args), 2):
        budgets[args[i].removeprefix("--").removesuffix("-budget-s")] = float(args[i + 1])
    with open(src) as f:
        inst = [json.loads(line) for line in f if line.strip()]
    for d in inst[:3]:
        count_one(d)
        full_one(d)
    spent = {"count": 0.0, "full": 0.0}
    with open(dst, "w") as out:
        for d in inst:
            rec = {"id": d["id"]}
            if spent["count"] < budgets["count"]:
                w0, t0 = time.perf_counter(), time.thread_time_ns()
                n = count_one(d)
                dt = (time.thread_time_ns() - t0) / 1e3
                spent["count"] += time.perf_counter() - w0
                rec.update(count_us=dt, real_roots=n)
            if spent["full"] < budgets["full"]:
                w0, t0 = time.perf_counter(), time.thread_time_ns()
                n, nb, nm, _ = full_one(d)
                dt = (time.thread_time_ns() - t0) / 1e3
                spent["full"] += time.perf_counter() - w0
                rec.update(full_us=dt, full_real_roots=n, full_nb=nb, full_nm=nm)
            out.write(json.dumps(rec) + "\n")


if __name__ == "__main__":
    main()
