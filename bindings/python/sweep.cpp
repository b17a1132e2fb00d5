// lash.sweep and lash.sweep_table: `lash sweep` from Python (lash/sweep/*.hpp, docs/sweep.md). The same
// resumable SQLite database as the CLI's (a sweep started by one can be continued by the other), filled
// on a thread pool without the GIL. Ctrl-C (KeyboardInterrupt) or an exception raised by the progress
// callback stops the sweep after the chunks in flight: what was computed is stored, and the same call
// continues it.
#include <filesystem>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common.hpp"
#include "lash/io/output.hpp"
#include "lash/sweep/database.hpp"
#include "lash/sweep/definition.hpp"
#include "lash/sweep/runner.hpp"

namespace lash::python {

namespace fs = std::filesystem;

namespace {

py::dict progress_dict(const sweep::Progress& p) {
  py::dict d;
  d["total"] = p.total;
  d["stored"] = p.stored;
  d["this_run"] = p.this_run;
  d["to_do"] = p.to_do;
  d["failed"] = p.failed;
  d["elapsed_s"] = p.elapsed_s;
  d["finished"] = p.finished;
  return d;
}

}  // namespace

void init_sweep(py::module_& m) {
  m.def(
      "sweep",
      [](py::handle definition, py::handle db, unsigned threads, py::handle progress) {
        const sweep::SweepDefinition def = sweep::load_sweep(path_text(definition, "definition"));
        const fs::path path = path_text(db, "db");
        io::prepare_output_dir(path.parent_path().empty() ? fs::path(".") : path.parent_path(), "db");
        sweep::SweepDatabase d = sweep::SweepDatabase::open(path, def);
        sweep::RunOptions ro;
        ro.threads = threads;
        std::shared_ptr<py::error_already_set> raised;
        // Both hooks run on the calling thread (the writer), which holds no GIL during the sweep.
        if (!progress.is_none()) {
          ro.progress = [&progress, &raised](const sweep::Progress& p) {
            py::gil_scoped_acquire gil;
            if (raised) return;
            try {
              progress(progress_dict(p));
            } catch (py::error_already_set& e) {
              raised = std::make_shared<py::error_already_set>(std::move(e));
            }
          };
        }
        ro.stop = [&raised] {
          py::gil_scoped_acquire gil;
          if (!raised && PyErr_CheckSignals() != 0) raised = std::make_shared<py::error_already_set>();
          return static_cast<bool>(raised);
        };
        sweep::Progress p;
        {
          py::gil_scoped_release nogil;
          p = sweep::run_sweep(def, d, ro);
        }
        if (raised) throw *raised;
        py::dict out = progress_dict(p);
        py::dict status;
        for (const auto& [name, n] : d.status_counts()) status[py::str(name)] = n;
        out["status"] = status;
        out["db"] = path.string();
        return out;
      },
      py::arg("definition"), py::arg("db"), py::kw_only(), py::arg("threads") = 0u, py::arg("progress") = py::none(),
      R"doc(Run the samples of a sweep file that the database does not hold yet, as ``lash sweep --db``
(docs/sweep.md).

definition: the sweep file (str or os.PathLike). db: the SQLite database (created with its folder if
needed; one the CLI wrote is continued). threads: worker threads (0: every core; the stored results do
not depend on it). progress: None or a callable taking a dict (total, stored, this_run, to_do, failed,
elapsed_s, finished), called after every commit (about every 0.5 s) and at the end.
Ctrl-C or an exception from progress stops the sweep after the samples in flight, stores them, and
re-raises; the same call continues it.
Returns the final progress dict plus status ({status: count} of every stored sample) and db.
Bad input raises ConfigError naming the key; a database of another sweep, ConfigError.)doc");

  m.def(
      "sweep_table",
      [](py::handle db) {
        const sweep::SweepDatabase d = sweep::SweepDatabase::open_existing(path_text(db, "db"));
        std::ostringstream s;
        {
          py::gil_scoped_release nogil;
          d.export_json(s);
        }
        return to_python(nlohmann::json::parse(s.str()));
      },
      py::arg("db"),
      R"doc(The table of a sweep database, as ``lash sweep --export json``: a dict {"definition": ...,
"samples": [{"idx", "status", "message", "parameters", "baseline", "compensated"}, ...]} by index.)doc");
}

}  // namespace lash::python
