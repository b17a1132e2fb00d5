"""lash.RealtimeCompensator: step(), reset(), configure() and the batch run().

Checks:
  - run() over the encoder readings the simulator logged reproduces, bit for bit, the torque the
    simulator's own C++ loop commanded (RealtimeCompensator<double> in lash::sim::simulate) for a
    positions-only bench (quantised, noisy, delayed encoders, torque limit) and, with the measured
    velocities and acceleration passed in, for an ideal-sensor sampled run;
  - run() equals step() called sample by sample from Python (U, status, faults, every diagnostic),
    run() continues from the state (two halves = one run), scalars broadcast;
  - fault handling: a NaN motor reading gives invalid_measurement and holds the last command, a lost
    load reading load_encoder_lost, a NaN reference invalid_reference; saturation at U_max;
  - configure() validates with key paths and changes nothing on error; params round-trip; bumpless
    reset and transfer; a second thread using the object during run() gets RuntimeError.
"""
import threading

import numpy as np
import pytest

import lash


def replay_inputs(result):
    return dict(theta_e=result.theta_e_meas, theta_s=result.theta_s_meas, ref=result.theta_sd,
                dref=result.dtheta_sd, ddref=result.ddtheta_sd)


def test_run_reproduces_the_simulator_positions_only():
    # 2 kHz compensator, 5 plant steps per sample: a row per sample with decimation 5.
    sc = lash.Scenario.shipped("paper-experiment-encoders").set("simulation.decimation", 5)
    sc.set("simulation.duration", 6.0)
    sim = lash.simulate(sc)
    assert sim.ok and len(sim) == 12001
    comp = lash.RealtimeCompensator.from_scenario(sc)
    assert comp.sample_period == 5e-4 and comp.params["U_max"] == 100.0
    out = comp.run(**replay_inputs(sim))
    assert np.array_equal(out.U, sim.U)  # bit for bit, 12001 samples
    assert np.max(np.abs(out.U)) == 100.0 and out.saturated.any()  # the torque limit acted
    assert out.status_counts().keys() <= {"ok", "saturated"}
    # The baseline run too (observers off).
    b = lash.simulate(sc, mode="baseline")
    ob = lash.RealtimeCompensator.from_scenario(sc, mode="baseline").run(**replay_inputs(b))
    assert np.array_equal(ob.U, b.U)
    assert not np.array_equal(ob.U, out.U)


def test_run_reproduces_the_simulator_ideal_sensors():
    sc = lash.Scenario.shipped("paper-simulation-sampled").set("simulation.duration", 6.0)
    per_sample = round(sc.sample_period / sc.get("simulation.dt"))
    sc.set("simulation.decimation", per_sample)
    sim = lash.simulate(sc)
    comp = lash.RealtimeCompensator.from_scenario(sc)
    assert comp.params["velocity"] == "measured"
    out = comp.run(sim.theta_e, sim.theta_s, sim.theta_sd, sim.dtheta_sd, sim.ddtheta_sd,
                   dtheta_e=sim.dtheta_e, dtheta_s=sim.dtheta_s, ddtheta_s=sim.ddtheta_s)
    assert np.array_equal(out.U, sim.U)
    # Without the measured velocities the compensator estimates them: different commands.
    est = lash.RealtimeCompensator.from_scenario(sc).run(sim.theta_e, sim.theta_s, sim.theta_sd, sim.dtheta_sd, sim.ddtheta_sd)
    assert not np.array_equal(est.U, sim.U)


def experiment_trace(n=3000):
    sc = lash.Scenario.shipped("paper-experiment-encoders").set("simulation.decimation", 5)
    sc.set("simulation.duration", (n - 1) * 5e-4)
    return sc, lash.simulate(sc)


def test_run_equals_step_by_step():
    sc, sim = experiment_trace()
    a = lash.RealtimeCompensator.from_scenario(sc)
    b = lash.RealtimeCompensator.from_scenario(sc)
    out = a.run(**replay_inputs(sim), diagnostics=True)
    assert len(out) == len(sim)
    for i in range(len(sim)):
        m = lash.Measurement(theta_e=sim.theta_e_meas[i], theta_s=sim.theta_s_meas[i])
        r = lash.ReferenceSample(sim.theta_sd[i], sim.dtheta_sd[i], sim.ddtheta_sd[i])
        c = b.step(m, r)
        assert c.U == out.U[i] and int(c.status) == out.status[i] and c.saturated == out.saturated[i]
        assert c.diag.faults == out.faults[i]
        for name, arr in out.law.items():
            assert getattr(c.diag.law, name) == arr[i] or (np.isnan(arr[i]) and np.isnan(getattr(c.diag.law, name))), name
        for name, arr in out.diag.items():
            assert getattr(c.diag, name) == arr[i], name
    assert np.array_equal(a.state, b.state) and a.last_command == b.last_command
    assert np.all(np.diff(out.diag["sample"].astype(np.int64)) == 1)  # samples since the (implicit) reset
    assert all(np.all(np.isfinite(a)) for a in out.law.values())
    assert set(out.law) == {"U", "F_hat", "w_hat", "mu_hat", "j0_hat", "c_hat", "z", "z_d", "z_f", "dz_f", "ddz_f", "e_z",
                            "e_s", "de_s", "dde_s", "ddtheta_s", "theta_ed", "dtheta_ed", "theta_eref", "dtheta_eref"}


