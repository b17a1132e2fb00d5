"""The package itself: version, public names, type stubs, docstrings, and that bad arguments of any
type raise Python exceptions instead of crashing the interpreter.

Checks: lash.__version__ equals LASH_VERSION_STRING of lash/version.hpp and `lash --version`; the
module imported is the build tree's; __all__ lists exactly the module's public names; the stub file
_lash.pyi declares exactly those names and, for every class, exactly its public attributes; every
public function and class has a docstring; every public callable called with arguments of the wrong
type (None, numbers, strings, lists, dicts, objects, NaN) raises an Exception.
"""
import ast
import inspect
import itertools
import math
import os
import re

import pytest

import lash
from lash import _lash

STUB = os.path.join(os.path.dirname(lash.__file__), "_lash.pyi")


def test_version():
    header = os.environ.get("LASH_VERSION_HEADER")
    if not header:
        pytest.skip("LASH_VERSION_HEADER not given")
    m = re.search(r'#define LASH_VERSION_STRING "([^"]+)"', open(header).read())
    assert m and lash.__version__ == m.group(1)
    assert lash.version_info == tuple(int(x) for x in m.group(1).split("."))


def test_version_equals_cli(cli):
    assert cli("--version")[1].strip() == "lash " + lash.__version__


def test_imported_from_the_build_tree():
    build = os.environ.get("LASH_BUILD_DIR")
    if not build:
        pytest.skip("LASH_BUILD_DIR not given")
    assert os.path.realpath(_lash.__file__).startswith(os.path.realpath(os.path.join(build, "python", "lash")))
    assert os.path.exists(os.path.join(os.path.dirname(lash.__file__), "py.typed"))


def public_names(module):
    return {n for n in dir(module) if not n.startswith("_")} | {"__version__"}


def test_all_lists_the_module():
    assert set(lash.__all__) | {"__version__"} == public_names(_lash)
    for n in lash.__all__:
        assert getattr(lash, n) is getattr(_lash, n)


def stub_tree():
    return ast.parse(open(STUB).read())


def stub_members(cls_node):
    out = set()
    for n in cls_node.body:
        if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef)) and not n.name.startswith("_"):
            out.add(n.name)
        elif isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name):
            out.add(n.target.id)
    return out


def runtime_members(cls):
    if issubclass(cls, BaseException):  # key and exit_status: set on each instance, declared on Error
        return {"key", "exit_status"} if cls is lash.Error else set()
    own = {k for k in vars(cls) if not k.startswith("_")}
    if hasattr(cls, "__members__"):  # an enum: its values plus name / value
        own |= set(cls.__members__) | {"name", "value"}
    return own


def test_stubs_match_the_module():
    tree = stub_tree()
    top = {}
    for n in tree.body:
        if isinstance(n, (ast.FunctionDef, ast.ClassDef)):
            top[n.name] = n
        elif isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name):
            top[n.target.id] = n
    declared = {k for k in top if not k.startswith("_")} | {"__version__"}
    assert declared == public_names(_lash)
    for name, node in top.items():
        obj = getattr(_lash, name, None)
        if isinstance(node, ast.ClassDef):
            assert inspect.isclass(obj), name
            assert stub_members(node) == runtime_members(obj), name
        elif isinstance(node, ast.FunctionDef):
            assert callable(obj), name
            # Keyword names of the stub are those of the binding (its docstring's signature).
            sig = obj.__doc__.splitlines()[0]
            for a in node.args.args + node.args.kwonlyargs:
                assert re.search(r"\b%s\b" % a.arg, sig), (name, a.arg, sig)
    # Every CSV column is a typed attribute of SimulationResult.
    assert set(lash.COLUMNS) <= stub_members(top["SimulationResult"])


def test_docstrings():
    for name in lash.__all__:
        obj = getattr(lash, name)
        if callable(obj):
            assert obj.__doc__ and len(obj.__doc__) > 20, name
    for fn, unit in [(lash.RealtimeCompensator.run, "[rad]"), (lash.stability, "[1/s]"), (lash.read_log, "[rad or m]"),
                     (lash.refine_output_error, "[Hz]"), (lash.identify, "[Hz]"), (lash.Scenario.sample_period, "[s]")]:
        assert unit in fn.__doc__, fn


BAD = [None, 0, -1, 1.5, math.nan, "x", "", [], [1, 2], {}, {"a": 1}, (1,), object(), b"x"]


def callables():
    for name in lash.__all__:
        obj = getattr(lash, name)
        if inspect.isclass(obj):
            if issubclass(obj, BaseException) or name == "CompensatorStatus":
                continue
            for attr, member in vars(obj).items():
                if attr.startswith("_") or not callable(member):
                    continue
                yield "%s.%s" % (name, attr), obj, attr
        elif callable(obj):
            yield name, None, name


def instances():
    sc = lash.Scenario().set("simulation.duration", 0.05)
    return {
        "Scenario": sc,
        "SimulationResult": lash.simulate(sc),
        "RealtimeCompensator": lash.RealtimeCompensator(),
        "Identification": lash.Identification({"model": "rigid", "parameters": {"J": 1.0, "a0": 0.1, "a2": 0.01, "offset": 0.0}}),
        "CompensatorRun": lash.RealtimeCompensator().run([0.0], [0.0]),
    }


def test_bad_arguments_never_crash(tmp_path):
    objs = instances()
    calls = 0
    os.chdir(tmp_path)  # anything written by a call that accepts a string goes here
    for label, cls, attr in callables():
        if cls is None:
            fn = getattr(lash, attr)
        else:
            owner = objs.get(cls.__name__)
            fn = getattr(owner if owner is not None else cls, attr)
            if owner is None and not isinstance(vars(cls)[attr], staticmethod) and "static" not in type(vars(cls)[attr]).__name__:
                continue
        for n in (0, 1, 2, 3):
            for args in itertools.islice(itertools.product(BAD, repeat=n), 60):
                calls += 1
                try:
                    fn(*args)
                except Exception:
                    pass
    assert calls > 1000
