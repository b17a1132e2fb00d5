#include "lash/io/output.hpp"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <system_error>

#include "lash/io/interrupt.hpp"
#include "lash/io/json_number.hpp"
#include "lash/model/transmission.hpp"

namespace lash::io {
namespace fs = std::filesystem;

namespace {
std::string errno_text(int err) { return err ? std::string(": ") + std::strerror(err) : std::string(); }
}  // namespace

namespace {
/// Write `content` to `tmp` (created or truncated); on failure remove it and throw OutputError.
void write_temporary(const fs::path& tmp, std::string_view content) {
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) {
    const int err = errno;
    throw OutputError("output file", "cannot create", tmp.string() + errno_text(err));
  }
  bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  int err = ok ? 0 : errno;
  if (std::fflush(f) != 0 && ok) {
    ok = false;
    err = errno;
  }
  if (std::fclose(f) != 0 && ok) {
    ok = false;
    err = errno;
  }
  if (!ok) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw OutputError("output file", "cannot write", tmp.string() + errno_text(err));
  }
}

/// A path recorded for removal on SIGINT/SIGTERM/SIGHUP while this object lives (lash/io/interrupt.hpp).
class Tracked {
 public:
  Tracked(const fs::path& p, TrackedKind kind) : handle_(track_output(p, kind)) {}
  Tracked(Tracked&& o) noexcept : handle_(o.handle_) { o.handle_ = -1; }
  Tracked(const Tracked&) = delete;
  Tracked& operator=(const Tracked&) = delete;
  Tracked& operator=(Tracked&&) = delete;
  ~Tracked() { untrack_output(handle_); }

 private:
  int handle_;
};

fs::path temporary_of(const fs::path& path) {
  return path.string() + ".tmp." + std::to_string(static_cast<long>(::getpid()));
}

/// Rename `tmp` over `path`; on failure remove `tmp` and throw OutputError.
void rename_into_place(const fs::path& tmp, const fs::path& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ec2;
    fs::remove(tmp, ec2);
    throw OutputError("output file", "cannot rename into place", path.string() + ": " + ec.message());
  }
}
}  // namespace

void write_file_atomic(const fs::path& path, std::string_view content) {
  const fs::path tmp = temporary_of(path);
  const Tracked tracked(tmp, TrackedKind::temporary_file);  // recorded before it exists
  write_temporary(tmp, content);
  rename_into_place(tmp, path);
}

void write_files_atomic(const std::vector<FileContent>& files) {
  std::vector<fs::path> staged;
  std::vector<Tracked> tracked;
  staged.reserve(files.size());
  tracked.reserve(files.size());
  auto discard = [&staged](std::size_t from) {
    for (std::size_t i = from; i < staged.size(); ++i) {
      std::error_code ec;
      fs::remove(staged[i], ec);
    }
  };
  try {
    for (const auto& f : files) {
      const fs::path tmp = temporary_of(f.path);
      tracked.emplace_back(tmp, TrackedKind::temporary_file);
      write_temporary(tmp, f.content);
      staged.push_back(tmp);
    }
  } catch (...) {
    discard(0);
    throw;
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    try {
      rename_into_place(staged[i], files[i].path);
    } catch (...) {
      discard(i + 1);
      throw;
    }
  }
}

void prepare_output_dir(const fs::path& dir, const std::string& what) {
  if (dir.empty()) throw ConfigError(what, "must not be empty", "got \"\"");
  std::error_code ec;
  const bool exists = fs::exists(dir, ec);
  if (exists && !fs::is_directory(dir, ec))
    throw OutputError(what, "is not a directory", dir.string());
  if (!exists) {
    // The folders this call creates, outermost first, are recorded for removal (while empty) when
    // the run is interrupted (lash/io/interrupt.hpp).
    std::vector<fs::path> created;
    for (fs::path p = fs::absolute(dir, ec); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
      created.insert(created.begin(), p);
      if (p == p.parent_path()) break;
    }
    fs::create_directories(dir, ec);
    if (ec) throw OutputError(what, "cannot create directory", dir.string() + ": " + ec.message());
    for (const auto& p : created) track_output(p, TrackedKind::created_directory);
  }
  // Probe: can a file be created (and renamed) in it?
  const fs::path probe = dir / (".lash-probe." + std::to_string(static_cast<long>(::getpid())));
  const Tracked tracked(probe, TrackedKind::temporary_file);
  std::FILE* f = std::fopen(probe.c_str(), "wb");
  if (!f) {
    const int err = errno;
    throw OutputError(what, "directory is not writable", dir.string() + errno_text(err));
  }
  std::fclose(f);
  fs::remove(probe, ec);
}

std::string format_csv_number(double v, int significant_digits) {
  if (!std::isfinite(v)) return std::string();
  char buf[64];
  std::to_chars_result r{};
  if (significant_digits <= 0) {
    r = std::to_chars(buf, buf + sizeof buf, v);
  } else {
    r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, significant_digits);
  }
  return std::string(buf, r.ptr);
}

