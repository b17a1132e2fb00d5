#pragma once
// Signal processing for identification from logs (docs/identification.md, "Preprocessing"):
//   butterworth_lowpass()  digital Butterworth low-pass of order n by the bilinear transform with the
//                          cutoff pre-warped, Omega_c = 2 fs tan(pi fc / fs), so that |H(fc)| = 1/sqrt(2)
//                          exactly; zeros at z = -1, DC gain 1; as second-order sections.
//   filter()               one-way (causal) filtering, direct form II transposed, zero initial state.
//   filtfilt()             zero-phase filtering: forward, then backward over the reversed output. The
//                          signal is extended at each end by its odd reflection (2 x_0 - x_k, as
//                          MATLAB/SciPy filtfilt) and every section starts in the steady state of the
//                          first value, so that a ramp passes the ends without a transient. Amplitude
//                          response |H|^2, phase 0.
//   derivative(), second_derivative()  central differences (x_k+1 - x_k-1)/(2h), (x_k+1 - 2 x_k + x_k-1)/h^2,
//                          O(h^2); second-order one-sided formulas at the two ends.
//   Decimator              parallel decimation: the same zero-phase low-pass (cutoff 0.8 fs / (2 n), the
//                          usual anti-aliasing margin) applied to every column, then every n-th row kept
//                          between the edge rows that the filters leave unsettled. Because the filter is
//                          linear and the same for the regressor columns and the torque, a row relation
//                          tau = W theta holds on the decimated rows with the same theta.
// Units: fs, fc [Hz]; h [s]. Throws std::invalid_argument naming the argument for bad settings.
#include <complex>
#include <cstddef>
#include <span>
#include <vector>

namespace lash::identify {

/// One second-order section y/x = (b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2).
struct Biquad {
  double b0 = 1.0, b1 = 0.0, b2 = 0.0, a1 = 0.0, a2 = 0.0;
};

/// A digital low-pass as a cascade of second-order sections (a first-order one has b2 = a2 = 0).
struct LowPass {
  std::vector<Biquad> sections;
  int order = 0;
  double cutoff_hz = 0.0;
  double sample_rate_hz = 0.0;

  /// One-way frequency response H(e^{j 2 pi f / fs}) at f [Hz].
  std::complex<double> response(double f_hz) const noexcept;
};

/// Butterworth low-pass of `order` (1..12) with cutoff 0 < cutoff_hz < sample_rate_hz / 2.
LowPass butterworth_lowpass(int order, double cutoff_hz, double sample_rate_hz);

/// One-way filtering from a zero state (for the response of the design; the identification uses filtfilt).
std::vector<double> filter(const LowPass& f, std::span<const double> x);

/// Zero-phase filtering with odd-reflection padding (needs x.size() >= 2).
std::vector<double> filtfilt(const LowPass& f, std::span<const double> x);

/// Half-length of filtfilt's impulse response [samples]: beyond it the response carries less than
/// `tolerance` of its total absolute weight. Rows closer than this to an end of the log, or to a row
/// where the model does not hold, are affected by it.
std::size_t filtfilt_halfwidth(const LowPass& f, double tolerance = 1e-3);

/// Central-difference first derivative with step h [s] (needs x.size() >= 3).
std::vector<double> derivative(std::span<const double> x, double h);
/// Central-difference second derivative with step h [s] (needs x.size() >= 4).
std::vector<double> second_derivative(std::span<const double> x, double h);

/// Cutoff of the parallel-decimation filter for decimation step n at sample rate fs: 0.8 fs / (2 n) [Hz].
double decimation_cutoff(int step, double sample_rate_hz) noexcept;

/// Parallel decimation of the columns of one regression.
class Decimator {
 public:
  Decimator() = default;
  /// Rows of a signal of `size` samples: every `step`-th row from e to size - 1 - e, where
  /// e = edge (the rows the caller's own filtering leaves unsettled at each end) + the halfwidth of
  /// the decimation filter. step 1 keeps every row and filters nothing. Throws when no row is left.
  Decimator(std::size_t size, int step, double sample_rate_hz, int filter_order, std::size_t edge);

  int step() const noexcept { return step_; }
  /// Original indices of the kept rows.
  const std::vector<std::size_t>& rows() const noexcept { return rows_; }
  /// The decimation filter (meaningful when step() > 1).
  const LowPass& filter() const noexcept { return filter_; }
  /// filtfilt halfwidth of the decimation filter [samples] (0 for step 1).
  std::size_t halfwidth() const noexcept { return halfwidth_; }
  /// The column filtered (step > 1) and sampled at rows(). x.size() must be the size given.
  std::vector<double> apply(std::span<const double> x) const;

 private:
  std::size_t size_ = 0;
  int step_ = 1;
  LowPass filter_{};
  std::size_t halfwidth_ = 0;
  std::vector<std::size_t> rows_;
};

}  // namespace lash::identify
