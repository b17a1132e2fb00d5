#pragma once
// The identification types of identify.cpp, shared with the other parts of the module.
#include <optional>
#include <string>

#include "common.hpp"
#include "lash/identify/identification.hpp"
#include "lash/io/log_csv.hpp"
#include "lash/sim/scenario.hpp"

namespace lash::python {

/// lash.Log: the log and, when it was read from CSV, how its columns were found.
struct PyLog {
  io::LogFile file;
  bool from_file = false;
};

/// lash.Identification.
struct PyIdentification {
  identify::Identification id;
};

/// A lash.Log, or a log CSV path read with the default options. ConfigError(key, ...) otherwise.
PyLog log_arg(py::handle v, const std::string& key);
/// A lash.Identification, or a dict in the layout of identification.json.
PyIdentification identification_arg(py::handle v, const std::string& key);

class PyScenario;
/// The run `run` ("baseline" / "compensated") of a scenario as the closed loop of a log, as
/// `lash identify --loop FILE --loop-run RUN` takes it: None = its first enabled run (the baseline when
/// both are). ConfigError(key + "_run", ...) for a run the scenario does not have.
sim::Scenario loop_run_scenario(const PyScenario& s, const std::optional<std::string>& run, const std::string& key);
/// A Validation as a dict.
py::dict validation_dict(const identify::Validation& v);

/// lash.identify (identify_rigid / identify_two_mass) and lash.validate.
void init_identify_batch(py::module_& m);

}  // namespace lash::python
