"""Identification from Python: lash.read_log / parse_log / Log, lash.Identification and its outputs,
lash.refine_output_error.

Checks: a CSV written by `lash simulate` is read as a lash trajectory with the encoder readings as
positions (values equal to the file's columns), explicit column mappings and scales, and every kind
of bad log gives lash.ConfigError naming line/column; an Identification round-trips through its
identification.json dict, gives the Tustin friction and dead-zone curves of its parameters, a
scenario with the identified plant, Modelica / MuJoCo text holding its numbers, and writes its
output folder; the output-error refinement recovers a two-mass actuator unlike the paper's
(N0 = 30, the actuator of tests/support/output_error_case.hpp) from a start 12-15 % off to within
3 % (Jm, K, dead zone, Js, a0) from a 6 s closed-loop log, calls on_iteration with a falling cost,
and stops with the callback's exception.
"""
import json
import math

import numpy as np
import pytest

import lash
from conftest import scenario_path

TRUTH = dict(N0=30.0, Jm=2e-4, fm=1e-3, K=5.0, h=0.05, Js=0.5, a0=2.0, a1=3.0, a2=1.5, v_s=0.05)


def loop_scenario(duration):
    """The closed loop of tests/support/output_error_case.hpp (sampled PD cascade, observers off)."""
    t = TRUTH
    sc = lash.Scenario(preset="physical")
    sc.update({
        "name": "output-error-case",
        "plant": {"N0": t["N0"], "Jm": t["Jm"], "fm": t["fm"], "K": t["K"], "Js": t["Js"],
                  "backlash": {"model": "deadzone", "deadzone_halfwidth": "j0", "j0": t["h"]},
                  "friction": {"model": "tustin_level", "a0": t["a0"], "a1": t["a1"], "a2": t["a2"], "v_s": t["v_s"]}},
        "controller": {"mode": "observers_off", "gains": {"KP1": 1.0, "KD1": 0.04, "KP2": 20.0, "KD2": 0.2, "k1": 0.0}},
        "reference": {"kind": "sine", "amplitude": 0.3, "frequency": 1.0},
        "simulation": {"duration": duration, "sample_rate": 1000.0, "dt": 2.5e-4, "decimation": 4, "integrator": "rk4"},
        "sensors": {"motor": {"counts_per_rev": 4096.0}, "load": {"counts_per_rev": 262144.0},
                    "motor_filter_bandwidth": 500.0, "load_filter_bandwidth": 300.0},
    })
    return sc


def start(scale):
    t = TRUTH
    rel = dict(Jm=0.25, fm=-0.30, K=-0.25, deadzone_halfwidth=0.30, Js=-0.20, a0=0.30, a2=-0.25, a1=0.20, v_s=-0.20)
    units = dict(Jm="kg m^2", fm="N m s/rad", K="N m/rad", deadzone_halfwidth="rad", j0="rad", encoder_offset="rad",
                 Js="kg m^2", a0="N m", a2="N m s/rad", a1="N m", v_s="rad/s")
    true = dict(Jm=t["Jm"], fm=t["fm"], K=t["K"], deadzone_halfwidth=t["h"], Js=t["Js"], a0=t["a0"], a2=t["a2"],
                a1=t["a1"], v_s=t["v_s"])
    params = {}
    for name in ("Jm", "fm", "K", "deadzone_halfwidth", "j0", "encoder_offset", "Js", "a0", "a2", "a1", "v_s"):
        if name == "j0":
            v = params["deadzone_halfwidth"]["value"] / 4.0
        elif name == "encoder_offset":
            v = 0.0
        else:
            v = true[name] * (1.0 + scale * rel[name])
        params[name] = {"value": v, "std": 0.1 * abs(v), "unit": units[name]}
    return lash.Identification({"model": "two-mass", "gear_ratio": t["N0"], "parameters": params})


