#pragma once
// Reading an actuator log (CSV) into the signals the identification uses (lash::identify::Log).
//
// File format
//   * Lines starting with '#' (after optional blanks) and blank lines are skipped anywhere; a UTF-8
//     byte-order mark and CR line ends are accepted.
//   * The first other line is the header: column names. Names are trimmed and may be double-quoted;
//     a quoted field cannot contain the delimiter. A header made only of numbers is "missing header".
//   * The delimiter is the most frequent of ',', ';' and tab in the header line (',' on a tie or when
//     none occurs: a one-column file). Decimal commas are not supported.
//   * Every data line has exactly as many fields as the header. Only the mapped columns are parsed
//     (extra columns may hold anything); a mapped cell is a decimal number (std::from_chars, a
//     leading '+' and surrounding blanks/quotes allowed), finite.
//
// Mapping the columns onto the signals (LogSignal), one of:
//   1. an explicit ColumnMapping (the CLI's `--columns time=COL,motor_position=COL,...`): exactly the
//      signals given are read. COL is a header name (exact, case-sensitive); a COL that is no header
//      name but a positive integer is a 1-based column index ("time=1"). A header name mapped that
//      occurs twice in the header is an error (ambiguous).
//   2. none given, and the header holds t, theta_e and U: a lash trajectory CSV (lash simulate /
//      reproduce, lash::sim::column_names(), docs/signals.md): t -> time, U -> torque,
//      theta_e -> motor_position, theta_s -> load_position, dtheta_e -> motor_velocity,
//      dtheta_s -> load_velocity, theta_sd -> reference; when the encoder-reading columns
//      theta_e_meas / theta_s_meas are present they are the positions (what a real bench logs).
//      The velocities are the simulator's exact ones. A last row closer to the one before it than the
//      median period (a run whose duration is not a whole number of recording intervals ends so) is
//      dropped (LogFile::dropped_rows).
//   3. none given, and the header holds columns named like the signals (time, motor_position,
//      torque or current, and optionally the others): each is read under its own name.
//   Required: time, motor_position, and torque or current (load_position too with
//   LogReadOptions::require_load_position, as the two-mass model needs it).
//
// Scales (the CLI's repeatable `--scale SIGNAL=FACTOR`): the file's value times FACTOR is the value in
// lash's units (s, rad or m, N m or N, rad/s); e.g. time=0.001 for milliseconds. A scale for a signal
// that is not read is an error. current: FACTOR is the torque constant K_T [N m/A] and U = K_T i is the
// torque; current needs its scale, and mapping both torque and current is an error (which one would
// be the motor torque is ambiguous).
//
// Checks, in this order (every failure a ConfigError, exit status 2, naming the file, the 1-based line
// of the file, the column and signal, and the value):
//   file unreadable or empty; no header; --columns / --scale text invalid (key "--columns" /
//   "--scale"); unknown signal; mapped column not in the header; a required signal not mapped; per
//   data line: wrong number of fields, non-numeric cell, NaN/inf cell, time not strictly increasing
//   (equal: "duplicated time"); then fewer than min_samples rows; irregular sampling: every interval
//   t[i] - t[i-1] must lie within sampling_tolerance * P of the median interval P; no motion: the
//   motor position's range (max - min, after scaling) below min_motion.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lash/identify/log.hpp"
#include "lash/io/error.hpp"

namespace lash::io {

/// The signals a log can give (the fields of identify::Log, plus current).
enum class LogSignal { time, motor_position, load_position, torque, motor_velocity, load_velocity, current, reference };

/// Every signal, in the order above.
const std::vector<LogSignal>& log_signals();
/// The name used by --columns / --scale ("motor_position").
std::string_view to_string(LogSignal s) noexcept;
/// The signal called `name`, if any.
std::optional<LogSignal> log_signal_from_string(std::string_view name) noexcept;

/// Signal -> file column, in the order given.
struct ColumnMapping {
  struct Entry {
    LogSignal signal;
    std::string column;  ///< header name, or a 1-based index written as digits
  };
  std::vector<Entry> entries;
};

/// Parse the --columns text "signal=COL[,signal=COL...]" (blanks around names ignored). Throws
/// ConfigError with key "--columns": an entry without '=' or with an empty side, an unknown signal
/// (the message lists the known ones), a signal given twice.
ColumnMapping parse_column_mapping(std::string_view text);

struct LogScale {
  LogSignal signal;
  double factor;  ///< finite, non-zero
};
/// Parse one --scale text "signal=FACTOR". Throws ConfigError with key "--scale": no '=', unknown
/// signal, a factor that is not a finite non-zero number.
LogScale parse_log_scale(std::string_view text);

struct LogReadOptions {
  std::optional<ColumnMapping> columns;  ///< none: a lash trajectory CSV or columns named like the signals
  std::vector<LogScale> scales;          ///< at most one per signal
  /// Largest allowed |t[i] - t[i-1] - P| / P, P the median interval (0.01 = 1 %).
  double sampling_tolerance = 0.01;
  std::size_t min_samples = 100;  ///< fewest data rows accepted
  double min_motion = 1e-3;       ///< least motor-position range, in lash's units after scaling [rad or m]
  bool require_load_position = false;  ///< the two-mass model needs the load encoder
};

/// A signal as it was read.
struct LogColumn {
  LogSignal signal;
  std::string column;   ///< the header name
  std::size_t index;    ///< 0-based field index
  double scale = 1.0;
};

struct LogFile {
  identify::Log log;             ///< log.source = the file name (or the source given)
  /// "columns" (explicit mapping), "lash trajectory", "lash trajectory (encoder readings)" (theta_e_meas /
  /// theta_s_meas used), "signal names".
  std::string layout;
  std::vector<LogColumn> columns;  ///< the columns read, in LogSignal order
  char delimiter = ',';
  double median_period = 0.0;      ///< P [s]
  double max_period_deviation = 0.0;  ///< max |t[i] - t[i-1] - P| / P
  std::size_t dropped_rows = 0;    ///< a short final interval of a lash trajectory (see above)
};

/// Parse CSV text; `source` names it in messages and in Log::source.
LogFile parse_log_csv(std::string_view text, const std::string& source, const LogReadOptions& options = {});
/// Read and parse a file. Unreadable: ConfigError(path, "cannot read", reason).
LogFile load_log_csv(const std::filesystem::path& path, const LogReadOptions& options = {});
/// load_log_csv(path, options).log
identify::Log read_log_csv(const std::filesystem::path& path, const LogReadOptions& options = {});

}  // namespace lash::io
