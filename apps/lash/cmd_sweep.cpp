// lash sweep SWEEP.toml (--out DIR | --db FILE) [--threads N] [--no-figures]
// lash sweep --export csv|json (--out DIR | --db FILE)
//
// Runs the samples of a sweep file (docs/sweep.md) that the database does not hold yet, on a thread
// pool (or over MPI ranks when launched by mpirun and built with MPI), and stores each sample's
// values, status and the metrics of its runs in DIR/sweep.db (or FILE). A sweep killed at any moment
// and run again continues where it stopped. Progress goes to stderr: a bar with rate and ETA on a
// terminal, a line every 10 s otherwise. Then the summary figures (python/lash_sweep_figures.py) go to
// DIR/figures (or FILE's folder/<stem>-figures).
// --export writes the table to stdout (CSV or JSON) and runs nothing.
// Exit status: 0 done (diverged samples are outcomes); 1 the figure script failed; 2 bad input (sweep
// file, a database holding another sweep); 3 the database or stdout cannot be written.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "commands.hpp"
#include "external_script.hpp"
#include "lash/io/output.hpp"
#include "lash/sweep/database.hpp"
#include "lash/sweep/definition.hpp"
#include "lash/sweep/runner.hpp"
#include "sweep_mpi.hpp"

namespace fs = std::filesystem;

