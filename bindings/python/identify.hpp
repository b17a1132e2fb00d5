#pragma once
// The identification types shared by identify.cpp and identify_batch.cpp.
#include <string>

#include "common.hpp"
#include "lash/identify/identification.hpp"
#include "lash/io/log_csv.hpp"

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

#ifdef LASH_PYTHON_HAVE_BATCH_IDENTIFY
/// lash.identify (identify_rigid / identify_two_mass) and lash.validate, when the library has them.
void init_identify_batch(py::module_& m);
#endif

}  // namespace lash::python