def test_read_log_of_a_cli_csv(cli, tmp_path):
    cli("simulate", scenario_path("paper-experiment-encoders"), "--out", tmp_path, "--set", "simulation.duration=2.0")
    path = tmp_path / "paper-experiment-encoders" / "compensated.csv"
    log = lash.read_log(path)
    assert log.layout == "lash trajectory (encoder readings)"
    data = np.genfromtxt(path, delimiter=",", names=True)
    n = len(log)
    assert n in (len(data), len(data) - 1) and log.dropped_rows == len(data) - n
    assert np.array_equal(log.t, data["t"][:n]) and np.array_equal(log.motor_position, data["theta_e_meas"][:n])
    assert np.array_equal(log.load_position, data["theta_s_meas"][:n]) and np.array_equal(log.torque, data["U"][:n])
    assert np.array_equal(log.reference, data["theta_sd"][:n])
    assert log.has_load and log.sample_period == pytest.approx(1e-3, rel=1e-9) and log.source == str(path)
    assert {c["signal"] for c in log.columns} >= {"time", "motor_position", "load_position", "torque"}
    # Explicit mapping (dict or text) and scales: milliseconds and a torque constant.
    ms = tmp_path / "ms.csv"
    with open(ms, "w") as f:
        f.write("# a bench log\ntime_ms;enc;amps\n")
        for i in range(200):
            f.write("%d;%r;%r\n" % (i, 0.01 * math.sin(i / 20.0), 0.5 + 0.1 * i))
    a = lash.read_log(ms, {"time": "time_ms", "motor_position": 2, "current": "amps"}, {"time": 0.001, "current": 0.2})
    b = lash.read_log(ms, "time=time_ms,motor_position=enc,current=amps", {"time": 0.001, "current": 0.2})
    assert np.array_equal(a.t, b.t) and np.array_equal(a.torque, b.torque)
    assert a.t[1] == 0.001 and a.torque[3] == pytest.approx(0.2 * 0.8, rel=1e-15)
    assert a.load_position is None and not a.has_load and a.layout == "columns"
    p = lash.parse_log(open(ms).read(), "bench", columns="time=1,motor_position=2,torque=3")
    assert p.source == "bench" and len(p) == 200


@pytest.mark.parametrize("text,kwargs,msg", [
    ("t,x\n1,2\n", {}, r"^bad\.csv:1: no --columns mapping, and the header is neither a lash trajectory"),
    ("time,motor_position,torque\n" + "".join("%d,%d,1\n" % (i, i) for i in range(150)) + "150,abc,1\n", {},
     r'^bad\.csv:152: column "motor_position" \(motor_position\): not a number \(got "abc"\)$'),
    ("time,motor_position,torque\n" + "".join("%d,%d,1\n" % (i, i) for i in range(50)), {},
     r"^bad\.csv: too few samples: 50 data rows, at least 100 needed"),
    ("time,motor_position,torque\n" + "".join("%d,%d,1\n" % (i, i) for i in range(150)),
     {"columns": {"time": "nope", "motor_position": "motor_position", "torque": "torque"}},
     r'^bad\.csv:1: mapped column "nope" \(time=nope\) is not in the header'),
    ("time,motor_position,torque\n" + "".join("%d,1,1\n" % i for i in range(150)), {},
     r'^bad\.csv: column "motor_position" \(motor_position\): no motion'),
])
def test_bad_logs(text, kwargs, msg):
    with pytest.raises(lash.ConfigError, match=msg):
        lash.parse_log(text, "bad.csv", **kwargs)


def test_bad_log_arguments():
    with pytest.raises(lash.ConfigError, match=r'^scales: unknown signal "nope" \(known: time, motor_position'):
        lash.parse_log("time,motor_position,torque\n", scales={"nope": 2.0})
    with pytest.raises(lash.ConfigError, match=r"^scales\.torque: expected a number"):
        lash.parse_log("time,motor_position,torque\n", scales={"torque": "x"})
    with pytest.raises(lash.ConfigError, match=r'^columns: expected signal=COL \(got "time"\)$'):
        lash.parse_log("time,motor_position,torque\n", columns="time")
    with pytest.raises(lash.ConfigError, match=r"^/nonexistent\.csv: cannot read log file"):
        lash.read_log("/nonexistent.csv")
    with pytest.raises(lash.ConfigError, match=r"^motor_position: must have as many samples"):
        lash.Log(t=[0.0, 1.0], motor_position=[0.0], torque=[0.0, 1.0])


