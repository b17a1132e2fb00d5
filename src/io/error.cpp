#include "lash/io/error.hpp"

#include <vector>

namespace lash::io {

std::string format_message(const std::string& key, const std::string& reason, const std::string& detail) {
  const int n = lash::format_message(nullptr, 0, nullptr, key.c_str(), reason.c_str(), detail.c_str());
  if (n <= 0) return std::string();
  std::vector<char> buf(static_cast<std::size_t>(n) + 1);
  lash::format_message(buf.data(), buf.size(), nullptr, key.c_str(), reason.c_str(), detail.c_str());
  return std::string(buf.data(), static_cast<std::size_t>(n));
}

std::string format_number(double v) {
  char buf[40];
  lash::format_number(buf, sizeof buf, v);
  return buf;
}

namespace {
std::string param_error_key(const ParamError& e, const std::string& prefix) {
  return prefix.empty() ? std::string(e.field) : prefix + "." + e.field;
}
std::string param_error_detail(const ParamError& e) {
  char buf[64];
  e.format_detail(buf, sizeof buf);
  return buf;
}
}  // namespace

ConfigError::ConfigError(const ParamError& e, const std::string& prefix)
    : ConfigError(param_error_key(e, prefix), e.reason, param_error_detail(e)) {}

}  // namespace lash::io
