"""lash.simulate: the same numbers as `lash simulate`.

Checks: for the shipped scenarios (both runs, some with overrides) the metrics equal, bit for bit, the
run's entry of the metrics.json `lash simulate` writes, run.json's run entry and parameters match, and
the CSV written by to_csv is byte-identical to the CLI's; every recorded signal is an array named as
in the CSV, the data table is read-only and stays valid after the result is the only owner; a
diverging run (paper_literal preset) is reported as a result; the GIL is released while simulating.
"""
import json
import math
import sys
import threading
import types

import numpy as np
import pytest

import lash
from conftest import scenario_path

CASES = [
    ("paper-experiment", {}),
    ("paper-simulation", {"simulation.duration": 12.0}),
    ("paper-experiment-encoders", {"simulation.duration": 4.0}),
    ("paper-simulation-sampled", {"simulation.duration": 8.0, "simulation.integrator": "dopri5"}),
    ("paper-experiment", {"simulation.integrator": "auto", "runs.baseline_mode": "pure_pd"}),
]


def cli_sets(overrides):
    return [a for k, v in overrides.items() for a in ("--set", "%s=%s" % (k, v))]


@pytest.mark.parametrize("name,overrides", CASES)
def test_metrics_bit_identical_to_cli(cli, tmp_path, name, overrides):
    out = tmp_path / "out"
    cli("simulate", scenario_path(name), "--out", out, *cli_sets(overrides))
    sc = lash.Scenario.from_toml(scenario_path(name), overrides=overrides)
    metrics = json.load(open(out / "metrics.json"))
    run_json = json.load(open(out / sc.name / "run.json"))
    assert metrics["lash_version"] == lash.__version__
    for run in ("baseline", "compensated"):
        r = lash.simulate(sc, mode=run)
        expected = metrics["scenarios"][sc.name][run]
        assert r.metrics == expected
        # Bit for bit: every float equal as a float and as its shortest text.
        for k, v in expected.items():
            if isinstance(v, float):
                assert repr(r.metrics[k]) == repr(v), k
        assert r.info["run"] == run_json["runs"][run]
        assert r.info["parameters"] == run_json["parameters"]
        for k in ("scenario", "source", "preset", "N0", "integrator", "dt", "sample_rate", "decimation", "duration"):
            assert r.info[k] == run_json[k], k
        assert r.status == expected["status"] and r.steps == expected["steps"] and len(r) == expected["rows"]
        assert r.controller_mode == expected["controller_mode"] and r.run == run
        # The CSV, byte for byte.
        mine = tmp_path / (run + ".csv")
        r.to_csv(mine)
        assert mine.read_bytes() == (out / sc.name / (run + ".csv")).read_bytes()


def test_signals_are_the_csv_columns(tmp_path):
    sc = lash.Scenario.shipped("paper-experiment").set("simulation.duration", 2.0)
    r = lash.simulate(sc)
    assert list(lash.COLUMNS) == r.columns
    assert lash.COLUMNS[:5] == ("t", "theta_sd", "dtheta_sd", "ddtheta_sd", "theta_s")
    assert lash.COLUMN_UNITS["U"] == "N m" and lash.COLUMN_UNITS["theta_s"] == "rad"
    assert r.data.shape == (2001, len(lash.COLUMNS)) and r.data.dtype == np.float64
    assert not r.data.flags.writeable and not r.U.flags.writeable
    for i, name in enumerate(lash.COLUMNS):
        col = getattr(r, name)
        assert col.shape == (2001,)
        assert np.array_equal(col, r.data[:, i]) and np.array_equal(r[name], col)
        assert "[" in type(r).__dict__[name].__doc__  # the docstring states the unit
    assert np.allclose(r.t, np.arange(2001) * 1e-3, rtol=0, atol=1e-12) and r.t[-1] == 2.0
    # The CSV read back equals the arrays to its 10 significant digits; exact at 0 (shortest) digits.
    r.to_csv(tmp_path / "a.csv", significant_digits=0)
    back = np.loadtxt(tmp_path / "a.csv", delimiter=",", skiprows=1)
    assert np.array_equal(back, r.data)
    header = open(tmp_path / "a.csv").readline().strip().split(",")
    assert header == list(lash.COLUMNS)
    with pytest.raises(lash.ConfigError, match=r"^column: unknown column"):
        r["nope"]
    with pytest.raises(AttributeError):
        r.nope
    # The arrays keep the result alive.
    u = lash.simulate(sc).U
    assert u[0] == r.U[0]
    # e_s = theta_s - theta_sd, dtheta = theta_e - N0 theta_s (docs/signals.md).
    assert np.allclose(r.e_s, r.theta_s - r.theta_sd, rtol=0, atol=1e-15)
    assert np.allclose(r.dtheta, r.theta_e - 59.0 * r.theta_s, rtol=0, atol=1e-12)


