#pragma once
// Internal: the text primitives of the CSV log reader (log_csv.cpp; the format is stated in
// lash/io/log_csv.hpp): blank-trimming, quotes, splitting a line at the delimiter, one numeric cell,
// the next data line (blank lines and '#' comments skipped) and the delimiter of a header line.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace lash::io::detail {

/// s without leading and trailing blanks (space, tab, carriage return).
std::string_view trim(std::string_view s);

/// Trimmed, one pair of surrounding double quotes removed, trimmed again.
std::string_view unquote(std::string_view s);

/// Split one line at `delim` into `out` (no quoting rules: a quoted field cannot hold the delimiter).
void split(std::string_view line, char delim, std::vector<std::string_view>& out);

/// What parse_cell() found in a field.
enum class CellStatus { ok, empty, not_a_number, not_finite };

/// The field (unquoted; a leading '+' allowed) as a decimal number into v: std::from_chars, with
/// overflow to +-infinity (not_finite) and underflow to 0 or a subnormal (ok).
CellStatus parse_cell(std::string_view field, double& v);

/// True when the field is a number (finite or not): a header line of numbers is data, not names.
bool is_number(std::string_view field);

/// One line of the file: its text and 1-based line number.
struct Line {
  std::string_view text;
  std::size_t number;
};

/// Next line that is neither blank nor a comment, from `pos` (advanced past it, line_no counted);
/// false at the end.
bool next_line(std::string_view text, std::size_t& pos, std::size_t& line_no, Line& out);

/// The most frequent of ',', ';' and tab in the header line (',' on a tie or when none occurs).
char detect_delimiter(std::string_view header);

/// "tab" or the delimiter in single quotes, for messages.
std::string delimiter_name(char d);

}  // namespace lash::io::detail
