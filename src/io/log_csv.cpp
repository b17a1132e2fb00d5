// The CSV log reader (lash/io/log_csv.hpp): header, column mapping, scales, per-cell and whole-log checks.
#include "lash/io/log_csv.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "csv_text.hpp"

namespace lash::io {
namespace {

using detail::CellStatus;
using detail::delimiter_name;
using detail::detect_delimiter;
using detail::is_number;
using detail::Line;
using detail::next_line;
using detail::parse_cell;
using detail::split;
using detail::trim;
using detail::unquote;

constexpr std::array<std::pair<LogSignal, std::string_view>, 8> kSignalNames = {{
    {LogSignal::time, "time"},
    {LogSignal::motor_position, "motor_position"},
    {LogSignal::load_position, "load_position"},
    {LogSignal::torque, "torque"},
    {LogSignal::motor_velocity, "motor_velocity"},
    {LogSignal::load_velocity, "load_velocity"},
    {LogSignal::current, "current"},
    {LogSignal::reference, "reference"},
}};

std::string known_signals() {
  std::string s;
  for (const auto& [sig, name] : kSignalNames) s += (s.empty() ? "" : ", ") + std::string(name);
  return s;
}

std::string dq(std::string_view s) { return "\"" + std::string(s) + "\""; }

/// A "name=value" pair of --columns / --scale.
std::pair<std::string_view, std::string_view> key_value(std::string_view entry, const char* option,
                                                        const char* what) {
  const std::size_t eq = entry.find('=');
  if (eq == std::string_view::npos)
    throw ConfigError(option, std::string("expected signal=") + what, "got " + dq(entry));
  const std::string_view k = trim(entry.substr(0, eq)), v = trim(entry.substr(eq + 1));
  if (k.empty() || v.empty())
    throw ConfigError(option, std::string("expected signal=") + what + " with both sides non-empty", "got " + dq(entry));
  return {k, v};
}

LogSignal signal_named(std::string_view name, const char* option, std::string_view entry) {
  const auto s = log_signal_from_string(name);
  if (!s)
    throw ConfigError(option, "unknown signal " + dq(name) + " (known: " + known_signals() + ")",
                      "got " + dq(entry));
  return *s;
}

/// The signal -> header-name choices of a lash trajectory CSV and of a header named like the signals.
struct Resolved {
  LogSignal signal;
  std::string column;  ///< as requested
  std::size_t index;
};

class Reader {
 public:
  Reader(std::string_view text, std::string source, const LogReadOptions& o)
      : text_(text), source_(std::move(source)), o_(o) {}

  LogFile run() {
    if (o_.sampling_tolerance < 0.0 || !std::isfinite(o_.sampling_tolerance))
      throw ConfigError("sampling tolerance", "must be finite and >= 0", "got " + format_number(o_.sampling_tolerance));
    if (!(o_.min_motion >= 0.0))
      throw ConfigError("minimum motion", "must be >= 0", "got " + format_number(o_.min_motion));
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") text_.remove_prefix(3);
    Line header;
    if (!next_line(text_, pos_, line_no_, header))
      throw ConfigError(source_, "empty log (no header line, no data)", "expected a header line of column names");
    header_line_ = header.number;
    file_.delimiter = detect_delimiter(header.text);
    std::vector<std::string_view> fields;
    split(header.text, file_.delimiter, fields);
    bool all_numbers = true;
    for (auto f : fields) {
      names_.emplace_back(unquote(f));
      all_numbers = all_numbers && is_number(f);
    }
    if (all_numbers)
      throw ConfigError(where(header.number), "missing header: the first line holds numbers, expected column names",
                        "got " + dq(trim(header.text)));
    resolve();
    read_rows();
    check_log();
    return std::move(file_);
  }

 private:
  std::string where(std::size_t line) const { return source_ + ":" + std::to_string(line); }
  std::string where(std::size_t line, const Resolved& r) const {
    return where(line) + ": column " + dq(names_[r.index]) + " (" + std::string(to_string(r.signal)) + ")";
  }
  std::string header_list() const {
    std::string s;
    for (const auto& n : names_) s += (s.empty() ? "" : ", ") + n;
    return "header: " + s;
  }
  bool has(std::string_view name) const { return std::find(names_.begin(), names_.end(), name) != names_.end(); }

