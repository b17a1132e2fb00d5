// libFuzzer target: the coefficient arguments of `lash routh` (lash::io::parse_polynomial), the words
// of the input, then the Routh analysis (lash::analysis::assess_stability) and the companion-matrix
// roots of every accepted polynomial.
// Accepted input: counts add up to the degree, every entry of the Routh array is finite (the scaling
// of lash/analysis/routh.hpp), the verdict is one of the three. The documented refusals are not
// findings: std::invalid_argument from the analysis (the array leaves the range of double even after
// scaling), std::range_error from roots() (roots outside the range of double).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "fuzz_check.hpp"
#include "lash/analysis/routh.hpp"
#include "lash/io/error.hpp"
#include "lash/io/polynomial_args.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto args = lash::fuzz::words(lash::fuzz::as_text(data, size));
  if (args.size() > 24) return 0;  // degree above 23: the cost grows, the code paths do not
  lash::analysis::Polynomial P;
  try {
    P = lash::io::parse_polynomial(args);
  } catch (const lash::io::Error&) {
    return 0;
  }
  lash::analysis::StabilityAssessment a;
  try {
    a = lash::analysis::assess_stability(P);
  } catch (const std::invalid_argument&) {
    return 0;  // documented: the array leaves the range of double even after scaling
  }
  FUZZ_CHECK(a.rhp >= 0 && a.imag >= 0 && a.lhp >= 0);
  FUZZ_CHECK(a.rhp + a.imag + a.lhp == P.degree());
  FUZZ_CHECK(a.verdict == lash::analysis::Verdict::stable || a.verdict == lash::analysis::Verdict::marginal ||
             a.verdict == lash::analysis::Verdict::unstable);
  if (a.routh) {
    for (const auto& row : a.routh->table)
      for (double x : row.entries) FUZZ_CHECK(std::isfinite(x));
    for (const auto& z : a.routh->imaginary_roots) FUZZ_CHECK(std::isfinite(z.imag()));
  }
  try {
    const auto roots = P.roots();
    FUZZ_CHECK(static_cast<int>(roots.size()) == P.degree());
  } catch (const std::range_error&) {
    // documented: roots outside the range of double
  }
  return 0;
}
