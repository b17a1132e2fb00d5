#include "lash/identify/signal_processing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "number_text.hpp"

namespace lash::identify {
namespace {

using detail::number;

/// Runs the cascade over x in place, every section starting from the steady state of input level x0
/// (steady = false: from rest).
void run_cascade(const LowPass& f, std::vector<double>& x, bool steady) {
  if (x.empty()) return;
  for (const Biquad& s : f.sections) {
    const double u = steady ? x.front() : 0.0;
    // Direct form II transposed: y = b0 x + z1; z1 = b1 x - a1 y + z2; z2 = b2 x - a2 y. With DC gain 1
    // the steady state for a constant input u is y = u, z2 = (b2 - a2) u, z1 = (b1 + b2 - a1 - a2) u.
    double z2 = (s.b2 - s.a2) * u;
    double z1 = (s.b1 - s.a1) * u + z2;
    for (double& v : x) {
      const double in = v;
      const double y = s.b0 * in + z1;
      z1 = s.b1 * in - s.a1 * y + z2;
      z2 = s.b2 * in - s.a2 * y;
      v = y;
    }
  }
}

}  // namespace

std::complex<double> LowPass::response(double f_hz) const noexcept {
  const double w = 2.0 * std::numbers::pi * f_hz / sample_rate_hz;
  const std::complex<double> z1 = std::polar(1.0, -w);  // z^-1
  const std::complex<double> z2 = z1 * z1;
  std::complex<double> h(1.0, 0.0);
  for (const Biquad& s : sections) h *= (s.b0 + s.b1 * z1 + s.b2 * z2) / (1.0 + s.a1 * z1 + s.a2 * z2);
  return h;
}

LowPass butterworth_lowpass(int order, double cutoff_hz, double sample_rate_hz) {
  if (!(sample_rate_hz > 0.0) || !std::isfinite(sample_rate_hz))
    throw std::invalid_argument("low-pass: sample rate must be finite and > 0 (got " + number(sample_rate_hz) + " Hz)");
  if (order < 1 || order > 12)
    throw std::invalid_argument("preprocessing.filter_order: must be between 1 and 12 (got " + std::to_string(order) + ")");
  if (!(cutoff_hz > 0.0) || !(cutoff_hz < 0.5 * sample_rate_hz))
    throw std::invalid_argument("preprocessing.cutoff_hz: must be > 0 and below half the sample rate " +
                                number(0.5 * sample_rate_hz) + " Hz (got " + number(cutoff_hz) + " Hz)");
  LowPass f;
  f.order = order;
  f.cutoff_hz = cutoff_hz;
  f.sample_rate_hz = sample_rate_hz;
  const double pi = std::numbers::pi;
  const double fs2 = 2.0 * sample_rate_hz;
  const double wc = fs2 * std::tan(pi * cutoff_hz / sample_rate_hz);  // pre-warped analog cutoff [rad/s]
  auto bilinear = [fs2](std::complex<double> p) { return (1.0 + p / fs2) / (1.0 - p / fs2); };
  // Analog poles wc exp(j pi (2k + n - 1) / (2n)), k = 1..n; conjugate pairs k and n + 1 - k.
  for (int k = 1; k <= order / 2; ++k) {
    const std::complex<double> p = wc * std::polar(1.0, pi * (2.0 * k + order - 1.0) / (2.0 * order));
    const std::complex<double> z = bilinear(p);
    Biquad s;
    s.a1 = -2.0 * z.real();
    s.a2 = std::norm(z);
    const double g = (1.0 + s.a1 + s.a2) / 4.0;  // DC gain 1 with the double zero at z = -1
    s.b0 = g;
    s.b1 = 2.0 * g;
    s.b2 = g;
    f.sections.push_back(s);
  }
  if (order % 2 == 1) {
    const double z = bilinear(std::complex<double>(-wc, 0.0)).real();
    Biquad s;
    s.a1 = -z;
    const double g = (1.0 - z) / 2.0;
    s.b0 = g;
    s.b1 = g;
    f.sections.push_back(s);
  }
  return f;
}

std::vector<double> filter(const LowPass& f, std::span<const double> x) {
  std::vector<double> y(x.begin(), x.end());
  run_cascade(f, y, false);
  return y;
}

namespace {

/// filtfilt of x with `pad` samples of odd reflection at each end, into y (x.size() + 2 pad samples;
/// the result is y[pad .. pad + n)). y is a caller's buffer, reused across calls.
void filtfilt_padded(const LowPass& f, std::span<const double> x, std::size_t pad, std::vector<double>& y) {
  const std::size_t n = x.size();
  y.resize(n + 2 * pad);
  for (std::size_t i = 0; i < pad; ++i) {
    y[i] = 2.0 * x[0] - x[pad - i];                  // odd reflection about x_0
    y[n + pad + i] = 2.0 * x[n - 1] - x[n - 2 - i];  // odd reflection about x_n-1
  }
  std::copy(x.begin(), x.end(), y.begin() + static_cast<std::ptrdiff_t>(pad));
  run_cascade(f, y, true);
  std::reverse(y.begin(), y.end());
  run_cascade(f, y, true);
  std::reverse(y.begin(), y.end());
}

/// Padding: the longer of SciPy's 3 (2 sections + 1) and twice the settling length, at most n - 1.
std::size_t padding(const LowPass& f, std::size_t halfwidth, std::size_t n) {
  return std::min(n - 1, std::max<std::size_t>(3 * (2 * f.sections.size() + 1), 2 * halfwidth));
}

}  // namespace

std::vector<double> filtfilt(const LowPass& f, std::span<const double> x) {
  const std::size_t n = x.size();
  if (n < 2) throw std::invalid_argument("filtfilt: needs at least 2 samples (got " + std::to_string(n) + ")");
  const std::size_t pad = padding(f, filtfilt_halfwidth(f), n);
  std::vector<double> y;
  filtfilt_padded(f, x, pad, y);
  return std::vector<double>(y.begin() + static_cast<std::ptrdiff_t>(pad),
                             y.begin() + static_cast<std::ptrdiff_t>(pad + n));
}

std::size_t filtfilt_halfwidth(const LowPass& f, double tolerance) {
  if (f.sections.empty()) return 0;
  // One-way impulse response until its tail is negligible (Butterworth poles: geometric decay),
  // then the two-way response h2[k] = sum_i h[i] h[i + k] (symmetric).
  const std::size_t max_len = 1u << 20;
  std::vector<double> h;
  {
    std::size_t len = static_cast<std::size_t>(std::ceil(8.0 * f.sample_rate_hz / f.cutoff_hz)) + 16;
    for (;;) {
      std::vector<double> imp(len, 0.0);
      imp[0] = 1.0;
      h = filter(f, imp);
      double tail = 0.0, total = 0.0;
      for (std::size_t i = 0; i < len; ++i) {
        total += std::fabs(h[i]);
        if (i >= len - len / 8) tail += std::fabs(h[i]);
      }
      if (tail <= 1e-9 * total || len >= max_len) break;
      len *= 2;
    }
  }
  // The two-way response: an impulse in the middle of 2L + 1 samples, forward then backward.
  const std::size_t L = h.size();
  std::vector<double> y(2 * L + 1, 0.0);
  y[L] = 1.0;
  run_cascade(f, y, false);
  std::reverse(y.begin(), y.end());
  run_cascade(f, y, false);
  std::vector<double> h2(L);
  for (std::size_t k = 0; k < L; ++k) h2[k] = std::fabs(y[L + k]);
  double total = h2[0];
  for (std::size_t k = 1; k < L; ++k) total += 2.0 * h2[k];
  double tail = total;
  tail -= h2[0];
  std::size_t k = 0;
  while (k + 1 < L && tail > tolerance * total) {
    ++k;
    tail -= 2.0 * h2[k];
  }
  return k;
}

std::vector<double> derivative(std::span<const double> x, double h) {
  const std::size_t n = x.size();
  if (n < 3) throw std::invalid_argument("derivative: needs at least 3 samples (got " + std::to_string(n) + ")");
  std::vector<double> d(n);
  const double k = 1.0 / (2.0 * h);
  for (std::size_t i = 1; i + 1 < n; ++i) d[i] = (x[i + 1] - x[i - 1]) * k;
  d[0] = (-3.0 * x[0] + 4.0 * x[1] - x[2]) * k;
  d[n - 1] = (3.0 * x[n - 1] - 4.0 * x[n - 2] + x[n - 3]) * k;
  return d;
}

std::vector<double> second_derivative(std::span<const double> x, double h) {
  const std::size_t n = x.size();
  if (n < 4) throw std::invalid_argument("second_derivative: needs at least 4 samples (got " + std::to_string(n) + ")");
  std::vector<double> d(n);
  const double k = 1.0 / (h * h);
  for (std::size_t i = 1; i + 1 < n; ++i) d[i] = (x[i + 1] - 2.0 * x[i] + x[i - 1]) * k;
  d[0] = (2.0 * x[0] - 5.0 * x[1] + 4.0 * x[2] - x[3]) * k;
  d[n - 1] = (2.0 * x[n - 1] - 5.0 * x[n - 2] + 4.0 * x[n - 3] - x[n - 4]) * k;
  return d;
}

double decimation_cutoff(int step, double sample_rate_hz) noexcept {
  return 0.8 * sample_rate_hz / (2.0 * static_cast<double>(step));
}

Decimator::Decimator(std::size_t size, int step, double sample_rate_hz, int filter_order, std::size_t edge)
    : size_(size), step_(step) {
  if (step < 1) throw std::invalid_argument("preprocessing.decimation: must be >= 1 (got " + std::to_string(step) + ")");
  if (step > 1) {
    filter_ = butterworth_lowpass(filter_order, decimation_cutoff(step, sample_rate_hz), sample_rate_hz);
    halfwidth_ = filtfilt_halfwidth(filter_);
  }
  edge += halfwidth_;
  if (size < 2 * edge + 1)
    throw std::invalid_argument("log: too few rows (" + std::to_string(size) + ") for the filters, which need " +
                                std::to_string(2 * edge + 1) + " (lower preprocessing.decimation or raise cutoff_hz)");
  for (std::size_t i = edge; i + edge < size; i += static_cast<std::size_t>(step)) rows_.push_back(i);
}

std::vector<double> Decimator::apply(std::span<const double> x) const {
  if (x.size() != size_)
    throw std::invalid_argument("Decimator: column of " + std::to_string(x.size()) + " rows, expected " +
                                std::to_string(size_));
  std::vector<double> out(rows_.size());
  if (step_ == 1) {
    for (std::size_t j = 0; j < rows_.size(); ++j) out[j] = x[rows_[j]];
    return out;
  }
  // The padded filtfilt in a buffer kept per thread (the identification calls this for every trial
  // of its nonlinear parameters), sampled at the rows directly.
  thread_local std::vector<double> y;
  const std::size_t pad = padding(filter_, halfwidth_, size_);
  filtfilt_padded(filter_, x, pad, y);
  for (std::size_t j = 0; j < rows_.size(); ++j) out[j] = y[pad + rows_[j]];
  return out;
}

}  // namespace lash::identify
