"""real_roots, count_real_roots, resultant: against the CLI, planted roots and identities."""

import math
import random
from fractions import Fraction

import pytest

import resultant_toolkit as rt
from resultant_toolkit import InputError


def planted(roots):
    """The text of prod (x - r) for rational r, and the roots."""
    return "*".join(f"(x - ({r}))" for r in roots)


POLYS = [
    "x^2 - 2",
    "(x - 1/2)^2*(x^2 - 2)",
    "x^8 - 3*x^5 + 1/2*x - 7",
    "x^5 - 10*x^3 + 1/1000*x",
    "(x^2 - 3)^3*(x + 7/3)",
    "1000000*x^4 - 1",
    "x^3",
    "5",
]


@pytest.mark.parametrize("poly", POLYS)
@pytest.mark.parametrize("digits", [3, 20, 40])
def test_real_roots_agree_with_the_cli(cli_json, poly, digits):
    ref = cli_json("roots", "--poly", poly, "--digits", digits, "--format", "json")
    got = rt.real_roots(poly, digits=digits)
    assert all(set(r.to_dict()) == {"lo", "hi", "multiplicity", "value", "approx"} for r in got)
    assert [(r.lo, r.hi, r.multiplicity, r.value) for r in got] == [
        (x["lo"], x["hi"], x["multiplicity"], x["value"]) for x in ref["roots"]
    ]
    assert rt.count_real_roots(poly) == ref["real_roots"] == len(got)
    for r in got:
        lo, hi = Fraction(r.lo), Fraction(r.hi)
        assert lo <= hi
        # approx lies in the isolating interval, up to one ulp of rounding
        assert float(lo) - 1e-15 * max(1, abs(float(lo))) <= r.approx <= float(hi) + 1e-15 * max(1, abs(float(hi)))
        assert r["value"] == r.value


@pytest.mark.parametrize("interval,cli_interval", [
    ((0, 1), "0,1"), ("-inf,0", "-inf,0"), ((None, "1/2"), "-inf,1/2"), ((Fraction(1, 2), float("inf")), "1/2,inf"),
    (("-3/2", "3/2"), "-3/2,3/2"), ((0.5, 2), "1/2,2"),
])
def test_intervals_agree_with_the_cli(cli_json, interval, cli_interval):
    poly = "(x - 1/2)^2*(x^2 - 2)*(x + 3)"
    ref = cli_json("roots", "--poly", poly, "--interval", cli_interval, "--format", "json")
    got = rt.real_roots(poly, interval=interval)
    assert [r.lo for r in got] == [x["lo"] for x in ref["roots"]]
    assert rt.count_real_roots(poly, interval=interval) == ref["real_roots"]


def test_planted_rational_roots_are_exact():
    rng = random.Random(7)
    for _ in range(30):
        roots = sorted({Fraction(rng.randint(-50, 50), rng.randint(1, 12)) for _ in range(rng.randint(1, 6))})
        mult = [rng.randint(1, 3) for _ in roots]
        text = "*".join(f"(x - ({r}))^{m}" for r, m in zip(roots, mult))
        got = rt.real_roots(text, digits=25)
        assert len(got) == len(roots)
        for r, q, m in zip(got, roots, mult):
            assert Fraction(r.lo) <= q <= Fraction(r.hi)
            assert r.lo != r.hi or Fraction(r.lo) == q
            assert r.multiplicity == m
            assert abs(r.approx - float(q)) <= math.ulp(float(q))
            assert Fraction(r.value) == round(q, 25 - 1 - math.floor(math.log10(abs(q)))) if q else r.value.startswith("0")
        # closed interval: an end that is a root counts
        lo, hi = roots[0], roots[-1]
        assert rt.count_real_roots(text, interval=(lo, hi)) == len(roots)
        if len(roots) > 1:
            assert rt.count_real_roots(text, interval=(lo + Fraction(1, 10**9), hi)) == len(roots) - 1


def test_irrational_roots_bracket_and_round_correctly():
    # roots of x^2 - n: +-sqrt(n); the value is sqrt(n) rounded to 30 digits
    from decimal import Decimal, getcontext

    getcontext().prec = 60
    for n in (2, 3, 5, 10, 99):
        got = rt.real_roots(f"x^2 - {n}", digits=30)
        s = Decimal(n).sqrt()
        if s < 10:
            assert got[1].value == format(s, ".29f")
        assert Fraction(got[1].lo) ** 2 < n < Fraction(got[1].hi) ** 2
        assert got[0].value == "-" + got[1].value


