#!/usr/bin/env bash
# Peer benchmarks of issue 5: the same seeded instance files through our certified pipeline,
# PARI/GP and python-flint (each skipped, with a message, when not installed), then one table.
#
#   benches/peers/run.sh                 # 1000 instances per family, seed 20261213
#   N=200 BUDGET_S=20 benches/peers/run.sh
#
# Environment: N (instances per family, default 1000), SEED (default 20261213), BUDGET_S
# (seconds of wall clock per family and operation for our pipeline and for python-flint, which
# then measure a prefix of the file; default 30; COUNT_BUDGET_S and FULL_BUDGET_S override it
# per operation), OUT (results directory, default
# benches/peers/results), PATH_FLAG (our solver path, default "default"), FAMILIES (default
# "float53 small rat53"), PARI_BLOCK (instances per PARI timing block, default 10), NO_PARI /
# NO_FLINT (set to skip that peer even when installed).
# Keep the whole run under ~10 minutes on the 2-core machine: the defaults take 5-8 minutes.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
N="${N:-1000}"
SEED="${SEED:-20261213}"
BUDGET_S="${BUDGET_S:-30}"
COUNT_BUDGET_S="${COUNT_BUDGET_S:-$BUDGET_S}"
FULL_BUDGET_S="${FULL_BUDGET_S:-$BUDGET_S}"
OUT="${OUT:-$here/results}"
PATH_FLAG="${PATH_FLAG:-default}"
FAMILIES="${FAMILIES:-float53 small rat53}"
PARI_BLOCK="${PARI_BLOCK:-10}"
mkdir -p "$OUT/instances"

echo "== machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load $(cut -d' ' -f1-3 /proc/loadavg), $(date -u '+%Y-%m-%d %H:%M UTC')"
echo "== building our examples (release)"
(cd "$root" && cargo build --release --example peer_timing --example peer_instances 2>&1 | tail -n 1)
bin="$root/target/release/examples"

echo "== instances: N=$N SEED=$SEED"
"$bin/peer_instances" "$OUT/instances" "$N" "$SEED"
(cd "$OUT/instances" && sha256sum float53.jsonl small.jsonl rat53.jsonl)

have_gp=0; have_flint=0
if [ -n "${NO_PARI:-}" ]; then
  echo "== PARI/GP: skipped (NO_PARI set)"
elif command -v gp >/dev/null 2>&1; then
  have_gp=1; echo "== PARI/GP: $(echo 'print(version())' | gp -q -D echo=0)"
else
  echo "== PARI/GP not installed (apt-get install -y pari-gp): skipped"
fi
if [ -n "${NO_FLINT:-}" ]; then
  echo "== python-flint: skipped (NO_FLINT set)"
elif python3 -c 'import flint' >/dev/null 2>&1; then
  have_flint=1; echo "== python-flint $(python3 -c 'import flint; print(flint.__version__, "(FLINT", flint.__FLINT_VERSION__ + ")")')"
else
  echo "== python-flint not installed (pip install python-flint): skipped"
fi

for fam in $FAMILIES; do
  inst="$OUT/instances/$fam.jsonl"
  echo "== $fam: ours"
  "$bin/peer_timing" "$inst" --out "$OUT/$fam.ours.jsonl" --path "$PATH_FLAG" \
    --count-budget-s "$COUNT_BUDGET_S" --full-budget-s "$FULL_BUDGET_S" --f64
  if [ $have_gp = 1 ]; then
    echo "== $fam: PARI/GP"
    python3 "$here/to_gp.py" "$inst" "$OUT/$fam.gp"
    rm -f "$OUT/$fam.pari.jsonl"
    t0=$(date +%s)
    echo "here=\"$here\"; datafile=\"$OUT/$fam.gp\"; outfile=\"$OUT/$fam.pari.jsonl\"; blk=$PARI_BLOCK; read(\"$here/peer.gp\")" \
      | gp -q -s 512M -D echo=0
    echo "   PARI/GP done in $(( $(date +%s) - t0 )) s"
  else
    rm -f "$OUT/$fam.pari.jsonl"
  fi
  if [ $have_flint = 1 ]; then
    echo "== $fam: python-flint"
    python3 "$here/peer_flint.py" "$inst" "$OUT/$fam.flint.jsonl" \
      --count-budget-s "$COUNT_BUDGET_S" --full-budget-s "$FULL_BUDGET_S"
  else
    rm -f "$OUT/$fam.flint.jsonl"
  fi
done

echo
echo "== per instance, microseconds (CPU time, means over the common prefix every tool ran; tool/ours > 1: the tool is slower)"
python3 "$here/report.py" "$OUT" $FAMILIES | tee "$OUT/table.md"
