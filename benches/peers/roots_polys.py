#!/usr/bin/env python3
"""The bench polynomials of issue 18, written once for `resultant-cli roots --batch`, PARI/GP and
the in-process timing example: one JSON object per line, {"id", "poly", "digits"}.

    python3 benches/peers/roots_polys.py > benches/peers/roots_bench.jsonl

Deterministic (seeded random polynomials), so every run measures the same inputs.
"""
import json
import math
import random


def poly_text(c):
    """Integer coefficients, lowest degree first, as text."""
    terms = []
    for k in range(len(c) - 1, -1, -1):
        a = c[k]
        if a == 0:
            continue
        mon = "" if k == 0 else ("x" if k == 1 else f"x^{k}")
        if mon == "":
            t = str(abs(a))
        elif abs(a) == 1:
            t = mon
        else:
            t = f"{abs(a)}*{mon}"
        sign = "-" if a < 0 else "+"
        terms.append((sign, t))
    out = ("-" if terms[0][0] == "-" else "") + terms[0][1]
    for s, t in terms[1:]:
        out += f" {s} {t}"
    return out


def chebyshev(n):
    a, b = [1], [0, 1]
    for _ in range(1, n):
        c = [0] + [2 * x for x in b]
        for i, x in enumerate(a):
            c[i] -= x
        a, b = b, c
    return b


def laguerre_int(n):
    # n! L_n(x) = sum_k (-1)^k C(n, k) n!/k! x^k
    return [(-1) ** k * math.comb(n, k) * math.factorial(n) // math.factorial(k) for k in range(n + 1)]


def main():
    rows = []
    rows.append(("chebyshev_t50", poly_text(chebyshev(50))))
    rows.append(("mignotte_31", "x^31 - 2*(100*x - 1)^2"))
    w20 = "*".join(f"(x - {i})" for i in range(1, 21))
    rows.append(("wilkinson_20", w20))
    rows.append(("wilkinson_20_perturbed", w20 + " + x^19/8388608"))
    rows.append(("laguerre_20", poly_text(laguerre_int(20))))
    rows.append(("sparse_500", "x^500 - 2*x^250 + 999999999999999999999999999999/1000000000000000000000000000000"))
    rng = random.Random(20261221)
    for i in range(3):
        c = [rng.randrange(-10**30, 10**30) for _ in range(31)]
        if c[30] == 0:
            c[30] = 1
        rows.append((f"random30_{i}", poly_text(c)))
    rows.append(("multiple_200_3", "(x - 1)^200*(x + 1)^3"))
    rows.append(("cluster_3_1e-40", "(x - 1)*(x - 1 - 1/10^40)*(x - 1 + 1/10^40)*(x^2 - 3)"))
    for rid, p in rows:
        print(json.dumps({"id": rid, "poly": p, "digits": 20}))


if __name__ == "__main__":
    main()