def test_identification_dict_outputs_and_curves(tmp_path):
    s = start(0.0)
    assert s.model == "two-mass" and s.gear_ratio == 30.0 and s["K"].value == 5.0 and "Js" in s
    d = s.to_dict(source="x.csv")
    assert d["schema"] == "lash.identify/1" and d["source"] == "x.csv"
    assert d["parameters"]["Jm"]["value"] == 2e-4 and d["parameters"]["Jm"]["unit"] == "kg m^2"
    assert lash.Identification(d).to_dict(source="x.csv") == d
    assert s.values()["v_s"] == TRUTH["v_s"]
    # Tustin friction F = [a0 + (a1 - a0) exp(-|v|/v_s)] sgn(v) + a2 v and the dead zone C = K DZ(x; h).
    v = np.array([-1.0, -0.05, 0.01, 0.2, 2.0])
    t = TRUTH
    F = (t["a0"] + (t["a1"] - t["a0"]) * np.exp(-np.abs(v) / t["v_s"])) * np.sign(v) + t["a2"] * v
    assert np.allclose(s.friction_curve(v), F, rtol=1e-12, atol=0)
    x = np.array([-0.2, -0.05, 0.0, 0.03, 0.07])
    C = t["K"] * np.where(np.abs(x) > t["h"], x - np.sign(x) * t["h"], 0.0)
    assert np.allclose(s.transmission_curve(x), C, rtol=1e-12, atol=1e-15)
    plant = s.plant()
    assert plant["Js"] == 0.5 and plant["N0"] == 30.0 and plant["load_torque_scaling"] == "physical"
    assert plant["backlash"]["model"] == "deadzone"
    sc = s.scenario(base=loop_scenario(2.0))
    assert sc.get("plant.Js") == 0.5 and sc.get("plant.K") == 5.0 and sc.get("controller.gains.KP2") == 20.0
    assert lash.simulate(sc).ok
    mo, mj = s.modelica(), s.mujoco()
    assert "Modelica.Mechanics.Rotational" in mo and "J = 0.0002" in mo.replace("J=", "J = ")
    assert "<mujoco" in mj and "armature" in mj
    files = s.write(tmp_path / "id", source="x.csv", base=loop_scenario(2.0))
    names = {p.name for p in files}
    assert {"identification.json", "scenario.toml", "model.mo", "mujoco.xml"} <= names
    assert json.load(open(tmp_path / "id" / "identification.json")) == d
    assert lash.Scenario.from_toml(tmp_path / "id" / "scenario.toml").get("plant.Js") == 0.5
    with pytest.raises(lash.OutputError):
        s.write("/proc/lash-cannot-write-here")
    rigid = lash.Identification({"model": "rigid", "parameters": {"J": 1.0, "a0": 0.1, "a2": 0.01, "offset": 0.0}})
    with pytest.raises(lash.ConfigError, match=r"^identification: "):
        rigid.scenario()
    with pytest.raises(lash.ConfigError, match=r'^model: expected one of "rigid", "two-mass"'):
        lash.Identification({"model": "x", "parameters": {}})
    with pytest.raises(lash.ConfigError, match=r"^parameters\.J\.valu: unknown key"):
        lash.Identification({"model": "rigid", "parameters": {"J": {"valu": 1.0}}})
    with pytest.raises(KeyError):
        s["nope"]