def test_regulation_result():
    r = lash.simulate("%s" % scenario_path("paper-experiment"))  # a path works too
    b = lash.simulate(lash.Scenario.shipped("paper-experiment"), mode="baseline")
    assert r.ok and r.status == "completed" and r.diverged_state is None and r.diverged_value is None
    assert r.t_end == 20.0 and r.steps == 200000 and r.rhs_evaluations == 4 * r.steps  # RK4
    assert r.metrics["kind"] == "regulation"
    # The paper's claim (README): static error 0.0043 rad compensated vs 0.277 rad before.
    assert r.metrics["static_error"] == pytest.approx(0.0043, abs=5e-4)
    assert b.metrics["static_error"] == pytest.approx(0.277, abs=5e-3)
    assert b.controller_mode == "observers_off"
    assert r.metrics["hysteresis_width"] is None
    assert r.e_s[-1] == r.metrics["final_e_s"] and r.j0_hat[-1] == r.metrics["final_j0_hat"]
    assert np.max(np.abs(r.U)) == r.metrics["max_abs_U"]


def test_diverging_run_is_a_result():
    sc = lash.Scenario.shipped("paper-simulation", preset="paper_literal").set("simulation.duration", 50.0)
    sc.set("simulation.max_position", 2.0)
    r = lash.simulate(sc)
    assert r.status == "diverged" and not r.ok
    assert r.diverged_state in ("theta_s", "theta_e")
    assert r.t_end < 50.0 and len(r) > 0
    assert np.all(np.isfinite(r.data))
    assert r.metrics["status"] == "diverged" and r.metrics["diverged_state"] == r.diverged_state


def test_bad_arguments():
    sc = lash.Scenario()
    with pytest.raises(lash.ConfigError, match=r'^mode: expected one of "compensated", "baseline" \(got "nope"\)$'):
        lash.simulate(sc, mode="nope")
    with pytest.raises(lash.ConfigError, match=r"^scenario: expected a lash.Scenario or the path"):
        lash.simulate(42)
    with pytest.raises(lash.ConfigError, match=r"^scenario file: cannot read"):
        lash.simulate("/nonexistent.toml")
    r = lash.simulate(sc.set("simulation.duration", 0.1))
    with pytest.raises(lash.OutputError) as e:
        r.to_csv("/nonexistent-dir/x.csv")
    assert isinstance(e.value, OSError) and e.value.exit_status == 3
    with pytest.raises(lash.ConfigError, match=r"^significant_digits"):
        r.to_csv("/tmp/x.csv", significant_digits=40)


def test_to_pandas(monkeypatch):
    r = lash.simulate(lash.Scenario().set("simulation.duration", 0.2))
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError, match="needs pandas"):
            r.to_pandas()
        # What to_pandas() hands to pandas.DataFrame, with a stand-in module.
        calls = []
        fake = types.ModuleType("pandas")
        fake.DataFrame = lambda data, columns, copy: calls.append((data, columns, copy)) or "frame"
        monkeypatch.setitem(sys.modules, "pandas", fake)
        assert r.to_pandas() == "frame"
        data, columns, copied = calls[0]
        assert columns == list(lash.COLUMNS) and copied is True and np.array_equal(data, r.data)
        return
    df = r.to_pandas()
    assert list(df.columns) == list(lash.COLUMNS) and len(df) == len(r)
    assert np.array_equal(df["U"].to_numpy(), r.U)


def test_gil_is_released():
    # While one thread simulates, the main thread keeps running Python: if the GIL were held for the
    # whole run, the loop below could not advance until the simulation returned.
    sc = lash.Scenario.shipped("paper-simulation").set("simulation.duration", 50.0)
    done = threading.Event()
    result = {}

    def work():
        result["r"] = lash.simulate(sc)
        done.set()

    t = threading.Thread(target=work)
    t.start()
    spins = 0
    while not done.is_set():
        spins += 1
    t.join()
    assert result["r"].ok
    assert spins > 10000, spins
    # Threads give the same results as serial runs.
    from concurrent.futures import ThreadPoolExecutor
    scs = [lash.Scenario.shipped("paper-experiment").set("controller.backlash_observer.k3", k) for k in (0.5, 1.0, 2.0)]
    with ThreadPoolExecutor(3) as ex:
        par = list(ex.map(lash.simulate, scs))
    for s, p in zip(scs, par):
        assert p.metrics == lash.simulate(s).metrics
        assert math.isfinite(p.metrics["static_error"])