namespace {

struct SweepOptions {
  std::string file;
  std::string out;
  std::string db;
  unsigned threads = 0;
  bool no_figures = false;
  std::string export_format;
};

fs::path db_path(const SweepOptions& o) {
  if (!o.out.empty() && !o.db.empty()) throw lash::cli::UsageError("give --out DIR or --db FILE, not both");
  if (o.out.empty() && o.db.empty()) throw lash::cli::UsageError("--out DIR or --db FILE is required");
  return o.db.empty() ? fs::path(o.out) / "sweep.db" : fs::path(o.db);
}

fs::path figures_dir(const SweepOptions& o, const fs::path& db) {
  if (!o.out.empty()) return fs::path(o.out) / "figures";
  return db.parent_path() / (db.stem().string() + "-figures");
}

std::string duration_text(double s) {
  if (!(s >= 0) || s > 1e8) return "?";
  const auto t = static_cast<long long>(s + 0.5);
  char buf[64];
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%lldh%02lldm%02llds", t / 3600, t / 60 % 60, t % 60);
  else if (t >= 60) std::snprintf(buf, sizeof buf, "%lldm%02llds", t / 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%llds", t);
  return buf;
}

/// Progress on stderr: a bar redrawn in place on a terminal, a plain line every 10 s otherwise.
std::function<void(const lash::sweep::Progress&)> progress_printer() {
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  auto last = std::make_shared<double>(-1e9);
  return [tty, last](const lash::sweep::Progress& p) {
    if (!tty && !p.finished && p.elapsed_s - *last < 10.0) return;
    *last = p.elapsed_s;
    const double rate = p.elapsed_s > 0 ? static_cast<double>(p.this_run) / p.elapsed_s : 0.0;
    const double left = static_cast<double>(p.to_do - std::min(p.to_do, p.this_run));
    const double frac = p.total ? static_cast<double>(p.stored) / static_cast<double>(p.total) : 1.0;
    char line[256];
    if (tty) {
      constexpr int width = 30;
      const int fill = static_cast<int>(frac * width);
      std::string bar(static_cast<std::size_t>(fill), '#');
      bar.resize(width, '.');
      std::snprintf(line, sizeof line, "\r[%s] %5.1f %%  %llu/%llu  %.0f samples/s  ETA %s   ", bar.c_str(), 100 * frac,
                    static_cast<unsigned long long>(p.stored), static_cast<unsigned long long>(p.total), rate,
                    rate > 0 ? duration_text(left / rate).c_str() : "?");
      std::cerr << line << (p.finished ? "\n" : "") << std::flush;
    } else {
      std::snprintf(line, sizeof line, "sweep: %llu/%llu samples (%.1f %%), %.0f samples/s, %s %s\n",
                    static_cast<unsigned long long>(p.stored), static_cast<unsigned long long>(p.total), 100 * frac, rate,
                    p.finished ? "done in" : "ETA", p.finished ? duration_text(p.elapsed_s).c_str()
                                                               : (rate > 0 ? duration_text(left / rate).c_str() : "?"));
      std::cerr << line << std::flush;
    }
  };
}

int run_export(const SweepOptions& o) {
  if (o.export_format != "csv" && o.export_format != "json")
    throw lash::cli::UsageError("--export: expected csv or json (got \"" + o.export_format + "\")");
  const lash::sweep::SweepDatabase db = lash::sweep::SweepDatabase::open_existing(db_path(o));
  if (o.export_format == "csv") db.export_csv(std::cout);
  else db.export_json(std::cout);
  std::cout.flush();
  if (!std::cout) throw lash::io::OutputError("stdout", "cannot write", "the export");
  return 0;
}

int run_sweep_cmd(const SweepOptions& o) {
  if (!o.export_format.empty()) return run_export(o);
  if (o.file.empty()) throw lash::cli::UsageError("a sweep file is required (or --export csv|json)");
  const lash::sweep::SweepDefinition def = lash::sweep::load_sweep(o.file);
  const fs::path db = db_path(o);
  const int ranks = lash::cli::mpi_world_size_from_env();
  if (ranks > 1 && !lash::cli::mpi_available())
    throw lash::cli::UsageError("launched by mpirun with " + std::to_string(ranks) +
                                " ranks, but this lash was built without MPI (install libopenmpi-dev and rebuild, or run it without mpirun)");
  const bool root_only = lash::cli::mpi_rank_from_env() == 0;
  std::optional<fs::path> script;
  if (root_only) {
    if (!o.out.empty()) lash::io::prepare_output_dir(o.out, "--out");
    else lash::io::prepare_output_dir(db.parent_path().empty() ? fs::path(".") : db.parent_path(), "--db");
    if (!o.no_figures) script = lash::cli::require_figure_script("lash_sweep_figures.py");
  }

  lash::sweep::RunOptions ro;
  ro.threads = o.threads;
  ro.progress = progress_printer();
  auto open_db = [&] {
    lash::sweep::SweepDatabase d = lash::sweep::SweepDatabase::open(db, def);
    const std::uint64_t n = d.count();
    if (n > 0) std::cerr << "sweep: resuming " << db.string() << ": " << n << " of " << def.samples << " samples stored\n";
    return d;
  };

  if (ranks > 1) {
    if (o.threads == 0) ro.threads = 1;  // one worker per rank unless asked (ranks usually fill the cores)
    const lash::cli::MpiSweepResult r = lash::cli::run_sweep_mpi(def, open_db, ro);
    if (!r.is_root) return 0;
  } else {
    lash::sweep::SweepDatabase d = open_db();
    (void)lash::sweep::run_sweep(def, d, ro);
  }

  const lash::sweep::SweepDatabase done = lash::sweep::SweepDatabase::open_existing(db);
  std::cout << "sweep " << def.name << ": " << done.count() << " of " << def.samples << " samples in " << db.string();
  for (const auto& [status, n] : done.status_counts()) std::cout << ", " << status << " " << n;
  std::cout << "\n" << std::flush;  // before the script's own output
  if (script) {
    const fs::path figs = figures_dir(o, db);
    const std::string cmd = lash::cli::shell_quote(lash::cli::python_exe()) + " " + lash::cli::shell_quote(script->string()) +
                            " --db " + lash::cli::shell_quote(db.string()) + " --out " + lash::cli::shell_quote(figs.string());
    if (lash::cli::run_shell(cmd) != 0) {
      std::cerr << "lash: error: the figure script failed; the database is complete\n";
      return 1;
    }
    std::cout << "figures in " << figs.string() << "\n";
  }
  return 0;
}

}  // namespace

lash::cli::Command lash::cli::add_sweep(CLI::App& root) {
  auto opts = std::make_shared<SweepOptions>();
  CLI::App* sub = root.add_subcommand("sweep", "Run a parameter sweep (all cores or MPI ranks) into a resumable SQLite database");
  sub->add_option("file", opts->file, "sweep file (TOML, docs/sweep.md)");
  sub->add_option("--out,-o", opts->out, "output folder: OUT/sweep.db and OUT/figures (created if needed)");
  sub->add_option("--db", opts->db, "the database file (instead of --out)");
  sub->add_option("--threads,-j", opts->threads, "worker threads (default: every core; under mpirun: 1 per rank)")
      ->check(CLI::Range(1u, 4096u));
  sub->add_flag("--no-figures", opts->no_figures, "store the samples only (no python needed)");
  sub->add_option("--export", opts->export_format, "write the table of --out/--db to stdout as csv or json, run nothing");
  sub->footer(
      "Resumable: run the same command again after an interruption (even kill -9) to continue.\n"
      "Under `mpirun -n N` (when built with MPI) rank 0 writes the database and the ranks share the samples.\n"
      "Exit status: 0 done; 1 figure script failed; 2 bad input or a database of another sweep; 3 cannot write.");
  return make_command(sub, opts, &run_sweep_cmd);
}