def test_var_and_other_variable_names():
    assert [r.value for r in rt.real_roots("t^2 - 4", digits=3)] == ["-2.00", "2.00"]
    with pytest.raises(InputError) as e:
        rt.count_real_roots("y^2 + x", var="y")  # x occurs too
    assert e.value.field == "poly"
    assert rt.count_real_roots("y^2 - 4", var="y") == 2
    with pytest.raises(InputError) as e:
        rt.real_roots("x*y - 1")
    assert e.value.field == "var" and "several variables" in e.value.message
    with pytest.raises(InputError) as e:
        rt.real_roots("x^2 - 1", var="1x")
    assert e.value.field == "var"


def test_resultant_identities_and_cli(cli):
    # Res_x(x - c, g) = g(c) and Res(g, f) = (-1)^(deg f deg g) Res(f, g)
    assert rt.resultant("x - 3", "x^2 + y", "x") == rt.resultant("x^2 + y", "x - 3", "x") == "y + 9"
    r = rt.resultant("x^2 - y", "x - 2", "x")
    code, out, err = cli("res", "--f", "x^2 - y", "--g", "x - 2", "--var", "x")
    assert code == 0, err
    assert r == out.strip()
    # a common factor gives zero
    assert rt.resultant("(x - y)*(x + 1)", "(x - y)*(x^2 + 3)", "x") == "0"
    # Res_x(x^2 - 2, x^2 - 3) = prod over roots: (2 - 3)^2 = 1
    assert rt.resultant("x^2 - 2", "x^2 - 3", "x") == "1"
    for f, g, v in [("x^3 + y*x + z", "3*x^2 + y", "x"), ("x^2*y + 1/2", "x*y^2 - 3", "y"), ("a*x + b", "c*x + d", "x")]:
        code, out, err = cli("res", "--f", f, "--g", g, "--var", v)
        assert code == 0, err
        assert rt.resultant(f, g, v) == out.strip()


@pytest.mark.parametrize("call,field,kind", [
    (lambda: rt.real_roots("x^2 +* 1"), "poly", "parse"),
    (lambda: rt.real_roots("0"), "poly", "invalid"),
    (lambda: rt.count_real_roots("0"), "poly", "invalid"),
    (lambda: rt.real_roots("x^2 - 1", interval=(2, 1)), "interval", "invalid"),
    (lambda: rt.real_roots("x^2 - 1", interval="1"), "interval", "parse"),
    (lambda: rt.real_roots("x^2 - 1", interval=("a", 1)), "interval", "parse"),
    (lambda: rt.real_roots("x^2 - 1", interval=(float("inf"), 1)), "interval", "invalid"),
    (lambda: rt.real_roots("x^2 - 1", interval=(0, float("nan"))), "interval", "parse"),
    (lambda: rt.real_roots("x^2 - 1", interval=5), "interval", "parse"),
    (lambda: rt.real_roots("x^2 - 1", digits=0), "digits", "invalid"),
    (lambda: rt.real_roots("x^2 - 1", digits=10001), "digits", "invalid"),
    (lambda: rt.real_roots("x^2 - 1", digits=2.5), "digits", "parse"),
    (lambda: rt.real_roots(3), "poly", "parse"),
    (lambda: rt.resultant("x +", "x", "x"), "f", "parse"),
    (lambda: rt.resultant("x", "(x", "x"), "g", "parse"),
    (lambda: rt.resultant("x", "x", "2x"), "var", "parse"),
    (lambda: rt.resultant("x", "x", None), "var", "parse"),
])
def test_errors_name_the_field(call, field, kind):
    with pytest.raises(InputError) as e:
        call()
    assert e.value.field == field and e.value.kind == kind
    assert str(e.value) == f"{field}: {e.value.message}" and e.value.message
    assert isinstance(e.value, ValueError)


def test_parse_error_shows_the_column(cli):
    with pytest.raises(InputError) as e:
        rt.real_roots("x^2 +* 1")
    code, _, err = cli("roots", "--poly", "x^2 +* 1")
    assert code == 2
    # the CLI prints "error: --poly: <message>"
    assert err.strip() == f"error: --poly: {e.value.message}".strip()
    assert e.value.message.splitlines()[-1].strip() == "^"
