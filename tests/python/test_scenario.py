"""lash.Scenario: reading, changing and writing scenarios as the CLI does.

Checks: the parameters read from every shipped scenario (with and without overrides) equal the
"parameters" of the run.json that `lash simulate` writes for it; from_string / from_dict / to_toml
round trips give equal scenarios; set() and presets change exactly the keys they name; every kind of
bad input raises lash.ConfigError with the CLI's message (compared with `lash simulate`'s stderr),
naming key and value, and leaves the scenario unchanged; pickling, copies, keys and the schema table.
"""
import copy
import glob
import json
import os
import pickle

import pytest

import lash
from conftest import SCENARIOS, scenario_path

SHIPPED = sorted(os.path.splitext(os.path.basename(p))[0] for p in glob.glob(os.path.join(SCENARIOS, "*.toml")))


def parameters(sc):
    d = sc.to_dict()
    del d["preset"], d["runs"]
    return as_run_json(d)  # comparable: NaN (a coefficient left to the nominal model) as its text


def as_run_json(d):
    """A to_dict() as run.json writes it: JSON has no infinity or NaN, the writer gives its text "inf", "nan"."""
    if isinstance(d, dict):
        return {k: as_run_json(v) for k, v in d.items()}
    if isinstance(d, float) and d in (float("inf"), float("-inf")):
        return "inf" if d > 0 else "-inf"
    if isinstance(d, float) and d != d:  # a coefficient left to the nominal model ([compensation.*])
        return "nan"
    return d


@pytest.mark.parametrize("name", SHIPPED)
def test_parameters_equal_the_cli_run_json(cli, tmp_path, name):
    sc = lash.Scenario.from_toml(scenario_path(name))
    out = tmp_path / "out"
    # --set with an enum, a float and an integer: the same overrides through both interfaces.
    sets = {"simulation.duration": 0.05, "controller.backlash_observer.k3": 2.5, "simulation.decimation": 5}
    cli("simulate", scenario_path(name), "--out", out, "--serial", *[a for k, v in sets.items() for a in ("--set", "%s=%r" % (k, v))])
    run = json.load(open(out / sc.name / "run.json"))
    changed = lash.Scenario.from_toml(scenario_path(name), overrides=sets)
    assert as_run_json(parameters(changed)) == run["parameters"]
    assert changed.preset == run["preset"]
    assert as_run_json(parameters(sc)) != run["parameters"]  # the overrides did change something
    for k, v in sets.items():
        assert changed.get(k) == v


@pytest.mark.parametrize("name", SHIPPED)
def test_round_trips(name):
    sc = lash.Scenario.from_toml(scenario_path(name))
    text = open(scenario_path(name)).read()
    assert lash.Scenario.from_string(text, source=scenario_path(name)) == sc
    assert lash.Scenario.from_dict(sc.to_dict()) == sc
    assert as_run_json(lash.Scenario.from_dict(sc.to_dict()).to_dict()) == as_run_json(sc.to_dict())
    assert parameters(lash.Scenario.from_string(sc.to_toml())) == parameters(sc)
    assert pickle.loads(pickle.dumps(sc)) == sc
    assert lash.Scenario.shipped(name) == sc


def test_defaults_and_presets():
    d = lash.Scenario()
    assert d.name == "scenario" and d.preset == lash.DEFAULT_PRESET == "paper_corrected"
    assert lash.PRESETS == ("paper_literal", "paper_corrected", "physical")
    assert d.get("controller.outer_loop_sign") == -1.0
    lit = lash.Scenario(preset="paper_literal")
    assert lit.get("controller.outer_loop_sign") == 1.0
    assert lit.get("controller.friction_observer.mu_nominal") == "printed"
    phys = lash.Scenario(preset="physical")
    assert phys.get("plant.load_torque_scaling") == "physical"
    # The preset argument wins over the file's preset key, as --preset does.
    sc = lash.Scenario.from_toml(scenario_path("paper-experiment"), preset="paper_literal")
    assert sc.preset == "paper_literal" and sc.get("controller.outer_loop_sign") == 1.0
    # set("preset", ...) re-reads with that preset; the file's explicit keys stay.
    sc.set("preset", "physical")
    assert sc.preset == "physical" and sc.get("plant.load_torque_scaling") == "physical"
    assert sc.get("plant.K") == 2.0


