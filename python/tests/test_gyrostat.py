"""gyrostat.counts / solve / counts_many against resultant-cli (JSON) and against each other."""

import json
import math
import os
import random
from fractions import Fraction

import numpy as np
import pytest

from resultant_toolkit import InputError, gyrostat

J0, A0, B0 = (1, 2, 3), ("2/7", "3/7", "6/7"), ("1/9", "4/9", "8/9")
RANDOM_CASES = int(os.environ.get("RT_PY_RANDOM_CASES", "1000"))


def test_worked_example_counts():
    c = gyrostat.counts(J0, A0, B0)
    assert c == {"real_roots": 4, "orientations_b": 2, "orientations_mirror": 2, "continuum": False}
    # every spelling of the same exact numbers gives the same answer
    same = [
        ((1, 2, 3), (Fraction(2, 7), Fraction(3, 7), Fraction(6, 7)), (Fraction(1, 9), "4/9", Fraction(8, 9))),
        (np.array([1, 2, 3]), ["2/7", "3/7", "6/7"], ("1/9", "4/9", "8/9")),
        (("1", "2.0", "3e0"), A0, B0),
    ]
    for j, a, b in same:
        assert gyrostat.counts(j, a, b) == c


def test_worked_example_solve_matches_cli(cli_json):
    for digits, kb in [(20, 0), (5, "1/3"), (40, Fraction(-2, 5))]:
        ref = cli_json("solve", "--J", "1,2,3", "--a", "2/7,3/7,6/7", "--b", "1/9,4/9,8/9",
                       "--digits", digits, "--k-beta", str(kb), "--format", "json")
        got = gyrostat.solve(J0, A0, B0, digits=digits, k_beta=kb)
        assert got == ref
        assert got["counts"] == {"real_roots": 4, "orientations_b": 2, "orientations_mirror": 2}
        assert len(got["orientations"]) == 4


def _unit(rng, zero=None):
    """An exact rational unit vector from stereographic parameters (optionally with a zero
    component at index `zero`)."""
    while True:
        s = Fraction(rng.randint(-30, 30), rng.randint(1, 25))
        t = Fraction(rng.randint(-30, 30), rng.randint(1, 25))
        if zero is not None:
            s = Fraction(0)
        d = 1 + s * s + t * t
        v = [2 * s / d, 2 * t / d, (1 - s * s - t * t) / d]
        if zero is not None:
            v = [v[1], v[2]]
            v.insert(zero, Fraction(0))
        else:
            rng.shuffle(v)
        if sum(x * x for x in v) == 1:
            return [str(x) for x in v]


def _float_unit(rng):
    while True:
        v = [rng.uniform(-1, 1) for _ in range(3)]
        n = math.sqrt(sum(x * x for x in v))
        if n > 0.1:
            return [x / n for x in v]


def _case(rng, i):
    kind = rng.random()
    if kind < 0.15:  # float53: doubles at their exact binary values
        j = sorted(rng.uniform(0.1, 10) for _ in range(3))
        return j, _float_unit(rng), _float_unit(rng), "0"
    j = sorted(rng.sample(range(1, 25), 3))
    if rng.random() < 0.3:
        j = [str(Fraction(x, rng.randint(1, 7))) for x in j]
        j = sorted(j, key=Fraction)
        if len(set(map(Fraction, j))) < 3:
            j = ["1", "2", "5"]
    else:
        j = [str(x) for x in j]
    kb = str(Fraction(rng.randint(-5, 5), rng.randint(1, 4)))
    if kind < 0.25:  # degenerate: a zero component of b or a (other branches)
        return j, _unit(rng, zero=rng.choice([None, 0, 1, 2])), _unit(rng, zero=rng.choice([0, 1, 2])), kb
    if kind < 0.30:  # invalid: unordered moments or a vector off the sphere
        if rng.random() < 0.5:
            return [j[1], j[0], j[2]], _unit(rng), _unit(rng), kb
        return j, _unit(rng), ["1/2", "1/2", "1/2"], kb
    return j, _unit(rng), _unit(rng), kb


def test_random_instances_match_cli_json(cli, tmp_path):
    rng = random.Random(20261221)
    cases = [_case(rng, i) for i in range(RANDOM_CASES)]
    lines = [json.dumps({"id": i, "J": j, "a": a, "b": b, "k_beta": kb}) for i, (j, a, b, kb) in enumerate(cases)]
    # the CLI (one process, one thread) and the bindings (two Python threads: solve releases
    # the GIL) run at the same time
    import subprocess
    from concurrent.futures import ThreadPoolExecutor

    proc = subprocess.Popen([str(cli.path), "solve", "--batch", "-", "--jobs", "1", "--digits", "12"],
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)

    def ours(case):
        j, a, b, kb = case
        try:
            return gyrostat.solve(j, a, b, digits=12, k_beta=kb)
        except InputError as e:
            return e

    with ThreadPoolExecutor(1) as pool:
        fut = pool.submit(proc.communicate, "\n".join(lines) + "\n")
        got_all = [ours(c) for c in cases]
        out, err = fut.result()
    assert proc.returncode == 0, err
    refs = [json.loads(l) for l in out.splitlines()]
    assert [r["id"] for r in refs] == list(range(len(cases)))
    errors = 0
    for (j, a, b, kb), ref, got in zip(cases, refs, got_all):
        ref = dict(ref)
        del ref["id"]
        if not ref["ok"]:
            errors += 1
            assert isinstance(got, InputError), (j, a, b)
            want = ref["error"]
            assert (got.kind, got.field, got.message) == (want["kind"], want["field"], want["message"])
            with pytest.raises(InputError):
                gyrostat.counts(j, a, b)
            continue
        assert got == ref, (j, a, b, kb)
        c = gyrostat.counts(j, a, b)
        assert {k: c[k] for k in ("real_roots", "orientations_b", "orientations_mirror")} == got["counts"]
    assert 0 < errors < len(cases) // 5


