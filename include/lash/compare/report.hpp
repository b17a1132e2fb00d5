#pragma once
// The outputs of a comparison (docs/compensators.md "Comparing methods"), written as one set:
//
//   OUT/compare.csv          one row per run: method, case, sensor, kind, status, t_end,
//                            diverged_state, the metrics (static_error, overshoot, max_abs_e_s,
//                            rms_e_s, u_std_window, u_tv_per_s, energy; empty where they do not apply),
//                            accuracy, effort, score (the row's, lash/compare/score.hpp), overall, rank, and the method's mismatch columns
//                            (mismatch_samples, mismatch_stable, mismatch_p50, mismatch_p95; empty
//                            without mismatch runs, "inf" for an infinite percentile)
//   OUT/compare.json         the definition (methods, cases, sensor sets with their overrides), every
//                            run (status, behaviour, all metrics of lash/sim/metrics.hpp, accuracy,
//                            effort and row score),
//                            the per-method overall score and rank, the mismatch results (an infinite
//                            percentile is null)
//   OUT/compare.txt          the table that `lash compare` prints
//   OUT/compare_traces.csv   case, sensor, method, t, e_s, theta_s, U: the decimated trace of every
//                            run (python/lash_compare_figures.py draws from it)
//
// write_compare_outputs() writes them with io::write_files_atomic(): all temporaries first, then the
// renames, so an error (OutputError, exit 3) leaves none of them half-written.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lash/compare/definition.hpp"
#include "lash/compare/run.hpp"
#include "lash/compare/score.hpp"
#include "lash/io/output.hpp"

namespace lash::compare {

std::string compare_csv(const CompareDefinition& def, const CompareResult& res, const Scores& sc);
nlohmann::json compare_json(const CompareDefinition& def, const CompareResult& res, const Scores& sc);
std::string compare_table(const CompareDefinition& def, const CompareResult& res, const Scores& sc);
std::string traces_csv(const CompareDefinition& def, const CompareResult& res);

/// The four files of OUT (names above).
std::vector<io::FileContent> compare_files(const std::filesystem::path& out, const CompareDefinition& def,
                                           const CompareResult& res, const Scores& sc);
/// compare_files() written as one set. Throws OutputError.
void write_compare_outputs(const std::filesystem::path& out, const CompareDefinition& def, const CompareResult& res,
                           const Scores& sc);

}  // namespace lash::compare
