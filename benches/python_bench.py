#!/usr/bin/env python3
"""Speed of the Python bindings against the library's own (issue 22; figures in docs/python.md).

    pip install ./python && cargo build --release
    python benches/python_bench.py [--n 100000] [--solve-n 300] [--cli target/release/resultant-cli]

1. ``gyrostat.counts_many`` on N float53 instances (sorted moments in [0.1, 10), two random
   float unit vectors; each double at its exact binary value, as in benches/filter.rs) from
   NumPy arrays: instances/s with 1 thread (per core) and with all threads; the same rows
   through ``resultant-cli count --batch`` (one process, JSON lines, --jobs 1) for reference.
2. ``gyrostat.solve`` per call (worked example and float53 instances, 20 digits) against the
   library's own time for the same cases: ``resultant-cli solve --batch --jobs 1`` in one
   process (its wall time per case includes its JSON parsing and printing, so it slightly
   overstates the library's time and understates the ratio).
Each figure is the best of ``--repeat`` runs (the machine is shared).
"""

import argparse
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from resultant_toolkit import gyrostat

REPO = Path(__file__).resolve().parents[1]


def float53(n, seed=22):
    rng = np.random.default_rng(seed)
    J = np.sort(rng.uniform(0.1, 10.0, size=(n, 3)), axis=1)
    def unit():
        v = rng.uniform(-1, 1, size=(n, 3))
        nrm = np.linalg.norm(v, axis=1)
        bad = nrm < 0.1
        v[bad] = [0.6, 0.8, 0.0]
        nrm[bad] = 1.0
        return v / nrm[:, None]
    return J, unit(), unit()


def best(f, repeat):
    ts = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t)
    return min(ts)


def cli_batch(cli, cmd, lines, extra=()):
    text = "\n".join(lines) + "\n"
    t = time.perf_counter()
    p = subprocess.run([cli, cmd, "--batch", "-", "--jobs", "1", *extra], input=text, capture_output=True, text=True)
    dt = time.perf_counter() - t
    if p.returncode != 0:
        raise RuntimeError(p.stderr)
    return dt, p.stdout.splitlines()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=100_000)
    ap.add_argument("--solve-n", type=int, default=300)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--cli", default=os.environ.get("RESULTANT_CLI", str(REPO / "target" / "release" / "resultant-cli")))
    a = ap.parse_args()
    cores = os.cpu_count()
    J, A, B = float53(a.n)
    res = {}
    t1 = best(lambda: gyrostat.counts_many(J, A, B, threads=1), a.repeat)
    tn = best(lambda: gyrostat.counts_many(J, A, B), a.repeat)
    counts, reasons = gyrostat.counts_many(J, A, B)
    res["counts_many_1thread_per_s"] = a.n / t1
    res["counts_many_all_threads_per_s"] = a.n / tn
    res["counts_many_invalid_rows"] = sum(r is not None for r in reasons)
    print(f"counts_many, {a.n} float53 rows: 1 thread {a.n / t1:,.0f}/s ({1e6 * t1 / a.n:.2f} us each); "
          f"{cores} threads {a.n / tn:,.0f}/s")
    # the per-row Python loop, for scale
    m = min(a.n, 20_000)
    tl = best(lambda: [gyrostat.counts(J[i].tolist(), A[i].tolist(), B[i].tolist()) for i in range(m)], 1)
    res["counts_loop_per_s"] = m / tl
    print(f"gyrostat.counts in a Python loop: {m / tl:,.0f}/s")
    have_cli = Path(a.cli).is_file()
    if have_cli:
        m = min(a.n, 20_000)
        lines = [json.dumps({"J": J[i].tolist(), "a": A[i].tolist(), "b": B[i].tolist()}) for i in range(m)]
        tc = min(cli_batch(a.cli, "count", lines)[0] for _ in range(a.repeat))
        res["cli_count_batch_per_s"] = m / tc
        print(f"resultant-cli count --batch --jobs 1 (JSON in and out, one process): {m / tc:,.0f}/s")
    # solve
    cases = [((1, 2, 3), ("2/7", "3/7", "6/7"), ("1/9", "4/9", "8/9"))] * a.solve_n
    fl = [(J[i].tolist(), A[i].tolist(), B[i].tolist()) for i in range(a.solve_n)]
    for name, cs in (("worked example", cases), ("float53", fl)):
        tp = best(lambda: [gyrostat.solve(j, x, y, digits=20) for j, x, y in cs], a.repeat) / len(cs)
        line = f"solve, {name}: Python {1e3 * tp:.3f} ms/call"
        res[f"solve_{name}_python_ms"] = 1e3 * tp
        if have_cli:
            lines = [json.dumps({"J": list(j), "a": list(x), "b": list(y)}) for j, x, y in cs]
            tc = min(cli_batch(a.cli, "solve", lines, ("--digits", "20"))[0] for _ in range(a.repeat)) / len(cs)
            res[f"solve_{name}_library_ms"] = 1e3 * tc
            line += f", library (CLI batch) {1e3 * tc:.3f} ms/case, ratio {tp / tc:.2f}"
        print(line)
    print(json.dumps(res))


if __name__ == "__main__":
    main()