def test_set_changes_exactly_the_key():
    sc = lash.Scenario.shipped("paper-experiment")
    before = sc.to_dict()
    assert sc.set("plant.backlash.j0", 0.25) is sc
    after = sc.to_dict()
    assert after["plant"]["backlash"]["j0"] == 0.25
    # The controller's nominal model follows the plant where the file does not set it (as in a file).
    assert after["controller"]["model"]["j0"] == 0.25
    after["plant"]["backlash"]["j0"] = after["controller"]["model"]["j0"] = before["plant"]["backlash"]["j0"]
    assert as_run_json(after) == as_run_json(before)
    assert sc.set("controller.model.j0", 0.3).get("plant.backlash.j0") == 0.25
    # Chaining, each type, nested dicts, update().
    sc.set("simulation.integrator", "auto").set("simulation.decimation", 4).set("controller.backlash_observer.projection", True)
    sc.set("controller.gains", {"KP1": 2.0, "KD1": 0.02})
    assert (sc.get("simulation.integrator"), sc.get("simulation.decimation"), sc.get("controller.backlash_observer.projection")) == ("auto", 4, True)
    assert sc.get("controller.gains.KP1") == 2.0 and sc.get("controller.gains.KD1") == 0.02
    sc.update({"initial.theta_e": -90.0, "reference": {"offset": 0.1}})
    assert sc.get("initial.theta_e") == -90.0 and sc.get("reference.offset") == 0.1
    assert lash.Scenario().get("initial.theta_e") is None
    # An exact float survives (shortest round-trip text).
    x = 0.1 + 0.2
    assert sc.set("plant.Js", x).get("plant.Js") == x
    # The [controller.model] keys not given follow the plant, as in a file.
    assert sc.set("plant.Jm", 0.002).get("controller.model.Jm") == 0.002
    # runs
    sc.set("runs", ["compensated"])
    assert sc.runs == {"baseline": False, "compensated": True, "baseline_mode": "observers_off"}
    with pytest.raises(lash.ConfigError, match=r"^runs: expected a table \(got array"):
        sc.set("runs.baseline", True)  # runs is now an array, as with --set runs=[...] --set runs.baseline=true
    sc2 = lash.Scenario.shipped("paper-experiment").set("runs", {"baseline": True, "baseline_mode": "pure_pd"})
    assert sc2.runs == {"baseline": True, "compensated": True, "baseline_mode": "pure_pd"}


BAD_SETS = [
    ("plant.backlash.j0", -0.1, "-0.1"),
    ("plant.backlash.jo", 0.2, "0.2"),
    ("plant.Js", "abc", "abc"),
    ("simulation.integrator", "rk5", "rk5"),
    ("controller.KP1", 1.0, "1.0"),
    ("simulation.decimation", 2.5, "2.5"),
    ("simulation.sample_rate", 3000.0, "3000.0"),
    ("plant", 3, "3"),
]


@pytest.mark.parametrize("key,value,cli_value", BAD_SETS)
def test_errors_are_the_cli_messages(cli, tmp_path, key, value, cli_value):
    sc = lash.Scenario.shipped("paper-experiment")
    before = sc.to_dict()
    with pytest.raises(lash.ConfigError) as e:
        sc.set(key, value)
    assert isinstance(e.value, ValueError) and isinstance(e.value, lash.Error)
    assert e.value.exit_status == 2
    rc, out, err = cli("simulate", scenario_path("paper-experiment"), "--out", tmp_path / "o", "--set",
                       "%s=%s" % (key, cli_value), check=False)
    assert rc == 2
    assert err.strip() == "lash: error: " + str(e.value)
    assert e.value.key and str(e.value).startswith(e.value.key + ":")
    assert as_run_json(sc.to_dict()) == as_run_json(before)  # unchanged


