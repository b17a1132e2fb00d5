// lash._lash: the Python module over lash's C++ library (python/lash/__init__.py re-exports it).
// Parts: common.cpp (exceptions, conversions), scenario.cpp (Scenario, simulate), analysis.cpp
// (routh, stability), realtime.cpp (RealtimeCompensator), identify.cpp (logs, identification).
// Guide and API reference: docs/python.md.
#include "common.hpp"
#include "lash/version.hpp"

PYBIND11_MODULE(_lash, m) {
  namespace lp = lash::python;
  m.doc() = "lash: friction and backlash compensation for geared electrical actuators (C++ core). See docs/python.md.";
  m.attr("__version__") = lash::version_string;
  m.attr("version_info") = pybind11::make_tuple(lash::version_major, lash::version_minor, lash::version_patch);
  lp::register_errors(m);
  lp::init_scenario(m);
  lp::init_analysis(m);
  lp::init_realtime(m);
  lp::init_identify(m);
}
