// The output folder of an identification (lash/io/identification_output.hpp): every file computed in
// memory, then written as one step (write_files_atomic).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <system_error>

#include "identification_detail.hpp"
#include "lash/io/identification_output.hpp"
#include "lash/io/output.hpp"

namespace lash::io {
namespace fs = std::filesystem;

namespace {

constexpr const char* kDiagnostics = "diagnostics";
/// Every file the folder can hold, for the removal of those a previous run left.
constexpr const char* kAllFiles[] = {"identification.json",
                                     "scenario.toml",
                                     "model.mo",
                                     "mujoco.xml",
                                     "diagnostics/torque.csv",
                                     "diagnostics/friction_samples.csv",
                                     "diagnostics/friction_curve.csv",
                                     "diagnostics/transmission_samples.csv",
                                     "diagnostics/transmission_curve.csv"};

void check_lengths(const char* what, std::size_t a, std::size_t b) {
  if (a != b)
    throw std::invalid_argument(std::string("identification diagnostics: ") + what + " have unequal lengths (" +
                                std::to_string(a) + " and " + std::to_string(b) + ")");
}

/// CSV text of equally long columns.
std::string columns_csv(const std::vector<std::string>& names, const std::vector<const std::vector<double>*>& cols,
                        int digits) {
  std::string s;
  for (std::size_t c = 0; c < names.size(); ++c) s += (c ? "," : "") + names[c];
  s += "\n";
  const std::size_t rows = cols.empty() ? 0 : cols.front()->size();
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t c = 0; c < cols.size(); ++c) {
      if (c) s += ',';
      s += format_csv_number((*cols[c])[i], digits);
    }
    s += "\n";
  }
  return s;
}

std::vector<double> grid(double lo, double hi, int points) {
  std::vector<double> g(static_cast<std::size_t>(points));
  for (int i = 0; i < points; ++i) g[static_cast<std::size_t>(i)] = lo + (hi - lo) * i / (points - 1);
  return g;
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v)
    if (std::isfinite(x)) m = std::max(m, std::fabs(x));
  return m;
}

bool has_friction(const identify::Identification& id) {
  return id.find("a0") || id.find("a0_pos") || id.find("a0_neg") || id.find("a2");
}

}  // namespace

void prepare_identification_outputs(const fs::path& dir) {
  prepare_output_dir(dir, "--out");
  prepare_output_dir(dir / kDiagnostics, "--out");
}

IdentificationOutputs write_identification_outputs(const fs::path& dir, const identify::Identification& id,
                                                   const IdentificationOutputOptions& options) {
  IdentificationOutputs out;
  std::vector<FileContent> files;
  const int digits = options.significant_digits;
  files.push_back({dir / "identification.json", json_text(identification_json(id, options.source))});

  out.scenario_note = scenario_unavailable_reason(id);
  if (out.scenario_note.empty()) {
    const sim::Scenario base = options.base ? *options.base : sim::Scenario{};
    out.scenario = identified_scenario(id, base, options.source);
    files.push_back({dir / "scenario.toml", identified_scenario_toml(*out.scenario)});
  }
  files.push_back({dir / "model.mo", modelica_snippet(id)});
  files.push_back({dir / "mujoco.xml", mujoco_snippet(id)});

  const identify::Diagnostics& d = id.diagnostics;
  const fs::path diag = dir / kDiagnostics;
  check_lengths("t and torque_measured", d.t.size(), d.torque_measured.size());
  check_lengths("t and torque_predicted", d.t.size(), d.torque_predicted.size());
  if (!d.t.empty()) {
    std::vector<double> residual(d.t.size());
    for (std::size_t i = 0; i < d.t.size(); ++i) residual[i] = d.torque_measured[i] - d.torque_predicted[i];
    files.push_back({diag / "torque.csv", columns_csv({"t", "torque_measured", "torque_predicted", "residual"},
                                                      {&d.t, &d.torque_measured, &d.torque_predicted, &residual}, digits)});
  }
  check_lengths("velocity and friction_samples", d.velocity.size(), d.friction_samples.size());
  if (!d.velocity.empty())
    files.push_back({diag / "friction_samples.csv",
                     columns_csv({"velocity", "friction"}, {&d.velocity, &d.friction_samples}, digits)});
  check_lengths("friction_curve_velocity and friction_curve_torque", d.friction_curve_velocity.size(),
                d.friction_curve_torque.size());
  if (!d.friction_curve_velocity.empty()) {
    files.push_back({diag / "friction_curve.csv",
                     columns_csv({"velocity", "friction"}, {&d.friction_curve_velocity, &d.friction_curve_torque}, digits)});
  } else if (has_friction(id)) {
    const detail::FrictionLaw f = detail::friction_law(id);
    double vmax = max_abs(d.velocity);
    if (!(vmax > 0.0)) vmax = f.stribeck ? 10.0 * f.v_s : 1.0;
    const std::vector<double> v = grid(-vmax, vmax, 801);
    const std::vector<double> F = friction_curve(id, v);
    files.push_back({diag / "friction_curve.csv", columns_csv({"velocity", "friction"}, {&v, &F}, digits)});
  }
  check_lengths("deflection and transmitted_samples", d.deflection.size(), d.transmitted_samples.size());
  if (!d.deflection.empty())
    files.push_back({diag / "transmission_samples.csv",
                     columns_csv({"deflection", "torque"}, {&d.deflection, &d.transmitted_samples}, digits)});
  check_lengths("transmission_curve_deflection and transmission_curve_torque", d.transmission_curve_deflection.size(),
                d.transmission_curve_torque.size());
  if (!d.transmission_curve_deflection.empty()) {
    files.push_back({diag / "transmission_curve.csv",
                     columns_csv({"deflection", "torque"},
                                 {&d.transmission_curve_deflection, &d.transmission_curve_torque}, digits)});
  } else if (id.model == "two-mass") {
    const double h = detail::value_or(id, "deadzone_halfwidth", std::nan(""));
    if (std::isfinite(h) && std::isfinite(detail::value_or(id, "K", std::nan("")))) {
      const double range = std::max(max_abs(d.deflection), 3.0 * h);
      const std::vector<double> x = grid(-range, range, 801);
      const std::vector<double> C = transmission_curve(id, x);
      files.push_back({diag / "transmission_curve.csv", columns_csv({"deflection", "torque"}, {&x, &C}, digits)});
    }
  }

  prepare_identification_outputs(dir);
  write_files_atomic(files);
  for (const auto& f : files) out.files.push_back(f.path);
  // Remove what a previous run left that this one did not write (each removal is atomic).
  for (const char* rel : kAllFiles) {
    const fs::path p = dir / rel;
    if (std::none_of(files.begin(), files.end(), [&p](const FileContent& f) { return f.path == p; })) {
      std::error_code ec;
      fs::remove(p, ec);
    }
  }
  return out;
}

std::optional<fs::path> identification_figure_script_path() {
  for (const auto& c : figure_script_candidates()) {
    std::error_code ec;
    const fs::path p = c.parent_path() / "lash_identify_figures.py";
    if (fs::exists(p, ec)) return p;
  }
  return std::nullopt;
}

}  // namespace lash::io