def test_error_messages_name_key_and_value():
    sc = lash.Scenario()
    with pytest.raises(lash.ConfigError, match=r"^plant\.backlash\.j0: must be finite and > 0 \(got -0\.1\)$") as e:
        sc.set("plant.backlash.j0", -0.1)
    assert e.value.key == "plant.backlash.j0"
    with pytest.raises(lash.ConfigError, match=r"did you mean plant\.backlash\.j0\?"):
        sc.set("plant.backlash.jo", 0.2)
    with pytest.raises(lash.ConfigError, match=r"^plant\.Js: expected a number \(got string \"abc\"\)$"):
        sc.set("plant.Js", "abc")
    with pytest.raises(lash.ConfigError, match=r"^plant\.Js: expected a value \(got None\)$"):
        sc.set("plant.Js", None)
    with pytest.raises(lash.ConfigError, match=r"^plant\.Js: expected a number, a bool, a string or a list"):
        sc.set("plant.Js", object())
    with pytest.raises(lash.ConfigError, match=r"^preset: expected one of \"paper_literal\", \"paper_corrected\", \"physical\" \(got \"nope\"\)$"):
        lash.Scenario(preset="nope")
    with pytest.raises(lash.ConfigError, match=r"^preset: expected one of .* \(got \"nope\"\)$"):
        lash.Scenario.from_string('preset = "nope"')
    with pytest.raises(lash.ConfigError, match=r"^scenario file: cannot read \(/nonexistent/x\.toml: No such file or directory\)$") as e:
        lash.Scenario.from_toml("/nonexistent/x.toml")
    assert e.value.key == "scenario file"
    with pytest.raises(lash.ConfigError, match=r"^<string>:1:\d+: TOML syntax error"):
        lash.Scenario.from_string("a = [")
    with pytest.raises(lash.ConfigError, match=r"^name: must be non-empty .* \(got \"a/b\"\)$"):
        lash.Scenario.from_dict({"name": "a/b"})
    with pytest.raises(lash.ConfigError, match=r"^scenario: expected a dict \(got list"):
        lash.Scenario.from_dict([1, 2])
    with pytest.raises(lash.ConfigError, match=r"^plant\.K\.x: unknown key"):
        sc.get("plant.K.x")
    with pytest.raises(lash.ConfigError, match=r"^nope: unknown key"):
        sc.get("nope")
    with pytest.raises(lash.ConfigError, match=r"^scenario: no shipped scenario of that name \(known: .*paper-experiment.*\) \(got \"nope\"\)$"):
        lash.Scenario.shipped("nope")
    with pytest.raises(lash.ConfigError, match=r"^path: expected a path"):
        lash.Scenario.from_toml(3)
    # update() is all or nothing.
    before = sc.to_dict()
    with pytest.raises(lash.ConfigError, match=r"^plant\.K: must be finite and > 0"):
        sc.update({"plant.Js": 2.0, "plant.K": -1.0})
    assert as_run_json(sc.to_dict()) == as_run_json(before)


def test_copies_are_independent():
    a = lash.Scenario.shipped("paper-simulation")
    for b in (a.copy(), copy.copy(a), copy.deepcopy(a), pickle.loads(pickle.dumps(a))):
        assert b == a
        b.set("plant.K", 7.0)
        assert b != a and a.get("plant.K") != 7.0
    assert a != "not a scenario"


def test_properties_keys_and_schema():
    enc = lash.Scenario.shipped("paper-experiment-encoders")
    assert enc.sample_period == pytest.approx(5e-4, rel=0, abs=1e-18)
    assert lash.Scenario.shipped("paper-experiment").sample_period is None
    assert enc.source == scenario_path("paper-experiment-encoders")
    assert "realistic bench" in enc.description
    keys = lash.Scenario.keys()
    assert "plant.backlash.j0" in keys and "runs.baseline_mode" in keys and "preset" in keys
    table = {k["key"]: k for k in lash.Scenario.key_table()}
    assert table["plant.backlash.j0"]["unit"] == "rad"
    assert table["simulation.duration"]["default"] == "50" and table["simulation.duration"]["unit"] == "s"
    assert set(table) <= set(keys)
    assert sorted(lash.shipped_scenarios()) == SHIPPED
    assert str(lash.shipped_scenarios()["paper-experiment"]) == scenario_path("paper-experiment")
    # The dict holds every key of the schema.
    d = lash.Scenario().to_dict()
    for k in table:
        cur = d
        for part in k.split("."):
            cur = cur[part]
    assert repr(enc).startswith('lash.Scenario(name="paper-experiment-encoders"')
