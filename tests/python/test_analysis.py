"""lash.routh, lash.stability, lash.stability_map: the numbers of `lash routh --json` and
`lash stability --json` / `--map`.

Checks: for regular polynomials and both special cases (zero first-column element, zero row) the
verdict, counts, Routh array, events, auxiliary polynomials and roots equal the CLI's JSON exactly;
known closed forms (the Routh array of a cubic, the imaginary roots +-j of (p^2 + 1)(p + 1)(p + 2));
the error system's polynomial, roots, state matrix, base loop, printed polynomial, parameters and
stable intervals equal `lash stability --json --limits`; the stability map equals the CLI's CSV cell
for cell; bad input raises lash.ConfigError with the key.
"""
import csv
import math

import numpy as np
import pytest

import lash
from conftest import scenario_path

POLYS = [
    [1, 2, 3, 4, 5],            # two rhp roots
    [1, 6, 11, 6],              # (p+1)(p+2)(p+3): stable
    [1, 3, 3, 1],               # (p+1)^3
    [1, 3, 3, 3, 2],            # (p^2 + 1)(p + 1)(p + 2): zero row, marginal
    [1, 1, 2, 2, 3, 5],         # zero first-column element
    [1, 0, 2, 0, 1],            # (p^2 + 1)^2: repeated imaginary roots
    [2, -3, 1e-3, 4, 5],        # tiny coefficient
    [1, 0, 0, 0, 1],            # zero rows twice
]


def roots_of(cli_list):
    return np.array([complex(z["re"], z["im"]) for z in cli_list])


def check_routh(r, j):
    assert list(r.coefficients) == j["coefficients"] and r.degree == j["degree"]
    assert r.verdict == j["verdict"] and r.stable == (j["verdict"] == "stable")
    assert (r.rhp, r.imag, r.lhp) == (j["counts"]["rhp"], j["counts"]["imag"], j["counts"]["lhp"])
    assert r.zero_roots == j["zero_roots"]
    assert list(r.analysed_coefficients) == j["analysed_coefficients"] and list(r.shifts) == j["shifts"]
    assert len(r.rows) == len(j["table"])
    for mine, theirs in zip(r.rows, j["table"]):
        assert mine["power"] == theirs["power"] and list(mine["entries"]) == theirs["entries"]
        assert mine["origin"] == theirs["origin"] and mine["epsilon"] == theirs["epsilon"]
    assert r.events == j["events"]
    assert [list(a) for a in r.auxiliary_polynomials] == j["auxiliary_polynomials"]
    assert r.sign_changes == j["sign_changes"] and r.repeated_imaginary == j["repeated_imaginary"]
    assert np.array_equal(r.imaginary_roots, roots_of(j["imaginary_roots"]))
    assert np.array_equal(r.roots, roots_of(j["roots"]))
    assert r.eigen_counts == j["eigen_counts"]
    assert r.max_real_part == j["max_real_part"]


@pytest.mark.parametrize("coeffs", POLYS)
def test_routh_equals_cli(cli_json, coeffs):
    j = cli_json("routh", "--json", "--", *[repr(float(c)) for c in coeffs])
    r = lash.routh(coeffs)
    check_routh(r, j)
    # numpy input, ints and floats alike
    check_routh(lash.routh(np.array(coeffs, dtype=float)), j)