def _float53(rng, n):
    J = np.sort(rng.uniform(0.1, 10, size=(n, 3)), axis=1)
    a = rng.uniform(-1, 1, size=(n, 3))
    b = rng.uniform(-1, 1, size=(n, 3))
    a /= np.linalg.norm(a, axis=1)[:, None]
    b /= np.linalg.norm(b, axis=1)[:, None]
    return J, a, b


def test_counts_many_matches_counts_row_by_row():
    rng = np.random.default_rng(5)
    J, a, b = _float53(rng, 1500)
    # invalid and special rows
    J[3] = [2.0, 1.0, 3.0]          # unordered
    a[4] = [0.5, 0.5, 0.5]          # not unit
    J[5] = [0.0, 1.0, 2.0]          # nonpositive
    b[6] = [np.nan, 0.0, 1.0]       # not a number
    a[7] = [1e-90, 0.0, 1.0]        # exact value too long (the CLI's size limit)
    b[8] = [0.0, 0.6, 0.8]          # a_alpha = 0: the resultant branch does not apply
    b[9] = [1.0, 0.0, 0.0]
    counts, reasons = gyrostat.counts_many(J, a, b)
    assert counts.shape == (1500, 3) and counts.dtype == np.int64 and len(reasons) == 1500
    for i in range(1500):
        try:
            c = gyrostat.counts(J[i].tolist(), a[i].tolist(), b[i].tolist())
        except InputError as e:
            assert reasons[i] == str(e), i
            assert counts[i].tolist() == [-1, -1, -1]
            continue
        assert reasons[i] is None, (i, reasons[i])
        rr = -1 if c["real_roots"] is None else c["real_roots"]
        assert counts[i].tolist() == [rr, c["orientations_b"], c["orientations_mirror"]], i
    assert [reasons[i] is not None for i in range(3, 10)] == [True] * 5 + [False] * 2
    assert reasons[3].startswith("J: moments") and reasons[4].startswith("a: a is not a unit vector")
    assert reasons[7].startswith("a: component 1: the exact value has a")
    assert counts[8, 0] == -1 and counts[8, 1] >= 0
    # threads give the same answer; a (3,) row is broadcast
    c1, r1 = gyrostat.counts_many(J, a, b, threads=1)
    assert (c1 == counts).all() and r1 == reasons
    cb, rb = gyrostat.counts_many([1.0, 2.0, 3.0], a[10:60], b[10:60])
    for i in range(10, 60):
        want = gyrostat.counts([1.0, 2.0, 3.0], a[i].tolist(), b[i].tolist())
        assert cb[i - 10, 1] == want["orientations_b"] and rb[i - 10] is None


def test_counts_many_floats_are_bit_exact():
    # 0.1 is not 1/10: J = (0.1, 0.2, 0.3) as doubles differs from the decimals; the doubles are
    # exactly what counts(float...) sees, and counts_many must agree with it bit for bit
    J = np.array([[0.1, 0.2, 0.30000000000000004]])
    a = np.array([[0.6, 0.8, 0.0]])
    b = np.array([[0.36, 0.48, 0.8]])
    c, r = gyrostat.counts_many(J, a, b)
    want = gyrostat.counts([0.1, 0.2, 0.30000000000000004], [0.6, 0.8, 0.0], [0.36, 0.48, 0.8])
    assert r == [None] and c[0, 1:].tolist() == [want["orientations_b"], want["orientations_mirror"]]


def test_counts_many_empty_and_shape_errors():
    c, r = gyrostat.counts_many(np.zeros((0, 3)), np.zeros((0, 3)), np.zeros((0, 3)))
    assert c.shape == (0, 3) and r == []
    for args, field in [
        ((np.zeros((2, 2)), np.zeros((2, 3)), np.zeros((2, 3))), "J"),
        ((np.zeros((3, 3)), np.zeros((2, 3)), np.zeros((3, 3))), "a"),
        ((np.zeros((2, 3)), np.zeros((2, 3)), [["x", 1, 2]] * 2), "b"),
    ]:
        with pytest.raises(InputError) as e:
            gyrostat.counts_many(*args)
        assert e.value.field == field
    with pytest.raises(InputError) as e:
        gyrostat.counts_many(np.ones((1, 3)), np.ones((1, 3)), np.ones((1, 3)), threads=0)
    assert e.value.field == "threads"


