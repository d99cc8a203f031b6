#!/usr/bin/env python3
"""A certified sweep on a Dask cluster: shards as tasks, every grid point checked, one CSV.

Runs the shards ``I/N`` of a ``resultant-cli sweep`` (docs/sweeps.md) as tasks on a
``dask.distributed`` cluster (``--scheduler tcp://host:8786``, or a ``LocalCluster`` of
``--workers`` processes by default), gathers the rows, verifies that every grid point is
present exactly once with certified counts and the exact vector the grid gives it (and
recomputes the counts of ``--recheck`` random rows on the client), and writes the CSV that
``resultant-cli plot atlas`` reads::

    pip install ./python "dask[distributed]"
    python examples/python/dask_sweep.py --J 1,2,3 --a 2/7,3/7,6/7 --resolution 5 \
        --shards 16 -o atlas.csv
    resultant-cli plot atlas atlas.csv atlas.png

Exit codes: 0 ok; 2 bad input or an incomplete sweep (the ids are named); 1 other failures.
"""

from __future__ import annotations

import argparse
import random
import sys
import time
from typing import List, Optional, Sequence

from resultant_toolkit import InputError, gyrostat, sweep


def run_on_cluster(cfg: sweep.SweepConfig, shards: int, client, threads_per_task: Optional[int] = None) -> List[dict]:
    """Submits the ``shards`` shards of ``cfg`` as tasks, gathers their rows, and verifies them
    (:func:`resultant_toolkit.sweep.verify`); returns the rows by increasing id."""
    futures = [
        client.submit(
            sweep.run_shard, cfg, i, shards, threads=threads_per_task, as_frame=False,
            key=f"resultant-sweep-shard-{i}-of-{shards}-{time.time_ns()}",
        )
        for i in range(shards)
    ]
    rows = [r for part in client.gather(futures) for r in part]
    sweep.verify(rows, cfg)
    return sorted(rows, key=lambda r: r["id"])


def recheck(rows: Sequence[dict], cfg: sweep.SweepConfig, k: int, seed: int = 0) -> int:
    """Recomputes the counts of ``k`` random rows on the client from their exact inputs (the
    row's ``J2`` and vector) and compares; returns the number checked, raises on a mismatch."""
    rng = random.Random(seed)
    for r in rng.sample(list(rows), min(k, len(rows))):
        j = (cfg.J[0], r["j2"], cfg.J[2])
        v = (r["v1"], r["v2"], r["v3"])
        a, b = (cfg.fixed, v) if cfg.target == "b" else (v, cfg.fixed)
        c = gyrostat.counts(j, a, b)
        got = (r["real_roots"], r["orientations_b"], r["orientations_mirror"], r["continuum"])
        want = (c["real_roots"], c["orientations_b"], c["orientations_mirror"], c["continuum"])
        if got != want:
            raise RuntimeError(f"point {r['id']}: the cluster gave {got}, the client computes {want}")
    return min(k, len(rows))


def _vec(s: str) -> List[str]:
    parts = [p.strip() for p in s.split(",")]
    if len(parts) != 3:
        raise argparse.ArgumentTypeError(f'needs three comma-separated numbers, got "{s}"')
    return parts


def parse_args(argv: Optional[Sequence[str]] = None) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--J", required=True, type=_vec, metavar="J1,J2,J3")
    p.add_argument("--a", type=_vec, metavar="a1,a2,a3", help="the fixed a (sweeping b)")
    p.add_argument("--b", type=_vec, metavar="a_alpha,a_beta,a_gamma", help="the fixed b (sweeping a)")
    p.add_argument("--target", choices=["b", "a"], default="b")
    p.add_argument("--grid", choices=["equal-area", "latlon"], default="equal-area")
    p.add_argument("--resolution", type=float, default=5.0)
    p.add_argument("--j2-steps", type=int, default=None)
    p.add_argument("--tolerance", type=float, default=1e-9)
    p.add_argument("--normalize", action="store_true")
    p.add_argument("--shards", type=int, default=None, help="number of tasks (default: 4 per worker)")
    p.add_argument("--scheduler", default=None, help="address of a running scheduler (default: a LocalCluster)")
    p.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    p.add_argument("--threads-per-task", type=int, default=1, help="threads of each shard task")
    p.add_argument("--recheck", type=int, default=20, help="rows recomputed on the client")
    p.add_argument("-o", "--output", required=True, help="the CSV to write")
    return p.parse_args(argv)


def main(argv: Optional[Sequence[str]] = None) -> int:
    args = parse_args(argv)
    try:
        cfg = sweep.config(
            args.J, a=args.a, b=args.b, target=args.target, grid=args.grid, resolution=args.resolution,
            j2_steps=args.j2_steps, tolerance=args.tolerance, normalize=args.normalize,
        )
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    from dask.distributed import Client, LocalCluster

    start = time.perf_counter()
    cluster = None
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=args.threads_per_task,
                               processes=True, dashboard_address=":0")
        client = Client(cluster)
    try:
        workers = max(1, len(client.scheduler_info().get("workers", {})))
        shards = args.shards or 4 * workers
        try:
            rows = run_on_cluster(cfg, shards, client, args.threads_per_task)
        except sweep.IncompleteSweep as e:
            print(f"error: {e}", file=sys.stderr)
            return 2
        checked = recheck(rows, cfg, args.recheck)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    n = sweep.write_csv(rows, args.output)
    secs = time.perf_counter() - start
    print(
        f"dask sweep: {n} points in {shards} shards on {workers} workers, every point once with certified "
        f"counts ({checked} rechecked on the client); {secs:.2f} s -> {args.output}",
        file=sys.stderr,
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
