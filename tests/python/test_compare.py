"""lash.compare against ``lash compare``: the same compare.json document, the same text table and
byte-identical data files for a small definition (two methods, one case, both sensor sets, three
mismatch plants), on one thread against the CLI's default; the options; bad input names the key."""
import filecmp
import json

import pytest

import lash

DEFINITION = """
name = "small"
description = "two methods, one short case"
seed = 7
set = ["simulation.sample_rate=1000", "simulation.duration=2.0"]
sensors = ["ideal", "encoders"]

[[method]]
name = "pure_pd"
set = ["controller.mode=pure_pd"]

[[method]]
name = "paper"
set = ["controller.mode=compensated"]

[[case]]
name = "regulation"
base = "paper-experiment.toml"

[mismatch]
case = "regulation"
sensor = "ideal"
spread = 0.2
samples = 3
"""

FILES = ["compare.csv", "compare.json", "compare.txt", "compare_traces.csv"]


@pytest.fixture
def definition(tmp_path):
    p = tmp_path / "small.toml"
    p.write_text(DEFINITION)
    return p


def test_compare_equals_cli(cli, tmp_path, definition):
    cli("compare", definition, "--out", tmp_path / "cli", "--no-figures")
    r = lash.compare(definition, threads=1, out=tmp_path / "py")
    table = r.pop("table")
    assert r == json.loads((tmp_path / "cli" / "compare.json").read_text())
    assert table == (tmp_path / "cli" / "compare.txt").read_text()
    for f in FILES:
        assert filecmp.cmp(tmp_path / "cli" / f, tmp_path / "py" / f, shallow=False), f


def test_compare_options(tmp_path, definition):
    r = lash.compare(definition)
    assert [m["name"] for m in r["methods"]] == ["pure_pd", "paper"]
    assert len(r["runs"]) == 4  # 1 case x 2 sensor sets x 2 methods
    assert r["mismatch"]["samples"] == 3 and len(r["mismatch"]["methods"]) == 2
    assert all(0 <= m["stable"] <= 3 for m in r["mismatch"]["methods"])
    off = lash.compare(definition, mismatch=0)
    assert not off.get("mismatch")
    assert off["runs"] == r["runs"]  # the runs do not depend on the mismatch samples


@pytest.mark.parametrize("kwargs,key", [({"mismatch": -1}, "mismatch"), ({"spread": 1.5}, "spread"), ({"mismatch_case": "nope"}, "case")])
def test_compare_bad_input(definition, kwargs, key):
    with pytest.raises(lash.ConfigError, match=key):
        lash.compare(definition, **kwargs)


def test_compare_bad_file(tmp_path, definition):
    p = tmp_path / "bad.toml"
    p.write_text(DEFINITION.replace('base = "paper-experiment.toml"', 'base = "missing.toml"'))
    with pytest.raises(lash.ConfigError, match="missing.toml"):
        lash.compare(p)
    with pytest.raises(lash.OutputError):
        lash.compare(definition, out="/proc/lash-cannot-write-here")
