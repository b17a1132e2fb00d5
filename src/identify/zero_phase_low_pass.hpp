#pragma once
// Internal: the zero-phase low-pass of the output-error refinement (OutputErrorOptions::filter_cutoff_hz,
// lash/identify/output_error.hpp), applied alike to the logged and the simulated signals.
#include <cmath>
#include <vector>

#include "lash/core/math.hpp"

namespace lash::identify::detail {

/// Zero-phase low-pass: a second-order Butterworth section (bilinear transform, cutoff fc at sample
/// rate fs) run forward and backward, each pass started in the steady state of its first sample (no
/// start-up transient for a signal that starts at a steady value).
class ZeroPhaseLowPass {
 public:
  ZeroPhaseLowPass() = default;
  ZeroPhaseLowPass(double fc, double fs) {
    const double k = std::tan(pi * fc / fs);
    const double q = std::sqrt(2.0);
    const double norm = 1.0 / (1.0 + q * k + k * k);
    b0_ = k * k * norm;
    b1_ = 2.0 * b0_;
    b2_ = b0_;
    a1_ = 2.0 * (k * k - 1.0) * norm;
    a2_ = (1.0 - q * k + k * k) * norm;
    on_ = true;
  }
  void apply(std::vector<double>& x) const {
    if (!on_ || x.empty()) return;
    pass(x.begin(), x.end());
    pass(x.rbegin(), x.rend());
  }

 private:
  template <class It>
  void pass(It first, It last) const {
    // Direct form II transposed; the state of the unit-gain steady response to the first sample.
    const double x0 = *first;
    double z1 = x0 * (1.0 - b0_), z2 = x0 * (b2_ - a2_);
    for (It it = first; it != last; ++it) {
      const double in = *it;
      const double out = b0_ * in + z1;
      z1 = b1_ * in - a1_ * out + z2;
      z2 = b2_ * in - a2_ * out;
      *it = out;
    }
  }
  double b0_ = 1.0, b1_ = 0.0, b2_ = 0.0, a1_ = 0.0, a2_ = 0.0;
  bool on_ = false;
};

}  // namespace lash::identify::detail