def test_routh_closed_forms():
    # p^3 + a2 p^2 + a1 p + a0: rows [1, a1], [a2, a0], [a1 - a0/a2], [a0].
    r = lash.routh([1.0, 4.0, 5.0, 2.0])
    assert r.array.tolist() == [[1.0, 5.0], [4.0, 2.0], [5.0 - 2.0 / 4.0, 0.0], [2.0, 0.0]]
    assert r.verdict == "stable" and r.lhp == 3
    assert np.allclose(np.sort(r.roots.real), [-2.0, -1.0, -1.0], atol=1e-6)
    m = lash.routh([1, 3, 3, 3, 2])  # (p^2 + 1)(p + 1)(p + 2)
    assert m.verdict == "marginal" and (m.rhp, m.imag, m.lhp) == (0, 2, 2)
    assert [e["kind"] for e in m.events] == ["zero_row"]
    assert np.allclose(sorted(m.imaginary_roots, key=lambda z: z.imag), [-1j, 1j], atol=1e-12)
    assert list(m.auxiliary_polynomials[0]) == [1.0, 0.0, 1.0] or np.allclose(
        m.auxiliary_polynomials[0] / m.auxiliary_polynomials[0][0], [1, 0, 1])


@pytest.mark.parametrize("bad,msg", [
    ([3.0], r"^coefficients: "),
    ([0.0, 1.0, 2.0], r"^coefficients: "),
    ([1.0, 2.0, 0.0], r"^coefficients: constant coefficient is 0: the polynomial has a root at p = 0"),
    ([1.0, float("nan"), 2.0], r"^coefficient 1: must be finite \(got nan\)$"),
    ([[1.0, 2.0]], r"^coefficients: expected a 1-D array"),
    ("1 2 3", r"^coefficients: expected a 1-D array"),
    ([1.0, "x"], r"^coefficients: expected an array of numbers"),
])
def test_routh_bad_input(bad, msg):
    with pytest.raises(lash.ConfigError, match=msg):
        lash.routh(bad)


STABILITY_CASES = [
    ((scenario_path("paper-experiment"),), {}, []),
    ((scenario_path("paper-simulation"),), {"side": "neg", "variant": "B"}, ["--side", "neg", "--variant", "B"]),
    ((), {"preset": "paper_literal", "gains": "exp"}, ["--preset", "paper_literal", "--gains", "exp"]),
    ((), {"params": {"Gk0": 10.0, "j": 25.0, "KP1": 2.0}}, ["--param", "Gk0=10.0", "--param", "j=25.0", "--param", "KP1=2.0"]),
]


@pytest.mark.parametrize("args,kwargs,cli_args", STABILITY_CASES)
def test_stability_equals_cli(cli_json, args, kwargs, cli_args):
    j = cli_json("stability", *args, "--json", "--limits", "--limit-params", "k3,KP1,Gk0", *cli_args)
    s = lash.stability(*args, limits=["k3", "KP1", "Gk0"], **kwargs)
    assert s.verdict == j["verdict"] and s.max_real_part == j["max_real_part"]
    check_routh(s.polynomial, {k: v for k, v in j["polynomial"].items()})
    assert list(s.det_coefficients) == j["polynomial"]["det_coefficients"]
    assert s.det_max_relative_difference == j["polynomial"]["det_max_relative_difference"]
    check_routh(s.base_loop, j["base_loop"])
    check_routh(s.paper_printed, j["paper_printed"])
    assert s.paper_printed_max_relative_difference == j["paper_printed"]["max_relative_difference_to_corrected"]
    assert s.state_matrix.tolist() == j["error_system"]["state_matrix"]
    assert s.states == j["error_system"]["states"]
    assert s.parameters == j["parameters"]
    assert np.array_equal(s.roots, s.polynomial.roots) and len(s.roots) == 6
    limits = {d["parameter"]: d for d in j["limits"]}
    assert set(s.limits) == set(limits)
    for name, mine in s.limits.items():
        theirs = dict(limits[name])
        theirs["scan"] = tuple(theirs["scan"])
        assert mine == theirs


