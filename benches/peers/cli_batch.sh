#!/usr/bin/env bash
# Issue 16's targets: the command line's batch modes against PARI/GP on the same instances, as a
# user runs them (wall clock of the whole process over N JSON lines, parsing and printing
# included), in one run so that the ratios are fair on a noisy machine.
#
#   benches/peers/cli_batch.sh            # N=2000 float53 instances, --digits 15
#   N=500 DIGITS=12 benches/peers/cli_batch.sh
#
# Prints, per mode, the seconds, the microseconds per line and PARI's time / ours (> 1: we are
# faster). PARI/GP (apt-get install -y pari-gp) runs peer_defs.gp's pg_full and pg_count
# (exact resultant, polsturm, polrootsreal at 19 digits, the back-substitution in floating
# point: uncertified) in one gp process per operation (pari_loop.gp). Each timing is the best of
# REPS runs (default 3).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
N="${N:-2000}"
DIGITS="${DIGITS:-15}"
REPS="${REPS:-3}"
SEED="${SEED:-20261213}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
echo "== machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg), $(date -u '+%Y-%m-%d %H:%M UTC')"
(cd "$root" && cargo build --release --bin resultant-cli --example peer_instances 2>&1 | tail -n 1)
target="${CARGO_TARGET_DIR:-$root/target}"
cli="$target/release/resultant-cli"
"$target/release/examples/peer_instances" "$out" "$N" "$SEED" 2>/dev/null
inst="$out/float53.jsonl"

# best wall clock of REPS runs of a command (stdout discarded), in seconds
best() {
  local b=""
  for _ in $(seq "$REPS"); do
    local t0 t1
    t0=$(date +%s.%N); "$@" > /dev/null; t1=$(date +%s.%N)
    b=$(python3 -c "t=$t1-$t0; b='$b'; print(t if b=='' else min(t, float(b)))")
  done
  echo "$b"
}

pari_full=""; pari_count=""
if command -v gp > /dev/null; then
  python3 "$here/to_gp.py" "$inst" "$out/float53.gp"
  pari() {
    echo "here=\"$here\"; datafile=\"$out/float53.gp\"; op=\"$1\"; read(\"$here/pari_loop.gp\")" \
      | gp -q -s 512M -D echo=0
  }
  pari_full=$(best pari full)
  pari_count=$(best pari count)
  echo "PARI/GP full pipeline: $pari_full s; count: $pari_count s (whole gp process, $N instances)"
else
  echo "PARI/GP not installed (apt-get install -y pari-gp): ratios skipped"
fi

row() {
  local label="$1" peer="$2"; shift 2
  local t; t=$(best "$@")
  python3 - "$label" "$t" "$N" "$peer" <<'PY'
import sys
label, t, n, peer = sys.argv[1], float(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
ratio = f"{float(peer) / t:6.1f}x" if peer else "     -"
print(f"{label:<48} {t:8.3f} s  {1e6 * t / n:9.1f} us/line  {n / t:10.0f} lines/s  PARI/ours {ratio}")
PY
}
for jobs in 1 2; do
  row "solve --batch --digits $DIGITS --resultant none -j$jobs" "$pari_full" \
    "$cli" solve --batch "$inst" --digits "$DIGITS" --resultant none --jobs "$jobs"
  row "solve --batch --digits $DIGITS (resultant exact) -j$jobs" "$pari_full" \
    "$cli" solve --batch "$inst" --digits "$DIGITS" --jobs "$jobs"
  row "count --batch -j$jobs" "$pari_count" "$cli" count --batch "$inst" --jobs "$jobs"
done
