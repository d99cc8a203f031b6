#!/usr/bin/env python3
"""Convert an instance file (JSON Lines {"id","J","a","b"}) into a GP file defining
`inst = [[id, [J1,J2,J3], [a1,a2,a3], [b1,b2,b3]], ...]` with exact rationals.

A JSON number is read by Python's correctly rounded float parser and written as the exact
binary value of that double (Fraction(float)); a string such as "3/7" or "-2" is exact text.
Usage: to_gp.py IN.jsonl OUT.gp
"""
import json
import sys
from fractions import Fraction


def exact(v):
    if isinstance(v, str):
        return Fraction(v)
    if isinstance(v, (int, float)):
        return Fraction(v)
    raise ValueError(f"not a number: {v!r}")


def gp(q):
    return str(q.numerator) if q.denominator == 1 else f"{q.numerator}/{q.denominator}"


def main():
    src, dst = sys.argv[1], sys.argv[2]
    rows = []
    with open(src) as f:
        for line in f:
            if not line.strip():
                continue
            d = json.loads(line)
            vecs = ["[" + ",".join(gp(exact(c)) for c in d[k]) + "]" for k in ("J", "a", "b")]
            rows.append(f"[{d['id']},{vecs[0]},{vecs[1]},{vecs[2]}]")
    with open(dst, "w") as f:
        f.write("inst = [" + ",\\\n".join(rows) + "];\n")


if __name__ == "__main__":
    main()
