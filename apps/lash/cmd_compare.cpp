// lash compare [FILE.toml] --out DIR [--threads N] [--mismatch N [--spread S] [--mismatch-case NAME]]
//              [--no-figures]
//
// Runs every (case, sensor set, method) of a comparison file (docs/compensators.md, "Comparing
// methods"; default: the shipped scenarios/compare/default.toml) on a thread pool, scores the methods
// and writes DIR/compare.csv, compare.json, compare.txt and compare_traces.csv as one set, prints the
// table, then draws DIR/figures (python/lash_compare_figures.py: e_s of every method per case, the
// heat map of the row scores). Every input is validated and DIR checked before anything runs.
// Exit status: 0 done (diverged runs are outcomes); 1 the figure script failed (the data files are
// complete); 2 bad input, or figures requested but python3/matplotlib missing; 3 an output that cannot
// be written; 128 + signal when interrupted (nothing partial left, lash/io/interrupt.hpp).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "commands.hpp"
#include "external_script.hpp"
#include "lash/compare/definition.hpp"
#include "lash/compare/report.hpp"
#include "lash/compare/run.hpp"
#include "lash/compare/score.hpp"
#include "lash/io/output.hpp"

namespace fs = std::filesystem;

namespace {

struct CompareCliOptions {
  std::string file;
  std::string out;
  unsigned threads = 0;
  int mismatch = -1;        ///< -1: as the file says
  double spread = -1.0;     ///< < 0: as the file says
  std::string mismatch_case;
  bool no_figures = false;
};

fs::path definition_path(const CompareCliOptions& o) {
  if (!o.file.empty()) return o.file;
  const auto dir = lash::io::scenario_dir();
  if (!dir) throw lash::cli::UsageError("no comparison file given and the shipped scenarios folder was not found (set LASH_DATA_DIR)");
  return *dir / "compare" / "default.toml";
}

int run_compare_cmd(const CompareCliOptions& o) {
  const fs::path path = definition_path(o);
  const auto dir = lash::io::scenario_dir();
  lash::compare::CompareDefinition def = lash::compare::load_compare(path, dir ? *dir : path.parent_path());
  if (o.mismatch >= 0) def.mismatch.samples = static_cast<std::uint64_t>(o.mismatch);
  if (o.spread >= 0) def.mismatch.spread = o.spread;
  if (!o.mismatch_case.empty()) def.mismatch.case_name = o.mismatch_case;
  def.check_mismatch(o.mismatch >= 0 || o.spread >= 0 || !o.mismatch_case.empty() ? "--mismatch" : "mismatch");

  std::optional<fs::path> script;
  if (!o.no_figures) script = lash::cli::require_figure_script("lash_compare_figures.py");
  lash::io::prepare_output_dir(o.out, "--out");

  const auto t0 = std::chrono::steady_clock::now();
  lash::compare::CompareOptions ro;
  ro.threads = o.threads;
  const lash::compare::CompareResult res = lash::compare::run_compare(def, ro);
  const lash::compare::Scores sc = lash::compare::score(def, res);
  lash::compare::write_compare_outputs(o.out, def, res, sc);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::cout << lash::compare::compare_table(def, res, sc);
  char line[160];
  std::snprintf(line, sizeof line, "\n%zu runs%s in %.1f s; wrote ", res.runs.size(),
                res.mismatch.empty() ? "" : (" + " + std::to_string(def.mismatch.samples * def.methods.size()) + " mismatch samples").c_str(),
                secs);
  std::cout << line << (fs::path(o.out) / "compare.{csv,json,txt}").string() << " and compare_traces.csv\n" << std::flush;
  if (!script) return 0;
  const fs::path figs = fs::path(o.out) / "figures";
  return lash::cli::draw_figures(*script, {"--dir", o.out, "--out", figs.string()}, figs);
}

}  // namespace

lash::cli::Command lash::cli::add_compare(CLI::App& root) {
  auto opts = std::make_shared<CompareCliOptions>();
  CLI::App* sub = root.add_subcommand("compare", "Compare compensation methods on a benchmark matrix (cases x sensors) and rank them");
  sub->add_option("file", opts->file, "comparison file (TOML, docs/compensators.md; default: scenarios/compare/default.toml)");
  sub->add_option("--out,-o", opts->out, "output folder (created if needed)")->required();
  sub->add_option("--threads,-j", opts->threads, "worker threads (default: every core)")->check(CLI::Range(1u, 4096u));
  sub->add_option("--mismatch", opts->mismatch, "parameter-mismatch plants per method (0 = off; default: the file's [mismatch])")
      ->check(CLI::Range(0, 100000));
  sub->add_option("--spread", opts->spread, "relative spread of each mismatched parameter, in (0, 1) (default 0.2)");
  sub->add_option("--mismatch-case", opts->mismatch_case, "the case the mismatch samples run on (default: the first)");
  sub->add_flag("--no-figures", opts->no_figures, "write the data and the table only (no python needed)");
  sub->footer(
      "Writes OUT/compare.csv, compare.json, compare.txt, compare_traces.csv and OUT/figures (unless --no-figures).\n"
      "Exit status: 0 done (diverged runs are reported, not errors), 1 figure script failed, 2 bad input\n"
      "or python3 + matplotlib missing without --no-figures, 3 --out or a file cannot be written,\n"
      "128 + N killed by signal N (SIGINT 130, SIGTERM 143; temporaries removed, nothing partial).");
  return make_command(sub, opts, &run_compare_cmd);
}