def test_refine_output_error_recovers_the_actuator():
    loop = loop_scenario(6.0)
    # The log: the loop's controller (controller.mode = observers_off) is simulate()'s baseline run.
    run = lash.simulate(loop, mode="baseline")
    assert run.ok and run.controller_mode == "observers_off"
    log = lash.Log.from_result(run)
    assert len(log) == 6001 and log.layout == "lash trajectory (encoder readings)"
    history = []
    s0 = start(0.5)
    out = lash.refine_output_error(log, loop, s0, on_iteration=history.append, threads=2)
    assert out.fit["method"].startswith("output error") and out.fit["samples"] == len(log)
    truth = dict(Jm=TRUTH["Jm"], K=TRUTH["K"], deadzone_halfwidth=TRUTH["h"], Js=TRUTH["Js"], a0=TRUTH["a0"])
    for name, v in truth.items():
        assert abs(s0[name].value / v - 1.0) > 0.09, name  # the start is off ...
        assert abs(out[name].value / v - 1.0) < 0.03, (name, out[name].value, v)  # ... the result is not
        assert out[name].std > 0 and out[name].identifiable
    assert abs(out["a2"].value / TRUTH["a2"] - 1.0) < 0.10
    assert out["j0"].value == pytest.approx(out["deadzone_halfwidth"].value / 4.0, rel=1e-15)
    assert history and history[0]["iteration"] == 0
    assert history[-1]["cost"] < history[0]["cost"] and set(history[0]["values"]) >= {"Jm", "K", "Js"}
    assert out.fit["relative_error_percent"] < history[0]["torque_error_percent"]

    class Stop(Exception):
        pass

    def stop(it):
        if it["iteration"] >= 1:
            raise Stop("enough")

    with pytest.raises(Stop, match="enough"):
        lash.refine_output_error(log, loop, s0, on_iteration=stop, max_iterations=3)
    with pytest.raises(lash.ConfigError, match=r"max_iterations must be >= 0"):
        lash.refine_output_error(log, loop, s0, max_iterations=-1)
    with pytest.raises(lash.ConfigError):
        lash.refine_output_error(log, loop, {"model": "rigid", "parameters": {"J": 1.0}})


def test_identify_and_validate_equal_the_cli(cli, tmp_path):
    loop = loop_scenario(6.0)
    toml = tmp_path / "loop.toml"
    toml.write_text(loop.to_toml())
    other = tmp_path / "other.toml"
    other.write_text(loop.copy().set("reference.amplitude", 0.2).set("reference.frequency", 0.7).set("name", "other").to_toml())
    cli("simulate", toml, "--out", tmp_path / "sim")
    cli("simulate", other, "--out", tmp_path / "sim")
    est = tmp_path / "sim" / "output-error-case" / "baseline.csv"
    val = tmp_path / "sim" / "other" / "baseline.csv"
    _, out, _ = cli("identify", est, "--out", tmp_path / "id", "--model", "two-mass", "--gear-ratio", 30, "--json",
                    "--no-figures", "--refine", "output-error", "--loop", toml, "--validate", val,
                    "--validate-loop", other)
    expected = json.loads(out)
    loop_file = lash.Scenario.from_toml(toml)
    other_file = lash.Scenario.from_toml(other)
    got = lash.identify(str(est), "two-mass", gear_ratio=30, refine="output-error", loop=loop_file, validate=str(val),
                        validate_loop=other_file)
    assert got.to_dict(source=str(est)) == expected
    assert got.validation["position_method"].startswith("closed loop") and got.validation["source"] == str(val)
    # Without --validate-loop: the open-loop position comparison, as the CLI.
    _, out2, _ = cli("identify", est, "--out", tmp_path / "id2", "--model", "two-mass", "--gear-ratio", 30, "--json",
                     "--no-figures", "--validate", val)
    ls_val = lash.identify(str(est), "two-mass", gear_ratio=30, validate=str(val))
    assert ls_val.to_dict(source=str(est)) == json.loads(out2)
    assert ls_val.validation["position_method"].startswith("open loop")
    # The least squares alone, then validate() separately: the same validation as identify(validate=).
    ls = lash.identify(lash.read_log(est), "two-mass", gear_ratio=30)
    assert ls.fit["method"] != got.fit["method"]
    for name in ("Jm", "K", "deadzone_halfwidth", "Js", "a0"):
        ref = dict(Jm=TRUTH["Jm"], K=TRUTH["K"], deadzone_halfwidth=TRUTH["h"], Js=TRUTH["Js"], a0=TRUTH["a0"])[name]
        assert abs(ls[name].value / ref - 1.0) < 0.10, (name, ls[name].value)
        assert abs(got[name].value / ref - 1.0) < 0.03, (name, got[name].value)
    v = lash.validate(got, str(val), loop=other_file)
    assert v == got.validation
    assert lash.validate(got, str(val))["position_method"].startswith("open loop")