@pytest.mark.parametrize("j,a,b,field,kind", [
    ((2, 1, 3), A0, B0, "J", "moments_not_strictly_ordered"),
    ((0, 1, 3), A0, B0, "J", "nonpositive_moment"),
    ((1, 2), A0, B0, "J", "parse"),
    (("1", "two", "3"), A0, B0, "J", "parse"),
    ((1, 2, 3), (True, 0, 1), B0, "a", "parse"),
    ((1, 2, 3), (None, 0, 1), B0, "a", "parse"),
    ((1, 2, 3), 5, B0, "a", "parse"),
    ((1, 2, 3), A0, (1, 1, 0), "b", "not_unit"),
    ((1, 2, 3), A0, (0.6, 0.8, 1e-5), "b", "not_unit"),
    ((1, 2, 3), A0, ("9" * 150, 0, 1), "b", "parse"),
    ((1, 2, 3), A0, (float("inf"), 0, 1), "b", "parse"),
])
def test_gyrostat_errors_name_field_and_kind(cli, j, a, b, field, kind):
    with pytest.raises(InputError) as e:
        gyrostat.counts(j, a, b)
    assert (e.value.field, e.value.kind) == (field, kind), str(e.value)
    with pytest.raises(InputError):
        gyrostat.solve(j, a, b)


def test_messages_are_the_clis(cli):
    with pytest.raises(InputError) as e:
        gyrostat.counts((1, 2, 3), A0, (1, 1, 0))
    code, _, err = cli("count", "--J", "1,2,3", "--a", "2/7,3/7,6/7", "--b", "1,1,0")
    assert code == 2 and err.strip() == f"error: {e.value}"


def test_normalize_and_solve_options():
    # (1, 1, 0) is not unit; normalize replaces it by a nearby exact unit vector
    c = gyrostat.counts((1, 2, 3), A0, (1, 1, 0), normalize=True)
    assert c["orientations_b"] >= 0
    s = gyrostat.solve((1, 2, 3), A0, (1, 1, 0), normalize=True)
    assert "replaced by an exact unit vector" in s["note"]
    for bad, field in [({"digits": 0}, "digits"), ({"digits": 1001}, "digits"), ({"digits": "5"}, "digits"),
                       ({"k_beta": "x"}, "k_beta"), ({"k_beta": float("nan")}, "k_beta"), ({"k_beta": [1]}, "k_beta")]:
        with pytest.raises(InputError) as e:
            gyrostat.solve(J0, A0, B0, **bad)
        assert e.value.field == field
    # k_beta as float is its exact binary value
    assert gyrostat.solve(J0, A0, B0, k_beta=0.5) == gyrostat.solve(J0, A0, B0, k_beta="1/2")


def test_input_error_pickles():
    import pickle

    try:
        gyrostat.counts((2, 1, 3), A0, B0)
    except InputError as e:
        e2 = pickle.loads(pickle.dumps(e))
        assert (e2.field, e2.kind, e2.message, str(e2)) == (e.field, e.kind, e.message, str(e))


def test_solve_stability_matches_cli(cli_json):
    ref = cli_json("solve", "--J", "1,2,3", "--a", "2/7,3/7,6/7", "--b", "1/9,4/9,8/9",
                   "--digits", 8, "--resultant", "none", "--stability", "--format", "json")
    got = gyrostat.solve(J0, A0, B0, digits=8, resultant="none", stability=True)
    assert got == ref
    verdicts = {o["stability"]["verdict"] for o in got["orientations"]}
    assert verdicts <= {"lyapunov", "gyroscopic", "unstable", "undecided"}
    # without the flag there is no stability key
    assert "stability" not in gyrostat.solve(J0, A0, B0, digits=8, resultant="none")["orientations"][0]


@pytest.mark.parametrize("J, k", [
    (["1.1", "1.5", "1.9"], ["0.3", "-0.2", "0.25"]),
    ([1, 2, 3], [0, 0, 0]),
    (["1.144", "1.512", "1.950"], ["-1.618", "1.124", "0.554"]),
])
def test_equilibria_matches_cli(cli_json, J, k):
    ref = cli_json("equilibria", "--J", ",".join(map(str, J)), "--k=" + ",".join(map(str, k)),
                   "--digits", 10, "--format", "json")
    got = gyrostat.equilibria(J, k, digits=10)
    assert got == ref
    n = got["counts"]["equilibria"]
    assert n % 2 == 0 and 8 <= n <= 24
    assert n == len(got["equilibria"])


def test_equilibria_errors_name_the_field():
    with pytest.raises(InputError) as e:
        gyrostat.equilibria([3, 2, 1], [0, 0, 0])
    assert e.value.field == "J"
    with pytest.raises(InputError) as e:
        gyrostat.equilibria([1, 2, 3], [0, 0])
    assert e.value.field == "k"
    with pytest.raises(InputError) as e:
        gyrostat.equilibria([1, 2, 3], [0, 0, 0], digits=0)
    assert e.value.field == "digits"