def test_run_continues_and_broadcasts():
    sc, sim = experiment_trace(2000)
    whole = lash.RealtimeCompensator.from_scenario(sc).run(sim.theta_e_meas, sim.theta_s_meas, 0.0)
    c = lash.RealtimeCompensator.from_scenario(sc)
    first = c.run(sim.theta_e_meas[:700], sim.theta_s_meas[:700], 0.0)
    second = c.run(sim.theta_e_meas[700:], sim.theta_s_meas[700:], np.zeros(1300), 0.0, np.zeros(1300))
    assert np.array_equal(np.concatenate([first.U, second.U]), whole.U)
    # The step reference of the experiment is theta_sd = 0: broadcasting 0 equals the logged arrays.
    assert np.array_equal(whole.U, lash.RealtimeCompensator.from_scenario(sc).run(**replay_inputs(sim)).U)
    # Lists and float32 are converted; an empty run is empty.
    assert len(c.run([], [], 0.0)) == 0
    c2 = lash.RealtimeCompensator.from_scenario(sc)
    assert c2.run(list(sim.theta_e_meas[:5]), sim.theta_s_meas[:5].astype(np.float32)).U.shape == (5,)
    assert out_types(whole)


def out_types(o):
    return (o.U.dtype == np.float64 and o.status.dtype == np.uint8 and o.saturated.dtype == np.bool_
            and o.faults.dtype == np.uint16 and o.law is None and o.diag is None)


def test_faults_and_saturation():
    c = lash.RealtimeCompensator({"sample_period": 1e-3, "U_max": 5.0, "max_hold_samples": 3})
    st = lash.CompensatorStatus
    assert c.configured and not c.initialised
    assert c.reset((0.0, 0.0), 0.0) == st.ok and c.initialised
    x = np.array([0.0, 0.0, np.nan, np.nan, np.nan, np.nan, np.nan, 0.0])
    out = c.run(x, np.zeros(8), 0.5)  # a 0.5 rad step: saturates
    assert out.status[0] == int(st.saturated) and out.U[0] == 5.0
    assert list(out.status[2:7]) == [int(st.invalid_measurement)] * 5
    assert list(out.U[2:5]) == [out.U[1]] * 3  # hold the last command for max_hold_samples ...
    assert list(out.U[5:7]) == [0.0, 0.0]  # ... then zero
    assert out.faults[2] & lash.FAULTS["motor_nonfinite"] and out.faults[5] & lash.FAULTS["hold_expired"]
    lost = c.run([0.0, 0.0], [np.nan, np.nan], 0.0)
    assert list(lost.status) == [int(st.load_encoder_lost)] * 2 and lost.faults[0] & lash.FAULTS["load_nonfinite"]
    bad_ref = c.step((0.0, 0.0), float("nan"))
    assert bad_ref.status == st.invalid_reference and np.isfinite(bad_ref.U)
    flag = c.step(lash.Measurement(theta_e=0.0, theta_s=0.0, theta_e_valid=False), 0.0)
    assert flag.status == st.invalid_measurement and flag.diag.faults & lash.FAULTS["motor_flag"]
    assert st(3) == st.invalid_measurement and lash.CompensatorStatus.ok.name == "ok"