def test_identify_rigid_noise_free():
    # J q'' + a2 q' + a0 sign(q') = tau, a multisine torque, integrated at 0.1 ms, logged at 1 kHz.
    J, a0, a2 = 0.02, 0.3, 0.05
    dt, sub = 1e-4, 10
    n = 8000
    t = np.arange(n * sub) * dt
    tau = 1.2 * np.sin(2 * np.pi * 0.7 * t) + 0.8 * np.sin(2 * np.pi * 2.3 * t + 1.0) + 0.4 * np.sin(2 * np.pi * 5.1 * t)
    q = np.zeros_like(t)
    v = 0.0
    for k in range(1, len(t)):
        acc = (tau[k - 1] - a2 * v - a0 * np.sign(v)) / J
        v += dt * acc
        q[k] = q[k - 1] + dt * v
    log = lash.Log(t=t[::sub], motor_position=q[::sub], torque=tau[::sub], source="rigid")
    id_ = lash.identify(log, "rigid", torque_sampling="instant")
    assert id_.model == "rigid" and id_.units == "rotary"
    for name, ref in (("J", J), ("a0", a0), ("a2", a2)):
        assert abs(id_[name].value / ref - 1.0) < 0.03, (name, id_[name].value)
    assert id_.preprocessing["decimation"] >= 1 and id_.preprocessing["cutoff_hz"] > 0


@pytest.mark.parametrize("kwargs,msg", [
    ({"model": "two-mass"}, r"^gear_ratio: the two-mass model needs the reduction ratio N0 > 0 \(got None\)$"),
    ({"model": "rigid", "gear_ratio": 3.0}, r"^gear_ratio: only the two-mass model has a gear"),
    ({"model": "x"}, r'^model: expected one of "rigid", "two-mass"'),
    ({"model": "two-mass", "gear_ratio": 30.0, "refine": "output-error"}, r"^refine: needs loop="),
    ({"model": "rigid", "refine": "output-error", "loop": lash.Scenario()}, r'^refine: available for model "two-mass"'),
    ({"model": "rigid", "refine": "gradient"}, r'^refine: expected one of "output-error"'),
    ({"model": "rigid", "torque_sampling": "x"}, r'^torque_sampling: expected one of "hold", "instant"'),
    ({"model": "rigid", "loop_run": "baseline"}, r"^loop_run: needs loop="),
    ({"model": "rigid", "validate_loop": lash.Scenario()}, r"^validate_loop: needs validate="),
    ({"model": "two-mass", "gear_ratio": 30.0, "validate": lash.Log(t=[0.0], motor_position=[0.0], torque=[0.0]),
      "loop": lash.Scenario(), "loop_run": "nope"}, r"^loop_run: no such run"),
])
def test_identify_bad_options(kwargs, msg):
    log = lash.Log(t=np.arange(200) * 1e-3, motor_position=np.sin(np.arange(200) * 0.05), torque=np.ones(200),
                   load_position=np.sin(np.arange(200) * 0.05) / 30.0, source="x.csv")
    model = kwargs.pop("model")
    with pytest.raises(lash.ConfigError, match=msg):
        lash.identify(log, model, **kwargs)


def test_identify_bad_log_names_the_log():
    log = lash.Log(t=np.arange(200) * 1e-3, motor_position=np.zeros(200), torque=np.ones(200), source="still.csv")
    with pytest.raises(lash.ConfigError, match=r"^still\.csv: ") as e:
        lash.identify(log, "rigid")
    assert e.value.key == "still.csv"
