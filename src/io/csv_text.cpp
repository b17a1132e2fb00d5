// The text primitives of the CSV log reader (csv_text.hpp).
#include "csv_text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <system_error>

namespace lash::io::detail {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::string_view unquote(std::string_view s) {
  s = trim(s);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = trim(s.substr(1, s.size() - 2));
  return s;
}

void split(std::string_view line, char delim, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t p = line.find(delim, start);
    if (p == std::string_view::npos) {
      out.push_back(line.substr(start));
      return;
    }
    out.push_back(line.substr(start, p - start));
    start = p + 1;
  }
}

CellStatus parse_cell(std::string_view field, double& v) {
  std::string_view s = unquote(field);
  if (s.empty()) return CellStatus::empty;
  if (s.front() == '+') {
    s.remove_prefix(1);
    if (s.empty() || s.front() == '-' || s.front() == '+') return CellStatus::not_a_number;
  }
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec == std::errc::result_out_of_range && r.ptr == s.data() + s.size()) {
    v = std::strtod(std::string(s).c_str(), nullptr);  // overflow (+-HUGE_VAL) or underflow (0 or subnormal)
    return std::isfinite(v) ? CellStatus::ok : CellStatus::not_finite;
  }
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return CellStatus::not_a_number;
  return std::isfinite(v) ? CellStatus::ok : CellStatus::not_finite;
}

bool is_number(std::string_view field) {
  double v = 0.0;
  const CellStatus st = parse_cell(field, v);
  return st == CellStatus::ok || st == CellStatus::not_finite;
}

bool next_line(std::string_view text, std::size_t& pos, std::size_t& line_no, Line& out) {
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view l = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    const std::string_view t = trim(l);
    if (t.empty() || t.front() == '#') continue;
    out = {l, line_no};
    return true;
  }
  return false;
}

char detect_delimiter(std::string_view header) {
  const auto n = [&](char c) { return std::count(header.begin(), header.end(), c); };
  const auto comma = n(','), semi = n(';'), tab = n('\t');
  if (semi > comma && semi >= tab) return ';';
  if (tab > comma && tab > semi) return '\t';
  return ',';
}

std::string delimiter_name(char d) { return d == '\t' ? "tab" : std::string("'") + d + "'"; }

}  // namespace lash::io::detail
