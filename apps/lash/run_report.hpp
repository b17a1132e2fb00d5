#pragma once
// Printing helpers shared by `lash simulate` and `lash reproduce` (terminal output only; the data
// itself is written by lash/io/run_output.hpp).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "format.hpp"
#include "lash/io/run_output.hpp"
#include "lash/sim/paper_claims.hpp"

namespace lash::cli {

/// One line per run: "  baseline     observers_off  completed  max|e_s| 0.123 rad  ...".
inline void print_run_summary(std::ostream& os, const io::ScenarioOutcome& s) {
  os << s.file.scenario.name << " (" << s.file.source << ", preset " << s.file.preset << ")\n";
  for (const auto& r : s.runs) {
    char head[160];
    std::snprintf(head, sizeof head, "  %-12s %-14s ", r.name.c_str(),
                  std::string(io::to_string(r.scenario.controller.mode)).c_str());
    os << head << r.summary.behaviour();
    if (r.summary.metrics) {
      const auto& m = *r.summary.metrics;
      if (m.static_error) os << "  static error " << fmt_value(m.static_error) << " rad";
      os << "  max|e_s| " << fmt_value(m.max_abs_e_s) << " rad";
      os << "  rms e_s " << fmt_value(m.rms_e_s) << " rad";
      if (m.hysteresis_width) os << "  hysteresis width " << fmt_value(m.hysteresis_width) << " rad";
      if (m.hysteresis_width_desired) os << " (theta_sd loop " << fmt_value(m.hysteresis_width_desired) << " rad)";
      os << "  TV(U) " << fmt_value(m.u_tv_per_s) << " N m/s";
      os << "  window: TV(U) " << fmt_value(m.u_tv_per_s_window) << " N m/s, U std " << fmt_value(m.u_std_window)
         << " p-p " << fmt_value(m.u_p2p_window) << " N m";
      os << "  (window " << fmt_value(m.window_start, "%.3g") << "-" << fmt_value(m.window_end, "%.3g") << " s)";
    } else {
      os << "  (no samples recorded)";
    }
    if (r.summary.envelope_growth) os << "  envelope growth x" << fmt_value(r.summary.envelope_growth, "%.3g");
    os << "\n";
  }
}

/// The table "claim | paper | baseline | compensated | verdict", then the notes.
inline void print_claims(std::ostream& os, const std::vector<sim::ClaimResult>& claims) {
  std::size_t w0 = 5, w1 = 5;
  for (const auto& c : claims) {
    w0 = std::max(w0, c.name.size());
    w1 = std::max(w1, c.paper.size());
  }
  auto row = [&](const std::string& a, const std::string& b, const std::string& c, const std::string& d,
                 const std::string& e) {
    char buf[512];
    std::snprintf(buf, sizeof buf, "%-*s | %-*s | %-11s | %-11s | %s\n", static_cast<int>(w0), a.c_str(),
                  static_cast<int>(w1), b.c_str(), c.c_str(), d.c_str(), e.c_str());
    os << buf;
  };
  row("claim", "paper", "baseline", "compensated", "verdict");
  os << std::string(w0, '-') << "-|-" << std::string(w1, '-') << "-|-" << std::string(11, '-') << "-|-"
     << std::string(11, '-') << "-|--------\n";
  for (const auto& c : claims) row(c.name, c.paper, fmt_value(c.baseline), fmt_value(c.compensated), c.passed ? "PASS" : "FAIL");
  bool any = false;
  for (const auto& c : claims) {
    if (c.note.empty() && c.passed) continue;
    if (!any) os << "\n";
    any = true;
    os << "* " << c.name << ": " << (c.passed ? "pass" : "fail") << " (" << c.criterion << ")";
    if (!c.note.empty()) os << "; " << c.note;
    os << "\n";
  }
}

}  // namespace lash::cli
