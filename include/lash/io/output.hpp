#pragma once
// Output files of a run: atomic writes, trajectory CSV, metrics / run JSON, transmission curve, and
// where the shipped data (scenarios, figure script) lives.
//
// Atomic write: the content goes to `<name>.tmp.<pid>` in the destination folder, is flushed and
// closed, then renamed over `<name>` (std::filesystem::rename, atomic on POSIX within a file system).
// On any failure the temporary file is removed and OutputError (lash/io/error.hpp, exit status 3) is thrown; the destination is never
// left half-written.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "lash/io/error.hpp"
#include "lash/sim/metrics.hpp"
#include "lash/sim/simulator.hpp"
#include "lash/sim/trajectory.hpp"

namespace lash::io {

/// Write `content` to `path` atomically (temporary file in the same folder + rename).
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

/// One file of write_files_atomic().
struct FileContent {
  std::filesystem::path path;
  std::string content;
};
/// Write several files as one step: every content goes to its temporary file first; if any of them
/// cannot be written, all temporaries are removed and OutputError is thrown with no destination
/// touched. Only then are they renamed into place, in order (a rename that fails, which on one file
/// system means the destination cannot be replaced, removes the remaining temporaries and throws;
/// the files renamed before it are complete).
void write_files_atomic(const std::vector<FileContent>& files);

/// Create `dir` (and parents) if needed and check that a file can be created in it (a probe file is
/// created and removed). `what` names the argument in messages ("--out"). Throws OutputError.
void prepare_output_dir(const std::filesystem::path& dir, const std::string& what = "--out");

/// CSV text of a trajectory: a header of column_names(), then one row per sample, values with
/// `significant_digits` significant digits (%.Ng; 0 = shortest representation that round-trips).
/// Non-finite values never occur in a Trajectory (the simulator stops first); should one appear it is
/// written as an empty field, never as "nan".
std::string trajectory_csv(const sim::Trajectory& traj, int significant_digits = 10);

/// Format one number as the CSV writer does.
std::string format_csv_number(double v, int significant_digits = 10);

/// Transmitted torque curves for Fig. 3 (docs/model.md §7.3): columns dtheta_over_j0, C_sigmoid_over_Kj0,
/// C_deadzone_j0_over_Kj0, C_deadzone_4j0_over_Kj0 over dtheta/j0 in [-range, range], computed with
/// lash::transmitted_torque (K = 1, j0 = 1, so values are already normalised).
std::string transmission_csv(double range = 16.0, int points = 1601);

/// Metrics of one run as JSON (optionals -> null).
nlohmann::json metrics_to_json(const sim::Metrics& m);
/// Status of one run: {"status": "completed"|"diverged", "t_end", "diverged_state" (null when
/// completed), "diverged_value" (null unless finite), "steps", "rows"}.
nlohmann::json run_status_json(const sim::SimulationResult& r);
std::string_view to_string(sim::RunStatus s) noexcept;

/// Pretty JSON text with a final newline.
std::string json_text(const nlohmann::json& j);

// --------------------------------------------------------------- shipped data
/// Candidate locations, in search order: $LASH_DATA_DIR/<rel>, the source tree, the install dir.
std::vector<std::filesystem::path> figure_script_candidates();
std::vector<std::filesystem::path> scenario_dir_candidates();
/// First existing candidate, if any.
std::optional<std::filesystem::path> figure_script_path();
std::optional<std::filesystem::path> scenario_dir();

}  // namespace lash::io
