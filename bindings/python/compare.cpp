// lash.compare: `lash compare` from Python (lash/compare/*.hpp, docs/compensators.md, "Comparing
// methods"). The result is the CLI's compare.json document (lash/compare/report.hpp) plus its text
// table; with `out` the CLI's data files are written too (atomically). The runs go without the GIL.
#include <filesystem>
#include <optional>

#include "common.hpp"
#include "lash/compare/definition.hpp"
#include "lash/compare/report.hpp"
#include "lash/compare/run.hpp"
#include "lash/compare/score.hpp"
#include "lash/io/output.hpp"

namespace lash::python {

namespace fs = std::filesystem;

void init_compare(py::module_& m) {
  m.def(
      "compare",
      [](py::handle definition, unsigned threads, std::optional<long long> mismatch, std::optional<double> spread,
         std::optional<std::string> mismatch_case, py::handle out) {
        const auto dir = io::scenario_dir();
        fs::path path;
        if (definition.is_none()) {
          if (!dir) config_error("definition", "no comparison file given and the shipped scenarios folder was not found", "set LASH_DATA_DIR");
          path = *dir / "compare" / "default.toml";
        } else {
          path = path_text(definition, "definition");
        }
        compare::CompareDefinition def = compare::load_compare(path, dir ? *dir : path.parent_path());
        if (mismatch) {
          if (*mismatch < 0 || *mismatch > 100000) config_error("mismatch", "must be in [0, 100000]", "got " + std::to_string(*mismatch));
          def.mismatch.samples = static_cast<std::uint64_t>(*mismatch);
        }
        if (spread) def.mismatch.spread = *spread;
        if (mismatch_case) def.mismatch.case_name = *mismatch_case;
        def.check_mismatch("mismatch");
        std::optional<fs::path> out_dir;
        if (!out.is_none()) {
          out_dir = path_text(out, "out");
          io::prepare_output_dir(*out_dir, "out");
        }
        compare::CompareOptions ro;
        ro.threads = threads;
        compare::CompareResult res;
        compare::Scores sc;
        {
          py::gil_scoped_release nogil;
          res = compare::run_compare(def, ro);
          sc = compare::score(def, res);
          if (out_dir) compare::write_compare_outputs(*out_dir, def, res, sc);
        }
        py::dict d = to_python(compare::compare_json(def, res, sc)).cast<py::dict>();
        d["table"] = compare::compare_table(def, res, sc);
        return d;
      },
      py::arg("definition") = py::none(), py::kw_only(), py::arg("threads") = 0u, py::arg("mismatch") = py::none(),
      py::arg("spread") = py::none(), py::arg("mismatch_case") = py::none(), py::arg("out") = py::none(),
      R"doc(Compensation methods side by side on a benchmark matrix, as ``lash compare`` (docs/compensators.md).

definition: the comparison file (str or os.PathLike; default: the shipped scenarios/compare/default.toml).
threads: worker threads (0: every core; the result does not depend on it). mismatch, spread,
mismatch_case: the CLI's --mismatch (plants per method, 0 = off), --spread and --mismatch-case.
out: a folder for the CLI's data files (compare.csv, compare.json, compare.txt, compare_traces.csv;
no figures), written atomically; None writes nothing.
Returns the compare.json document as a dict (runs, scores, ranking, mismatch) with one more key, table:
the text table the CLI prints. Bad input raises ConfigError naming the key; an unwritable out, OutputError.)doc");
}

}  // namespace lash::python
