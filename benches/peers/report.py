#!/usr/bin/env python3
"""Aggregate the per-instance records of benches/peers/run.sh into the comparison table and
check that every tool's counts agree with ours.

Usage: report.py RESULTS_DIR FAMILY [FAMILY ...]

Reads RESULTS_DIR/FAMILY.{ours,pari,flint}.jsonl (whichever exist). A record is either
per instance ({"id", "count_us"?, "full_us"?, counts...}) or a timing block
({"block": first index, "n": size, "count_us" or "full_us": time per instance}).
Times of different tools are compared on the same instances: the longest prefix of the file
that every tool timed (ours may stop early on a time budget), cut at a block boundary of every
tool. Ratios are peer mean / our mean (> 1: the peer is slower).
"""
import json
import os
import statistics
import sys

TOOLS = [("ours", "ours (certified, default path)"), ("pari", "PARI/GP"), ("flint", "python-flint")]


def load(path):
    recs, blocks = {}, {"count_us": [], "full_us": [], "f64_us": []}
    with open(path) as f:
        for line in f:
            if not line.strip():
                continue
            r = json.loads(line)
            if "block" in r:
                for k in blocks:
                    if k in r:
                        blocks[k].append((r["block"], r["n"], r[k]))
            else:
                recs.setdefault(r["id"], {}).update(r)
                for k in blocks:
                    if k in r:
                        blocks[k].append((r["id"], 1, r[k]))
    for k in blocks:
        blocks[k].sort()
    return recs, blocks


def covered(blocks):
    """Length of the contiguous prefix 0..P covered by the blocks."""
    p = 0
    for start, n, _ in blocks:
        if start != p:
            break
        p += n
    return p


def boundaries(blocks):
    out, p = {0}, 0
    for start, n, _ in blocks:
        p = start + n
        out.add(p)
    return out


def stats(blocks, upto):
    inside = [(n, t) for s, n, t in blocks if s + n <= upto]
    if not inside:
        return None
    total = sum(n for n, _ in inside)
    mean = sum(n * t for n, t in inside) / total
    med = statistics.median(t for _, t in inside)
    return total, mean, med, max(n for n, _ in inside)


def fmt(x):
    if x is None:
        return "-"
    return f"{x:,.1f}" if x < 100 else f"{x:,.0f}"


def main():
    d = sys.argv[1]
    rows, problems = [], []
    for fam in sys.argv[2:]:
        data = {}
        for tool, _ in TOOLS:
            path = os.path.join(d, f"{fam}.{tool}.jsonl")
            if os.path.exists(path) and os.path.getsize(path) > 0:
                data[tool] = load(path)
        if "ours" not in data:
            continue
        ours_recs = data["ours"][0]
        # --- agreement of counts
        for tool, (recs, _) in data.items():
            for i, r in sorted(recs.items()):
                o = ours_recs.get(i, {})
                checks = [("real_roots", "real_roots"), ("full_real_roots", "real_roots"),
                          ("full_nb", "nb"), ("full_nm", "nm")]
                if tool == "ours":
                    checks = [("full_nb", "nb"), ("full_nm", "nm"),
                              ("f64_real_roots", "real_roots"), ("f64_nb", "nb"), ("f64_nm", "nm")]
                for mine, theirs in checks:
                    if mine in r and theirs in o and r[mine] != o[theirs]:
                        problems.append((fam, tool, i, mine, r[mine], theirs, o[theirs]))
        # --- timing on common prefixes
        upto = {}
        for op in ("count_us", "full_us"):
            tools = [t for t in data if data[t][1][op]]
            if not tools:
                continue
            p = min(covered(data[t][1][op]) for t in tools)
            common = set.intersection(*(boundaries(data[t][1][op]) for t in tools))
            upto[op] = max(b for b in common if b <= p)
        ours_stats = {op: stats(data["ours"][1][op], upto.get(op, 0)) for op in ("count_us", "full_us")}
        for tool, label in TOOLS:
            if tool not in data:
                continue
            cells = [fam, label]
            for op in ("count_us", "full_us"):
                st = stats(data[tool][1][op], upto.get(op, 0)) if data[tool][1][op] else None
                if st is None:
                    cells += ["-", "-", "-"]
                    continue
                n, mean, med, blk = st
                cells += [str(n), fmt(mean), fmt(med) + ("" if blk == 1 else f" (blocks of {blk})")]
            for op in ("count_us", "full_us"):
                st = stats(data[tool][1][op], upto.get(op, 0)) if data[tool][1][op] else None
                o = ours_stats[op]
                cells.append("-" if (st is None or o is None) else f"{st[1] / o[1]:.3g}")
            rows.append(cells)
        f64 = data["ours"][1]["f64_us"]
        if f64:
            n, mean, med, _ = stats(f64, 10**9)
            o = ours_stats["full_us"]
            o_all = stats(data["ours"][1]["full_us"], 10**9)
            rows.append([fam, "f64 baseline (uncertified, ours)", "-", "-", "-", str(n), fmt(mean), fmt(med),
                         "-", "-" if o_all is None else f"{mean / o_all[1]:.3g}"])
    head = ["family", "tool", "n count", "count mean us", "count median us", "n full", "full mean us",
            "full median us", "count: tool/ours", "full: tool/ours"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for r in rows:
        print("| " + " | ".join(r) + " |")
    print()
    if problems:
        print(f"DISAGREEMENTS ({len(problems)}):")
        by = {}
        for fam, tool, i, mine, v, theirs, w in problems:
            by.setdefault((fam, tool, mine), []).append((i, v, w))
        for (fam, tool, mine), lst in sorted(by.items()):
            ex = ", ".join(f"id {i}: {v} vs ours {w}" for i, v, w in lst[:8])
            print(f"  {fam} {tool}.{mine}: {len(lst)} instance(s): {ex}{' ...' if len(lst) > 8 else ''}")
    else:
        print("All counts agree with ours on every instance each tool ran.")


if __name__ == "__main__":
    main()