def test_configure_params_and_errors():
    c = lash.RealtimeCompensator()
    p = c.params
    assert p["sample_period"] == 1e-3 and p["velocity"] == "estimated" and p["U_max"] == float("inf")
    assert p["law"]["gains"]["KP1"] == lash.Scenario().get("controller.gains.KP1")
    # round trip (NaN = "the nominal model" in [compensation.*] compares by its text: nan != nan)
    assert repr(lash.RealtimeCompensator(p).params) == repr(p)
    c.configure({"U_max": 3.0, "law": {"gains": {"KP1": 2.0}}})
    assert c.params["U_max"] == 3.0 and c.params["law"]["gains"]["KP1"] == 2.0 and c.params["sample_period"] == 1e-3
    before = c.params
    for params, msg in [
        ({"sample_period": -1.0}, r"^sample_period: must be finite and > 0 \(got -1\)$"),
        ({"law": {"gains": {"KPX": 1.0}}}, r"^law\.gains\.KPX: unknown key \(did you mean law\.gains\.KP1\?\) \(got float 1\)$"),
        ({"law": {"gains": {"KP1": "a"}}}, r'^law\.gains\.KP1: expected a number \(got string "a"\)$'),
        ({"velocity": "tacho"}, r'^velocity: expected one of "estimated", "measured" \(got string "tacho"\)$'),
        ({"max_hold_samples": -1}, r"^max_hold_samples: is out of the integer range \(got integer -1\)$"),
        ({"max_hold_samples": 1.5}, r"^max_hold_samples: expected an integer \(got float 1.5\)$"),
        ({"law": 3}, r"^law: expected a dict \(got integer 3\)$"),
        ({"sample_period": 0.5, "motor_filter": {"bandwidth": 1.0}, "load_filter": {"bandwidth": 1.0}},
         r"^sample_period: too long for the friction observer \(needs lambda / v_s \* Ts <= 1\) \(got 0.5\)$"),
        ({"motor_filter": {"bandwidth": 5000.0}}, r"^motor_filter\.bandwidth: is too high for the sample period"),
        ({"U_max": True}, r"^U_max: expected a number \(got boolean true\)$"),
        ([1, 2], r"^params: expected a dict"),
    ]:
        with pytest.raises(lash.ConfigError, match=msg):
            c.configure(params)
        with pytest.raises(lash.ConfigError, match=msg):
            lash.RealtimeCompensator(params)
        assert repr(c.params) == repr(before) and c.configured
    with pytest.raises(lash.ConfigError, match=r"^sample_period: needed"):
        lash.RealtimeCompensator.from_scenario(lash.Scenario.shipped("paper-experiment"))
    assert lash.RealtimeCompensator.from_scenario(lash.Scenario.shipped("paper-experiment"), sample_period=1e-3).default_profile is False
    with pytest.raises(lash.ConfigError, match=r"^measurement: expected a lash.Measurement or \(theta_e, theta_s\)"):
        c.step(0.0, 0.0)
    with pytest.raises(lash.ConfigError, match=r"^reference: expected"):
        c.step((0.0, 0.0), "x")
    with pytest.raises(lash.ConfigError, match=r"^theta_s: must have as many samples as the first array \(got 2, expected 3\)$"):
        c.run([0.0, 0.0, 0.0], [0.0, 0.0])
    with pytest.raises(lash.ConfigError, match=r"^theta_e: expected a 1-D array \(got shape \(2, 2\)\)$"):
        c.run(np.zeros((2, 2)), np.zeros(2))
    with pytest.raises(lash.ConfigError, match=r"^ref: expected an array of numbers"):
        c.run([0.0], [0.0], ["a"])


def test_reset_is_bumpless():
    sc, sim = experiment_trace(200)
    c = lash.RealtimeCompensator.from_scenario(sc)
    m0 = (sim.theta_e_meas[0], sim.theta_s_meas[0])
    assert c.reset(m0, 0.0) == lash.CompensatorStatus.ok
    first = c.step(m0, 0.0)
    c.reset(m0, 0.0)
    again = c.step(m0, 0.0)
    assert first.U == again.U  # reset restores the start
    # Transfer from a controller commanding 42 N m: the first command is 42 N m.
    assert c.reset(m0, 0.0, U=42.0) == lash.CompensatorStatus.ok
    assert c.step(m0, 0.0).U == pytest.approx(42.0, rel=1e-9)
    assert c.reset((float("nan"), 0.0)) == lash.CompensatorStatus.invalid_measurement
    d = c.copy()
    assert np.array_equal(d.state, c.state)
    d.step(m0, 0.0)
    assert d.state.shape == (5,)


def test_concurrent_use_raises():
    sc, sim = experiment_trace(400)
    c = lash.RealtimeCompensator.from_scenario(sc)
    big_e = np.tile(sim.theta_e_meas, 2000)
    big_s = np.tile(sim.theta_s_meas, 2000)
    errors = []
    started = threading.Event()

    def replay():
        started.set()
        c.run(big_e, big_s, 0.0)

    t = threading.Thread(target=replay)
    t.start()
    started.wait()
    for _ in range(100000):
        try:
            c.step((0.0, 0.0), 0.0)
        except RuntimeError as e:
            errors.append(str(e))
            break
    t.join()
    assert errors and "in use by another thread" in errors[0]