def test_stability_results():
    s = lash.stability(lash.Scenario.shipped("paper-simulation"))
    assert s.verdict == "stable" and s.stable and s.max_real_part < 0
    assert np.max(s.roots.real) == s.max_real_part
    # det(pI - A) times Js Jm/K is the closed form (docs/model.md §6.2): same roots.
    assert np.allclose(np.sort_complex(np.roots(s.det_coefficients)), np.sort_complex(s.roots), rtol=1e-6, atol=1e-9)
    assert np.allclose(np.sort_complex(np.linalg.eigvals(s.state_matrix)), np.sort_complex(s.roots), rtol=1e-6, atol=1e-9)
    lit = lash.stability(preset="paper_literal")
    assert lit.verdict == "unstable" and lit.parameters["outer_loop_sign"] == 1.0
    assert lash.stability(limits=True).limits.keys() == {"KP1", "KD1", "KP2", "KD2", "k1", "k0", "k2", "k3", "j", "Gk0"}
    assert lash.stability().limits is None
    assert lash.stability(lash.Scenario.shipped("paper-experiment"), preset="physical").parameters["load_torque_scaling"] == "physical"


@pytest.mark.parametrize("kwargs,msg", [
    ({"side": "up"}, r'^side: expected one of "pos", "neg", "positive", "negative" \(got "up"\)$'),
    ({"gains": "x"}, r'^gains: expected one of "sim", "exp"'),
    ({"variant": "C"}, r'^variant: expected one of "A", "B"'),
    ({"preset": "nope"}, r"^preset: expected one of"),
    ({"params": {"KPX": 1.0}}, r"^params: unknown parameter \(known: KP1 KD1"),
    ({"params": {"KP1": "a"}}, r"^params\.KP1: expected a number"),
    ({"params": {"KP1": float("inf")}}, r"^params\.KP1: expected a finite number"),
    ({"params": {"KP1": -1.0}}, r"^controller\.gains\.KP1: "),
    ({"limits": ["nope"]}, r"^limits: unknown parameter"),
])
def test_stability_bad_input(kwargs, msg):
    with pytest.raises(lash.ConfigError, match=msg):
        lash.stability(**kwargs)


def test_stability_map_equals_cli(cli, tmp_path):
    cli("stability", "--map", "Gk0:0.1:100:9:log", "--map", "k2:0.001:2:7", "--out", tmp_path, "--no-png")
    rows = list(csv.DictReader(open(tmp_path / "stability_map.csv")))
    m = lash.stability_map(("Gk0", 0.1, 100, 9, "log"), ("k2", 0.001, 2, 7))
    assert m["stable"].shape == (9, 7) and m["max_real_part"].shape == (9, 7)
    assert m["x_parameter"] == "Gk0" and m["y_parameter"] == "k2"
    assert len(rows) == 63 and m["stable_cells"] == sum(int(r["stable"]) for r in rows)
    for i in range(9):
        for k in range(7):
            row = rows[i * 7 + k]
            assert float(row["p1"]) == pytest.approx(m["x"][i], rel=1e-9) and float(row["p2"]) == pytest.approx(m["y"][k], rel=1e-9)
            assert int(row["stable"]) == int(m["stable"][i, k])
            assert float(row["max_real_part"]) == pytest.approx(m["max_real_part"][i, k], rel=1e-9)
    assert m["x"][0] == pytest.approx(0.1) and m["x"][-1] == pytest.approx(100.0)
    assert np.allclose(np.diff(np.log10(m["x"])), 3.0 / 8.0)
    with pytest.raises(lash.ConfigError, match=r"^y: must be another parameter"):
        lash.stability_map(("k2", 0.1, 1, 3), ("k2", 0.1, 1, 3))
    with pytest.raises(lash.ConfigError, match=r"^x: n must be in \[2, 2000\]"):
        lash.stability_map(("k2", 0.1, 1, 1), ("k3", 0.1, 1, 3))
    with pytest.raises(lash.ConfigError, match=r"^x: expected \(parameter, lo, hi, n\)"):
        lash.stability_map("k2", ("k3", 0.1, 1, 3))
    with pytest.raises(lash.ConfigError, match=r"^x: "):
        lash.stability_map(("k2", -1.0, 1, 3, "log"), ("k3", 0.1, 1, 3))
    assert math.isfinite(m["max_real_part"].max())