  /// Index of `column` in the header (name, else a 1-based index); throws naming the header line.
  std::size_t column_index(LogSignal s, const std::string& column) const {
    std::size_t found = names_.size(), count = 0;
    for (std::size_t i = 0; i < names_.size(); ++i)
      if (names_[i] == column) {
        if (count++ == 0) found = i;
      }
    const std::string entry = std::string(to_string(s)) + "=" + column;
    if (count > 1)
      throw ConfigError(where(header_line_), "column " + dq(column) + " of " + entry + " occurs " +
                                                 std::to_string(count) + " times in the header (ambiguous)",
                        header_list());
    if (count == 1) return found;
    if (!column.empty() && std::all_of(column.begin(), column.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      const unsigned long k = std::strtoul(column.c_str(), nullptr, 10);
      if (k >= 1 && k <= names_.size()) return k - 1;
      throw ConfigError(where(header_line_), "column index " + column + " of " + entry + " is out of range (the header has " +
                                                 std::to_string(names_.size()) + " columns)",
                        header_list());
    }
    throw ConfigError(where(header_line_), "mapped column " + dq(column) + " (" + entry + ") is not in the header",
                      header_list());
  }

  void resolve() {
    std::vector<std::pair<LogSignal, std::string>> want;
    if (o_.columns) {
      file_.layout = "columns";
      for (const auto& e : o_.columns->entries) want.emplace_back(e.signal, e.column);
    } else if (has("t") && has("theta_e") && has("U")) {
      const bool meas = has("theta_e_meas");
      lash_layout_ = true;
      file_.layout = meas ? "lash trajectory (encoder readings)" : "lash trajectory";
      want = {{LogSignal::time, "t"}, {LogSignal::motor_position, meas ? "theta_e_meas" : "theta_e"}, {LogSignal::torque, "U"}};
      if (has("theta_s")) want.emplace_back(LogSignal::load_position, has("theta_s_meas") ? "theta_s_meas" : "theta_s");
      if (has("dtheta_e")) want.emplace_back(LogSignal::motor_velocity, "dtheta_e");
      if (has("dtheta_s")) want.emplace_back(LogSignal::load_velocity, "dtheta_s");
      if (has("theta_sd")) want.emplace_back(LogSignal::reference, "theta_sd");
    } else if (has("time") && has("motor_position") && (has("torque") || has("current"))) {
      file_.layout = "signal names";
      for (const auto& [sig, name] : kSignalNames)
        if (has(name)) want.emplace_back(sig, std::string(name));
    } else {
      throw ConfigError(where(header_line_),
                        "no --columns mapping, and the header is neither a lash trajectory (t, theta_e, U, ...) nor "
                        "named like the signals (time, motor_position, torque, ...): give --columns "
                        "time=COL,motor_position=COL,torque=COL,...",
                        header_list());
    }
    std::map<LogSignal, double> scale;
    for (const auto& s : o_.scales) {
      if (scale.count(s.signal))
        throw ConfigError("--scale", "signal " + dq(to_string(s.signal)) + " scaled twice",
                          "got " + std::string(to_string(s.signal)) + "=" + format_number(s.factor));
      scale[s.signal] = s.factor;
    }
    auto mapped = [&](LogSignal s) {
      return std::any_of(want.begin(), want.end(), [s](const auto& w) { return w.first == s; });
    };
    const std::string mapping_hint = file_.layout == "columns" ? " (--columns)" : " (" + file_.layout + " layout)";
    auto require = [&](LogSignal s, const std::string& why) {
      if (!mapped(s))
        throw ConfigError(where(header_line_), std::string(to_string(s)) + " is not mapped" + mapping_hint + why,
                          header_list());
    };
    require(LogSignal::time, "");
    require(LogSignal::motor_position, "");
    if (mapped(LogSignal::torque) && mapped(LogSignal::current))
      throw ConfigError(where(header_line_),
                        "both torque and current are mapped" + mapping_hint +
                            ": map one (torque is U; current times --scale current=K_T gives U)",
                        header_list());
    if (!mapped(LogSignal::torque) && !mapped(LogSignal::current))
      throw ConfigError(where(header_line_),
                        "neither torque nor current is mapped" + mapping_hint + ": the motor torque is needed",
                        header_list());
    if (mapped(LogSignal::current) && !scale.count(LogSignal::current))
      throw ConfigError("--scale", "current is mapped but has no torque constant: give --scale current=K_T [N m/A]",
                        "got no scale for current");
    if (o_.require_load_position) require(LogSignal::load_position, ": the two-mass model needs the load encoder");
    for (const auto& [sig, f] : scale)
      if (!mapped(sig))
        throw ConfigError("--scale", "signal " + dq(to_string(sig)) + " is scaled but not read" + mapping_hint,
                          "got " + std::string(to_string(sig)) + "=" + format_number(f));
    for (const auto& [sig, col] : want) {
      resolved_.push_back({sig, col, column_index(sig, col)});
    }
    std::sort(resolved_.begin(), resolved_.end(),
              [](const Resolved& a, const Resolved& b) { return static_cast<int>(a.signal) < static_cast<int>(b.signal); });
    for (const auto& r : resolved_) {
      const auto it = scale.find(r.signal);
      file_.columns.push_back({r.signal, names_[r.index], r.index, it == scale.end() ? 1.0 : it->second});
    }
  }

  std::vector<double>* target(LogSignal s) {
    identify::Log& l = file_.log;
    switch (s) {
      case LogSignal::time: return &l.t;
      case LogSignal::motor_position: return &l.motor_position;
      case LogSignal::load_position: return &l.load_position;
      case LogSignal::torque:
      case LogSignal::current: return &l.torque;
      case LogSignal::motor_velocity: return &l.motor_velocity;
      case LogSignal::load_velocity: return &l.load_velocity;
      case LogSignal::reference: return &l.reference;
    }
    return nullptr;
  }

  void read_rows() {
    file_.log.source = source_;
    std::vector<std::vector<double>*> dst;
    for (const auto& c : file_.columns) dst.push_back(target(c.signal));
    const std::size_t time_col = 0;  // resolved_ is in LogSignal order: time first
    std::vector<std::string_view> fields;
    Line line;
    double t_prev = 0.0;
    std::size_t line_prev = 0;
    while (next_line(text_, pos_, line_no_, line)) {
      split(line.text, file_.delimiter, fields);
      if (fields.size() != names_.size())
        throw ConfigError(where(line.number),
                          "has " + std::to_string(fields.size()) + " field" + (fields.size() == 1 ? "" : "s") + ", the header has " +
                              std::to_string(names_.size()) + " (delimiter " + delimiter_name(file_.delimiter) + ")",
                          "got " + dq(trim(line.text).substr(0, 120)));
      for (std::size_t k = 0; k < resolved_.size(); ++k) {
        const Resolved& r = resolved_[k];
        double v = 0.0;
        const std::string_view cell = fields[r.index];
        switch (parse_cell(cell, v)) {
          case CellStatus::ok: break;
          case CellStatus::empty: throw ConfigError(where(line.number, r), "empty cell", "got \"\"");
          case CellStatus::not_a_number:
            throw ConfigError(where(line.number, r), "not a number", "got " + dq(unquote(cell)));
          case CellStatus::not_finite:
            throw ConfigError(where(line.number, r), "not finite (NaN or inf)", "got " + dq(unquote(cell)));
        }
        v *= file_.columns[k].scale;
        if (k == time_col && !dst[k]->empty()) {
          if (v == t_prev)
            throw ConfigError(where(line.number, r), "duplicated time (the same as line " + std::to_string(line_prev) + ")",
                              "got " + format_number(v));
          if (v < t_prev)
            throw ConfigError(where(line.number, r),
                              "time not increasing (line " + std::to_string(line_prev) + " has " + format_number(t_prev) + ")",
                              "got " + format_number(v));
        }
        dst[k]->push_back(v);
      }
      t_prev = file_.log.t.back();
      line_prev = line.number;
      lines_.push_back(line.number);
    }
  }

  void check_log() {
    identify::Log& l = file_.log;
    const Resolved& time = resolved_.front();
    if (l.size() < std::max<std::size_t>(o_.min_samples, 2))
      throw ConfigError(source_, "too few samples: " + std::to_string(l.size()) + " data row" + (l.size() == 1 ? "" : "s") +
                                     ", at least " + std::to_string(std::max<std::size_t>(o_.min_samples, 2)) + " needed",
                        "got " + std::to_string(l.size()));
    std::vector<double> dt(l.size() - 1);
    for (std::size_t i = 1; i < l.size(); ++i) dt[i - 1] = l.t[i] - l.t[i - 1];
    if (lash_layout_ && dt.size() >= 2 && dt.back() < dt[dt.size() - 2] * (1.0 - o_.sampling_tolerance)) {
      // The simulator records the final state even off the recording grid: drop that row.
      for (auto* v : {&l.t, &l.motor_position, &l.load_position, &l.torque, &l.motor_velocity, &l.load_velocity, &l.reference})
        if (!v->empty()) v->pop_back();
      dt.pop_back();
      lines_.pop_back();
      file_.dropped_rows = 1;
    }
    std::vector<double> sorted = dt;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    const double P = sorted[sorted.size() / 2];
    file_.median_period = P;
    double worst = 0.0;
    for (std::size_t i = 0; i < dt.size(); ++i) {
      const double dev = std::fabs(dt[i] - P) / P;
      worst = std::max(worst, dev);
      if (dev > o_.sampling_tolerance)
        throw ConfigError(where(lines_[i + 1], time),
                          "irregular sampling: the interval from line " + std::to_string(lines_[i]) + " is " +
                              format_number(dt[i]) + " s, " + format_number(100.0 * dev) +
                              " % from the median period " + format_number(P) + " s (tolerance " +
                              format_number(100.0 * o_.sampling_tolerance) + " %)",
                          "got t = " + format_number(l.t[i + 1]));
    }
    file_.max_period_deviation = worst;
    const auto [lo, hi] = std::minmax_element(l.motor_position.begin(), l.motor_position.end());
    const double range = *hi - *lo;
    if (!(range >= o_.min_motion)) {
      const Resolved& m = *std::find_if(resolved_.begin(), resolved_.end(),
                                        [](const Resolved& r) { return r.signal == LogSignal::motor_position; });
      throw ConfigError(source_ + ": column " + dq(names_[m.index]) + " (motor_position)",
                        "no motion: the motor position spans " + format_number(range) + " over lines " +
                            std::to_string(lines_.front()) + "-" + std::to_string(lines_.back()) +
                            ", less than the minimum motion " + format_number(o_.min_motion),
                        "got min " + format_number(*lo) + ", max " + format_number(*hi));
    }
  }

  std::string_view text_;
  std::string source_;
  const LogReadOptions& o_;
  std::size_t pos_ = 0, line_no_ = 0, header_line_ = 0;
  std::vector<std::string> names_;
  std::vector<Resolved> resolved_;
  std::vector<std::size_t> lines_;  ///< file line of each data row
  bool lash_layout_ = false;
  LogFile file_;
};

}  // namespace

const std::vector<LogSignal>& log_signals() {
  static const std::vector<LogSignal> all = [] {
    std::vector<LogSignal> v;
    for (const auto& [s, n] : kSignalNames) v.push_back(s);
    return v;
  }();
  return all;
}

std::string_view to_string(LogSignal s) noexcept {
  for (const auto& [sig, name] : kSignalNames)
    if (sig == s) return name;
  return "?";
}

std::optional<LogSignal> log_signal_from_string(std::string_view name) noexcept {
  for (const auto& [sig, n] : kSignalNames)
    if (n == name) return sig;
  return std::nullopt;
}

ColumnMapping parse_column_mapping(std::string_view text) {
  ColumnMapping m;
  if (trim(text).empty()) throw ConfigError("--columns", "empty mapping (expected signal=COL,...)", "got \"\"");
  std::vector<std::string_view> entries;
  split(text, ',', entries);
  for (auto e : entries) {
    e = trim(e);
    const auto [k, v] = key_value(e, "--columns", "COL");
    const LogSignal s = signal_named(k, "--columns", e);
    for (const auto& prev : m.entries)
      if (prev.signal == s)
        throw ConfigError("--columns", "signal " + dq(k) + " mapped twice", "got " + dq(text));
    m.entries.push_back({s, std::string(unquote(v))});
  }
  return m;
}

LogScale parse_log_scale(std::string_view text) {
  const std::string_view e = trim(text);
  const auto [k, v] = key_value(e, "--scale", "FACTOR");
  const LogSignal s = signal_named(k, "--scale", e);
  double f = 0.0;
  if (parse_cell(v, f) != CellStatus::ok || f == 0.0)
    throw ConfigError("--scale", std::string(k) + ": the factor must be a finite non-zero number", "got " + dq(e));
  return {s, f};
}

LogFile parse_log_csv(std::string_view text, const std::string& source, const LogReadOptions& options) {
  return Reader(text, source, options).run();
}

LogFile load_log_csv(const std::filesystem::path& path, const LogReadOptions& options) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ConfigError(path.string(), "cannot read log file", "is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw ConfigError(path.string(), "cannot read log file", err ? std::strerror(err) : "cannot open");
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ConfigError(path.string(), "cannot read log file", "read error");
  const std::string text = ss.str();
  return parse_log_csv(text, path.string(), options);
}

identify::Log read_log_csv(const std::filesystem::path& path, const LogReadOptions& options) {
  return load_log_csv(path, options).log;
}

}  // namespace lash::io
