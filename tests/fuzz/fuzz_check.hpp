#pragma once
// Shared by the libFuzzer targets (tests/fuzz/fuzz_*.cpp): what counts as a finding.
//
// A parser may reject its input only with lash::io::Error (ConfigError: exit status 2 in the CLI);
// any other exception escaping LLVMFuzzerTestOneInput is an internal error (status 1 in the CLI) and
// libFuzzer reports it as a crash (uncaught exception -> abort). FUZZ_CHECK states an invariant of an
// accepted input; a violated one aborts with the condition and the line.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#define FUZZ_CHECK(cond)                                                                  \
  do {                                                                                    \
    if (!(cond)) {                                                                        \
      std::fprintf(stderr, "fuzz invariant violated: %s (%s:%d)\n", #cond, __FILE__, __LINE__); \
      std::abort();                                                                       \
    }                                                                                     \
  } while (0)

namespace lash::fuzz {

inline std::string_view as_text(const unsigned char* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// The input split at blanks (space, tab, newline, CR) into words, like a shell without quoting.
inline std::vector<std::string> words(std::string_view text) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : text) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      if (!cur.empty()) out.push_back(std::move(cur));
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  if (!cur.empty()) out.push_back(std::move(cur));
  return out;
}

}  // namespace lash::fuzz
