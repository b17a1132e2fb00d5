"""lash.tune against ``lash tune``: the same report (tune.json) and the same tuned scenario
(scenario.toml) for the same options, whatever the thread count; the limits reach the report; bad
options raise ConfigError naming the option; the tuned scenario simulates."""
import json
import math

import pytest

import lash
from conftest import scenario_path

QUICK = dict(samples=2, evaluations=12)
QUICK_CLI = ["--preset", "physical", "--samples", "2", "--evaluations", "12", "--set", "simulation.duration=4", "--no-figures"]


def quick_scenario():
    return lash.Scenario.from_toml(scenario_path("paper-experiment"), preset="physical", overrides={"simulation.duration": 4.0})


@pytest.mark.parametrize("limits,cli_limits", [({}, []), ({"max_overshoot": 5.0, "max_ripple": 1.0}, ["--max-overshoot", "5", "--max-ripple", "1"])])
def test_tune_equals_cli(cli, tmp_path, limits, cli_limits):
    out = tmp_path / "t"
    cli("tune", scenario_path("paper-experiment"), *QUICK_CLI, *cli_limits, "--threads", "2", "--out", out)
    report = lash.tune(quick_scenario(), threads=1, **QUICK, **limits)
    tuned = report.pop("tuned_scenario")
    assert report == json.loads((out / "tune.json").read_text())
    assert tuned.to_toml() == lash.Scenario.from_toml(out / "scenario.toml").to_toml()
    assert tuned.preset == "physical"
    assert tuned.get("controller.gains.KP1") == report["tuned"]["gains"]["KP1"]


def test_tune_report():
    r = lash.tune(quick_scenario(), **QUICK, max_overshoot=20.0)
    assert r["schema"] == "lash.tune/1"
    assert r["options"]["max_overshoot"] == 20.0 and r["options"]["max_ripple"] is None
    assert r["evaluations"] == 12 and len(r["history"]) >= 1
    assert all(a >= b for a, b in zip(r["history"], r["history"][1:]))  # best cost so far: non-increasing
    assert r["tuned"]["cost"] <= min(r["start"]["cost"], r["scenario"]["cost"])
    nominal = r["tuned"]["nominal"]
    assert nominal["overshoot_compensated"] is not None and nominal["ripple_compensated"] >= 0
    res = lash.simulate(r["tuned_scenario"], mode="compensated")
    assert res.status == "completed"
    # the search integrates a continuous-time controller with the adaptive integrator, the scenario with rk4
    assert math.isclose(res.metrics["static_error"], nominal["static_error_compensated"], rel_tol=1e-4)


@pytest.mark.parametrize("kwargs,msg", [
    ({"samples": 0}, "samples: must be in [1, 100000] (got 0)"),
    ({"max_overshoot": 0.0}, "max_overshoot: must be > 0"),
    ({"max_ripple": -1.0}, "max_ripple: must be > 0"),
    ({"seed": -1}, "seed: must be >= 0"),
    ({"uncertainty": 2.0}, "uncertainty: must be in [0, 0.9] (got 2)"),
])
def test_tune_bad_options(kwargs, msg):
    with pytest.raises(lash.ConfigError) as e:
        lash.tune(quick_scenario(), **kwargs)
    assert msg in str(e.value)


def test_tune_refuses_alternatives():
    s = quick_scenario().set("simulation.sample_rate", 1000.0).set("compensation.friction", "integral")
    with pytest.raises(lash.ConfigError, match="compensation"):
        lash.tune(s, **QUICK)
