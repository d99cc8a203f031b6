#!/usr/bin/env bash
# Issue 18 peer bench: real roots to 20 significant digits, ours (roots::real_roots, Method::Auto
# and Method::Exact, in process) against PARI/GP polrootsreal (default precision, in process),
# on the polynomials of roots_bench.jsonl, then `resultant-cli roots --batch` over the file
# against PARI's loop over the same file. Prints one table with the ratios and whether the
# answers agree (the same roots counted with multiplicity; every root within 1e-19 relative of
# PARI's at the same position).
#
#   benches/peers/roots_run.sh            # BUDGET_MS=200 per polynomial and method
#
# Needs PARI/GP (apt-get install -y pari-gp); without it only our side runs.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
BUDGET_MS="${BUDGET_MS:-200}"
OUT="${OUT:-$here/results}"
mkdir -p "$OUT"
data="$here/roots_bench.jsonl"
echo "== machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg), $(date -u '+%Y-%m-%d %H:%M UTC')"
[ -n "${NO_BUILD:-}" ] || (cd "$root" && cargo build --release --example roots_timing --bin resultant-cli 2>&1 | tail -n 1)
tdir="${CARGO_TARGET_DIR:-$root/target}/release"
"$tdir/examples/roots_timing" "$data" "$BUDGET_MS" > "$OUT/roots.ours.jsonl"
# batch: best of 5 passes over the file, one process each (start-up included)
python3 - "$tdir/resultant-cli" "$data" > "$OUT/roots.batch.txt" <<'PY'
import subprocess, sys, time
best = 1e9
for _ in range(5):
    t = time.perf_counter()
    subprocess.run([sys.argv[1], "roots", "--batch", sys.argv[2]], check=True, stdout=subprocess.DEVNULL)
    best = min(best, time.perf_counter() - t)
print(f"{best * 1e6:.1f}")
PY
if command -v gp >/dev/null 2>&1; then
  python3 - "$data" > "$OUT/roots.gp" <<'PY'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
print("[" + ",".join('["%s","%s"]' % (r["id"], r["poly"]) for r in rows) + "]")
PY
  (cd "$here" && echo "datafile=\"$OUT/roots.gp\"; budget=$BUDGET_MS; read(\"roots_peer.gp\")" | gp -q -s 512M) > "$OUT/roots.pari.tsv"
  echo "== $(echo 'print(version())' | gp -q)"
else
  echo "== PARI/GP not installed: our side only"; : > "$OUT/roots.pari.tsv"
fi
python3 - "$OUT" <<'PY'
import json, sys
from decimal import Decimal
out = sys.argv[1]
ours = [json.loads(l) for l in open(f"{out}/roots.ours.jsonl")]
pari = {}
pari_batch = None
for l in open(f"{out}/roots.pari.tsv"):
    f = l.rstrip("\n").split("\t")
    if f[0] == "batch":
        pari_batch = float(f[1]); continue
    if len(f) >= 3:
        pari[f[0]] = (float(f[1]), int(f[2]), [Decimal(x.replace(" ", "")) for x in f[3].split(",")] if len(f) > 3 and f[3] else [])
print("| polynomial | PARI/GP polrootsreal | ours, Auto | Auto / PARI | ours, Exact | Exact / PARI | path | agree |")
print("|---|---|---|---|---|---|---|---|")
for o in ours:
    pid = o["id"]
    path = "x^%d -> z, " % o["substitution"] if o["substitution"] > 1 else ""
    if o["exact_fallback"]:
        path += "exact VCA"
    elif o.get("exact_race", 0):
        path += f"exact race (budgeted VCA), {o['exact_race']} roots"
    else:
        path += f"{o['float_roots']} float-proved, {o.get('split_windows', 0)} split windows, {o['exact_windows']} exact windows"
    agree = "auto=exact" if o["agree"] else "AUTO != EXACT"
    if pid in pari:
        t, n, roots = pari[pid]
        # PARI lists roots with multiplicity: expand ours the same way
        mine = [Decimal(v) for v, m in zip(o["values"], o.get("multiplicities", [1] * len(o["values"]))) for _ in range(m)]
        ok = len(mine) == n and all(abs(a - r) <= abs(r) * Decimal("1e-19") + Decimal("1e-60") for a, r in zip(mine, roots))
        agree += ", = PARI" if ok else ", != PARI"
        print(f"| {pid} | {t:.1f} us | {o['auto_us']:.1f} us | {o['auto_us']/t:.2f}x | {o['exact_us']:.1f} us | {o['exact_us']/t:.2f}x | {path} | {agree} |")
    else:
        print(f"| {pid} | - | {o['auto_us']:.1f} us | - | {o['exact_us']:.1f} us | - | {path} | {agree} |")
batch = float(open(f"{out}/roots.batch.txt").read())
if pari_batch:
    print(f"\n`roots --batch` over the file (one process, start-up included, best of 5): {batch:.0f} us; PARI's loop (in gp, eval + polrootsreal): {pari_batch:.0f} us; ratio {batch/pari_batch:.2f}x")
else:
    print(f"\n`roots --batch` over the file: {batch:.0f} us")
PY
