#pragma once
// The results of a sweep in an SQLite database (docs/sweep.md), resumable after any interruption.
//
//   meta(key TEXT PRIMARY KEY, value TEXT)      format, lash_version, definition (canonical JSON),
//                                               parameters (JSON array of the swept keys)
//   samples(idx INTEGER PRIMARY KEY, status TEXT, message TEXT, parameters TEXT (JSON object
//           key -> value), baseline TEXT (JSON run record or null), compensated TEXT (JSON))
//
// Durability: WAL journal; samples are inserted in batches, each batch one transaction. A process
// killed at any moment (SIGKILL included) leaves every committed batch and none of the uncommitted
// one; the next run computes exactly the indices that are missing (idx is the primary key, so a
// sample can never be stored twice). The database is created under a temporary name and renamed into
// place once its schema and definition are written.
//
// Errors: a database whose stored definition differs from the sweep's -> ConfigError (exit 2) "--db:
// holds a different sweep"; a file that is not a lash sweep database -> ConfigError; cannot create,
// write or read -> OutputError (exit 3).
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lash/sweep/definition.hpp"
#include "lash/sweep/sample.hpp"

namespace lash::sweep {

class SweepDatabase {
 public:
  /// Open the database of `def` at `path`, creating it if absent. Throws as described above.
  static SweepDatabase open(const std::filesystem::path& path, const SweepDefinition& def);
  /// Open an existing database read-only (export, figures). ConfigError when absent or not a sweep.
  static SweepDatabase open_existing(const std::filesystem::path& path);

  SweepDatabase(SweepDatabase&&) noexcept;
  SweepDatabase& operator=(SweepDatabase&&) noexcept;
  ~SweepDatabase();

  /// The indices in [0, n) that have no row yet, ascending.
  std::vector<std::uint64_t> missing(std::uint64_t n) const;
  /// Rows stored.
  std::uint64_t count() const;
  /// Rows per status ("ok", "diverged", "error"), statuses absent from the table omitted.
  std::map<std::string, std::uint64_t> status_counts() const;
  /// Insert the results as one transaction (OutputError on failure; nothing of the batch is kept).
  void insert(const std::vector<SampleResult>& batch);
  /// The stored definition (canonical JSON) and swept keys.
  nlohmann::json definition() const;
  std::vector<std::string> parameter_keys() const;

  /// Every row, by index: CSV with a header (idx, status, message, one column per parameter, then
  /// <run>.status, <run>.t_end, <run>.diverged_state, <run>.envelope_growth, <run>.<metric> for every
  /// metric any row holds), numbers in their shortest round-trip form, empty fields for null.
  void export_csv(std::ostream& out) const;
  /// Every row as a JSON array of objects {"idx", "status", "message", "parameters", "baseline",
  /// "compensated"}, plus the definition: {"definition": ..., "samples": [...]}.
  void export_json(std::ostream& out) const;

 private:
  struct Impl;
  explicit SweepDatabase(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace lash::sweep
