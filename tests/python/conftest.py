"""Shared fixtures of the Python package's tests (run by ctest, tests/python.cmake).

Environment (set by ctest): PYTHONPATH = <build>/python, LASH_CLI = the lash binary, LASH_SOURCE_DIR,
LASH_BUILD_DIR, LASH_VERSION_HEADER. Tests that compare with the CLI are skipped without LASH_CLI.
"""
import json
import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get("LASH_SOURCE_DIR") or os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENARIOS = os.path.join(SOURCE_DIR, "scenarios")


def scenario_path(name):
    return os.path.join(SCENARIOS, name + ".toml")


@pytest.fixture(scope="session")
def cli():
    """Run the lash command-line tool; returns (exit status, stdout, stderr)."""
    exe = os.environ.get("LASH_CLI")
    if not exe or not os.path.exists(exe):
        pytest.skip("LASH_CLI (the lash binary) not given")

    def run(*args, check=True):
        p = subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
        if check and p.returncode != 0:
            raise AssertionError("lash %s -> %d\n%s\n%s" % (" ".join(map(str, args)), p.returncode, p.stdout, p.stderr))
        return p.returncode, p.stdout, p.stderr

    return run


@pytest.fixture(scope="session")
def cli_json(cli):
    def run(*args):
        return json.loads(cli(*args)[1])

    return run
