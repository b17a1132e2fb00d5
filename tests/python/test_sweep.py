"""lash.sweep and lash.sweep_table against ``lash sweep``: the same database table for the same sweep
file, on one thread against the CLI's two; a sweep stopped by an exception of the progress callback
keeps what it computed and the same call continues it to the same table; a database of another sweep
and bad input raise ConfigError."""
import pytest

import lash
from conftest import scenario_path

SWEEP = """
name = "small"
base = "{base}"
samples = {samples}
seed = 11
sampling = "latin"

[set]
"simulation.duration" = {duration}

[parameters."plant.K"]
distribution = "relative"
percent = 20

[parameters."plant.friction.a0"]
distribution = "uniform"
min = 6.0
max = 10.0
"""


def sweep_file(tmp_path, samples=6, duration=1.0, name="small.toml"):
    p = tmp_path / name
    p.write_text(SWEEP.format(base=scenario_path("paper-experiment"), samples=samples, duration=duration))
    return p


def test_sweep_equals_cli(cli, tmp_path):
    f = sweep_file(tmp_path)
    cli("sweep", f, "--db", tmp_path / "cli.db", "--threads", "2", "--no-figures")
    r = lash.sweep(f, tmp_path / "py" / "py.db", threads=1)
    assert r["finished"] and r["stored"] == r["total"] == 6 and r["this_run"] == 6
    assert sum(r["status"].values()) == 6
    a = lash.sweep_table(tmp_path / "cli.db")
    b = lash.sweep_table(tmp_path / "py" / "py.db")
    assert a["samples"] == b["samples"]
    assert [s["idx"] for s in b["samples"]] == list(range(6))
    assert all(s["compensated"]["status"] == "completed" for s in b["samples"])
    again = lash.sweep(f, tmp_path / "py" / "py.db")  # nothing left to do
    assert again["this_run"] == 0 and again["finished"]


def test_sweep_stops_and_resumes(tmp_path):
    f = sweep_file(tmp_path, samples=40, duration=4.0)
    calls = []

    def stop_at_first_commit(p):
        calls.append(dict(p))
        raise RuntimeError("stop here")

    db = tmp_path / "s.db"
    with pytest.raises(RuntimeError, match="stop here"):
        lash.sweep(f, db, threads=1, progress=stop_at_first_commit)
    assert len(calls) == 1
    partial = lash.sweep_table(db)["samples"]
    assert 0 < len(partial) < 40
    seen = []
    r = lash.sweep(f, db, threads=2, progress=seen.append)
    assert r["finished"] and r["stored"] == 40 and r["this_run"] == 40 - len(partial)
    assert seen and seen[-1]["finished"]
    full = lash.sweep(sweep_file(tmp_path, samples=40, duration=4.0, name="again.toml"), tmp_path / "full.db")
    assert full["finished"]
    assert lash.sweep_table(db)["samples"] == lash.sweep_table(tmp_path / "full.db")["samples"]


def test_sweep_bad_input(tmp_path):
    f = sweep_file(tmp_path)
    db = tmp_path / "a.db"
    lash.sweep(f, db)
    other = tmp_path / "other.toml"
    other.write_text(f.read_text().replace("seed = 11", "seed = 12"))
    with pytest.raises(lash.ConfigError):
        lash.sweep(other, db)
    bad = tmp_path / "bad.toml"
    bad.write_text(f.read_text().replace('"plant.K"', '"plant.nope"'))
    with pytest.raises(lash.ConfigError, match="plant.nope"):
        lash.sweep(bad, tmp_path / "b.db")
    with pytest.raises(lash.ConfigError, match="db"):
        lash.sweep_table(tmp_path / "missing.db")
