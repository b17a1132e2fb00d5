"""lash: friction and backlash compensation for geared electrical actuators.

The Python interface of lash's C++ library (Merzouki, Cadiou & M'Sirdi 2004): scenarios, the
simulator, the stability analysis, the real-time compensator, the identification and the tuning, with numpy
arrays. The numbers are those of the ``lash`` command-line tool. Guide and reference: docs/python.md.

    >>> import lash
    >>> sc = lash.Scenario.shipped("paper-experiment")
    >>> r = lash.simulate(sc, mode="compensated")
    >>> r.metrics["static_error"]          # rad
"""
from ._lash import (  # noqa: F401  (the public API)
    COLUMNS,
    COLUMN_UNITS,
    DEFAULT_PRESET,
    FAULTS,
    PRESETS,
    Command,
    CompensatorRun,
    CompensatorStatus,
    ConfigError,
    Diagnostics,
    Error,
    Estimate,
    Identification,
    LawSignals,
    Log,
    Measurement,
    OutputError,
    RealtimeCompensator,
    ReferenceSample,
    RouthResult,
    Scenario,
    SimulationResult,
    StabilityResult,
    __version__,
    identify,
    parse_log,
    read_log,
    refine_output_error,
    routh,
    shipped_scenarios,
    simulate,
    stability,
    stability_map,
    tune,
    validate,
    version_info,
)

__all__ = [
    "COLUMNS", "COLUMN_UNITS", "DEFAULT_PRESET", "FAULTS", "PRESETS",
    "Command", "CompensatorRun", "CompensatorStatus", "ConfigError", "Diagnostics", "Error", "Estimate",
    "Identification", "LawSignals", "Log", "Measurement", "OutputError", "RealtimeCompensator",
    "ReferenceSample", "RouthResult", "Scenario", "SimulationResult", "StabilityResult",
    "identify", "parse_log", "read_log", "refine_output_error", "routh", "shipped_scenarios", "simulate",
    "stability", "stability_map", "tune", "validate", "version_info",
]
