#!/usr/bin/env bash
# Peer benchmark of the direct problem (issue 20): Singular (Groebner basis of the saturated
# system of PROBLEM.md section 5, vdim, eliminant in beta1, its real-root count) against
# `resultant-cli equilibria` (certified count and every equilibrium) on the same instances:
# PROBLEM.md's two instances and N-2 seeded ones (J tenths in [0.5, 3], k eighths in [-2, 2]).
#
#   benches/peers/direct_singular.sh          # N=20
#   N=50 benches/peers/direct_singular.sh
#
# Needs `Singular` (Debian: apt-get install -y singular); skipped with a message otherwise.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
N="${N:-20}"
out="${OUT:-$here/results}"
mkdir -p "$out"
if ! command -v Singular >/dev/null; then
  echo "Singular not installed: skipped (apt-get install -y singular)"; exit 0
fi
(cd "$root" && cargo build --release --bin resultant-cli 2>&1 | tail -n 1)
cli="${CARGO_TARGET_DIR:-$root/target}/release/resultant-cli"
python3 - "$N" > "$out/direct_instances.jsonl" <<'PY'
import json, random, sys
n = int(sys.argv[1]); rnd = random.Random(20)
cases = [(["1.1", "1.5", "1.9"], ["0.3", "-0.2", "0.25"]),
         (["1.144", "1.512", "1.950"], ["-1.618", "1.124", "0.554"])]
while len(cases) < n:
    j = sorted(rnd.randint(5, 30) for _ in range(3))
    if len(set(j)) < 3: continue
    k = [rnd.randint(-16, 16) for _ in range(3)]
    if 0 in k: continue
    cases.append(([f"{x}/10" for x in j], [f"{x}/8" for x in k]))
for i, (j, k) in enumerate(cases):
    print(json.dumps({"id": i, "J": j, "k": k}))
PY
# ours: certified count and every equilibrium (17 digits)
t0=$(date +%s.%N)
"$cli" equilibria --batch "$out/direct_instances.jsonl" > "$out/direct_ours.jsonl"
t1=$(date +%s.%N)
# Singular
python3 - "$out/direct_instances.jsonl" > "$out/direct.sing" <<'PY'
import json, sys
from fractions import Fraction
def q(s):
    if "/" in s: return s
    f = Fraction(s); return f"{f.numerator}/{f.denominator}"
print('LIB "elim.lib"; LIB "rootsur.lib"; system("--ticks-per-sec", 1000000);')
print('ring r = 0, (b1,b2,b3), dp; int t0; int tt = 0;')
for line in open(sys.argv[1]):
    c = json.loads(line); J = [q(x) for x in c["J"]]; k = [q(x) for x in c["k"]]
    print(f'''t0 = rtimer;
number J1 = {J[0]}; number J2 = {J[1]}; number J3 = {J[2]};
number k1 = {k[0]}; number k2 = {k[1]}; number k3 = {k[2]};
poly w1 = b2*(J3*b3+k3) - b3*(J2*b2+k2); poly w2 = b3*(J1*b1+k1) - b1*(J3*b3+k3); poly w3 = b1*(J2*b2+k2) - b2*(J1*b1+k1);
poly v1 = w2*b3 - w3*b2; poly v2 = w3*b1 - w1*b3; poly v3 = w1*b2 - w2*b1;
poly E5 = w1*J1*v1 + w2*J2*v2 + w3*J3*v3;
poly E4 = w1^2 + w2^2 + w3^2 + 3*(b1*J1*v1 + b2*J2*v2 + b3*J3*v3);
ideal I = E4, E5, b1^2 + b2^2 + b3^2 - 1;
ideal G = std(sat(I, ideal(w1, w2, w3))[1]);
int d = vdim(G);
ideal E = eliminate(G, b2*b3);
int nr = nrroots(E[1]);
tt = tt + (rtimer - t0);
print("{c['id']} " + string(d) + " " + string(2*nr));
kill J1, J2, J3, k1, k2, k3, w1, w2, w3, v1, v2, v3, E5, E4, I, G, d, E, nr;''')
print('print("total_us " + string(tt)); quit;')
PY
Singular -q "$out/direct.sing" > "$out/direct_singular.txt"
python3 - "$out" "$t0" "$t1" <<'PY'
import json, sys
out, t0, t1 = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
ours = [json.loads(l) for l in open(f"{out}/direct_ours.jsonl")]
sing = {}; total = None
for l in open(f"{out}/direct_singular.txt"):
    p = l.split()
    if not p: continue
    if p[0] == "total_us": total = int(p[1]) / 1e6
    elif len(p) == 3: sing[int(p[0])] = (int(p[1]), int(p[2]))
agree = sum(1 for o in ours if o["ok"] and sing.get(o["id"], (0, -1))[1] == o["counts"]["equilibria"])
n = len(ours)
print(f"instances {n}; counts agree on {agree}; vdim values {sorted(set(v[0] for v in sing.values()))}")
ours_ms = (t1 - t0) * 1e3 / n; sing_ms = total * 1e3 / n
print(f"ours (certified count + every equilibrium, incl. process start): {ours_ms:.2f} ms/instance")
print(f"Singular (basis, vdim, eliminant, real-root count): {sing_ms:.2f} ms/instance; ratio {sing_ms / ours_ms:.1f}x")
PY