std::string trajectory_csv(const sim::Trajectory& traj, int significant_digits) {
  std::string out;
  const auto& names = sim::column_names();
  out.reserve(64 + traj.size() * sim::kColumns * 14);
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (c) out += ',';
    out += names[c];
  }
  out += '\n';
  char buf[64];
  for (const auto& row : traj.rows()) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c) out += ',';
      const double v = row[c];
      if (!std::isfinite(v)) continue;
      const auto r = significant_digits <= 0
                         ? std::to_chars(buf, buf + sizeof buf, v)
                         : std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, significant_digits);
      out.append(buf, r.ptr);
    }
    out += '\n';
  }
  return out;
}

std::string transmission_csv(double range, int points) {
  std::string out = "dtheta_over_j0,C_sigmoid_over_Kj0,C_deadzone_j0_over_Kj0,C_deadzone_4j0_over_Kj0\n";
  BacklashParams<double> sig{};
  sig.model = BacklashModel::sigmoid;
  sig.j0 = 1.0;
  BacklashParams<double> dz1 = sig, dz4 = sig;
  dz1.model = dz4.model = BacklashModel::deadzone;
  dz1.deadzone_halfwidth = DeadzoneHalfwidth::j0;
  dz4.deadzone_halfwidth = DeadzoneHalfwidth::four_j0;
  const int n = points < 2 ? 2 : points;
  for (int i = 0; i < n; ++i) {
    const double x = -range + 2.0 * range * static_cast<double>(i) / static_cast<double>(n - 1);
    out += format_csv_number(x, 12) + "," + format_csv_number(transmitted_torque(sig, 1.0, x), 12) + "," +
           format_csv_number(transmitted_torque(dz1, 1.0, x), 12) + "," +
           format_csv_number(transmitted_torque(dz4, 1.0, x), 12) + "\n";
  }
  return out;
}

nlohmann::json metrics_to_json(const sim::Metrics& m) {
  nlohmann::json j;
  j["kind"] = m.kind;
  j["window_start"] = json_number(m.window_start);
  j["window_end"] = json_number(m.window_end);
  j["max_abs_e_s"] = json_number(m.max_abs_e_s);
  j["rms_e_s"] = json_number(m.rms_e_s);
  j["static_error"] = json_number(m.static_error);
  j["overshoot"] = json_number(m.overshoot);
  j["hysteresis_width"] = json_number(m.hysteresis_width);
  j["hysteresis_area"] = json_number(m.hysteresis_area);
  j["hysteresis_width_desired"] = json_number(m.hysteresis_width_desired);
  j["u_tv_per_s"] = json_number(m.u_tv_per_s);
  j["u_tv_per_s_window"] = json_number(m.u_tv_per_s_window);
  j["u_std_window"] = json_number(m.u_std_window);
  j["u_p2p_window"] = json_number(m.u_p2p_window);
  j["max_abs_U"] = json_number(m.max_abs_U);
  j["energy"] = json_number(m.energy);
  j["final_e_s"] = json_number(m.final_e_s);
  j["final_j0_hat"] = json_number(m.final_j0_hat);
  j["final_mu_hat"] = json_number(m.final_mu_hat);
  return j;
}

std::string_view to_string(sim::RunStatus s) noexcept {
  return s == sim::RunStatus::completed ? "completed" : "diverged";
}

nlohmann::json run_status_json(const sim::SimulationResult& r) {
  nlohmann::json j;
  j["status"] = std::string(to_string(r.status));
  j["t_end"] = json_number(r.t_end);
  j["diverged_state"] = r.ok() ? nlohmann::json(nullptr) : nlohmann::json(r.diverged_state);
  j["diverged_value"] = r.ok() ? nlohmann::json(nullptr) : json_number(r.diverged_value);
  j["steps"] = r.steps;
  j["rows"] = r.trajectory.size();
  return j;
}

std::string json_text(const nlohmann::json& j) { return j.dump(2) + "\n"; }

// --------------------------------------------------------------- shipped data
namespace {
std::vector<fs::path> candidates(const char* rel, const char* source, const char* installed) {
  std::vector<fs::path> c;
  if (const char* env = std::getenv("LASH_DATA_DIR"); env && *env) c.emplace_back(fs::path(env) / rel);
  c.emplace_back(source);
  c.emplace_back(installed);
  return c;
}
std::optional<fs::path> first_existing(const std::vector<fs::path>& c) {
  for (const auto& p : c) {
    std::error_code ec;
    if (fs::exists(p, ec)) return p;
  }
  return std::nullopt;
}
}  // namespace

#ifndef LASH_SOURCE_FIGURES
#define LASH_SOURCE_FIGURES ""
#endif
#ifndef LASH_INSTALLED_FIGURES
#define LASH_INSTALLED_FIGURES ""
#endif
#ifndef LASH_SOURCE_SCENARIOS
#define LASH_SOURCE_SCENARIOS ""
#endif
#ifndef LASH_INSTALLED_SCENARIOS
#define LASH_INSTALLED_SCENARIOS ""
#endif

std::vector<fs::path> figure_script_candidates() {
  return candidates("lash_figures.py", LASH_SOURCE_FIGURES, LASH_INSTALLED_FIGURES);
}
std::vector<fs::path> scenario_dir_candidates() {
  return candidates("scenarios", LASH_SOURCE_SCENARIOS, LASH_INSTALLED_SCENARIOS);
}
std::optional<fs::path> figure_script_path() { return first_existing(figure_script_candidates()); }
std::optional<fs::path> scenario_dir() { return first_existing(scenario_dir_candidates()); }

}  // namespace lash::io
