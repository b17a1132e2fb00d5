// lash/identify/signal_processing.hpp against closed forms: the Butterworth design (DC gain 1,
// -3 dB at the cutoff, the magnitude 1/sqrt(1 + (w_a/w_c)^2n) of the pre-warped prototype, SciPy's
// coefficients), zero phase and edge handling of filtfilt, O(h^2) central differences, and the
// linearity of the parallel decimation.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "lash/identify/signal_processing.hpp"

namespace {

using namespace lash::identify;
constexpr double kPi = std::numbers::pi;

TEST(IdentifySignal, ButterworthDcGainOneAndMinus3dBAtCutoff) {
  for (int order = 1; order <= 8; ++order) {
    for (double fc : {5.0, 50.0, 200.0, 450.0}) {
      const LowPass f = butterworth_lowpass(order, fc, 1000.0);
      EXPECT_EQ(static_cast<int>(f.sections.size()), (order + 1) / 2);
      EXPECT_NEAR(std::abs(f.response(0.0)), 1.0, 1e-12) << order << " " << fc;
      EXPECT_NEAR(std::abs(f.response(fc)), 1.0 / std::sqrt(2.0), 1e-10) << order << " " << fc;
      EXPECT_LT(std::abs(f.response(500.0)), 1e-12);  // zeros at z = -1 (Nyquist)
      // Butterworth magnitude at the pre-warped frequency: 1 / sqrt(1 + (tan(pi f/fs) / tan(pi fc/fs))^2n).
      for (double fr : {0.3, 0.7, 1.5}) {
        const double fq = std::min(fr * fc, 499.0);
        const double ratio = std::tan(kPi * fq / 1000.0) / std::tan(kPi * fc / 1000.0);
        EXPECT_NEAR(std::abs(f.response(fq)), 1.0 / std::sqrt(1.0 + std::pow(ratio, 2 * order)), 1e-10);
      }
    }
  }
}

TEST(IdentifySignal, ButterworthMatchesScipyCoefficients) {
  // scipy.signal.butter(2, 0.1): b = [0.02008337, 0.04016673, 0.02008337], a = [1, -1.56101808, 0.64135154].
  const LowPass f = butterworth_lowpass(2, 50.0, 1000.0);
  ASSERT_EQ(f.sections.size(), 1u);
  const Biquad& s = f.sections[0];
  EXPECT_NEAR(s.b0, 0.02008337, 1e-8);
  EXPECT_NEAR(s.b1, 0.04016673, 1e-8);
  EXPECT_NEAR(s.b2, 0.02008337, 1e-8);
  EXPECT_NEAR(s.a1, -1.56101808, 1e-8);
  EXPECT_NEAR(s.a2, 0.64135154, 1e-8);
}

TEST(IdentifySignal, OneWayFilterSettlesToTheDcGain) {
  const LowPass f = butterworth_lowpass(4, 20.0, 1000.0);
  const std::vector<double> y = filter(f, std::vector<double>(2000, 3.0));
  EXPECT_NEAR(y.back(), 3.0, 1e-12);
}

TEST(IdentifySignal, FiltfiltHasZeroPhaseAndSquaredMagnitude) {
  const double fs = 1000.0, fc = 40.0;
  const LowPass f = butterworth_lowpass(4, fc, fs);
  for (double fsig : {5.0, 20.0, 40.0}) {
    std::vector<double> x(4000);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(2 * kPi * fsig * i / fs + 0.3);
    const std::vector<double> y = filtfilt(f, x);
    const double g = std::norm(f.response(fsig));  // |H|^2, no phase
    double err = 0.0;
    for (std::size_t i = 500; i + 500 < x.size(); ++i) err = std::max(err, std::fabs(y[i] - g * x[i]));
    EXPECT_LT(err, 1e-9) << fsig;
  }
}

TEST(IdentifySignal, FiltfiltPassesAnAffineSignalThroughTheEnds) {
  const LowPass f = butterworth_lowpass(4, 10.0, 1000.0);
  std::vector<double> x(3000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 2.0 - 0.004 * static_cast<double>(i);
  const std::vector<double> y = filtfilt(f, x);
  // Odd reflection continues the line and the steady start removes the step: what is left is the
  // slope's start-up transient, decayed over the padding.
  const std::size_t hw = filtfilt_halfwidth(f);
  double err_end = 0.0, err_mid = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double e = std::fabs(y[i] - x[i]);
    double& bucket = (i < hw || i + hw >= x.size()) ? err_end : err_mid;
    bucket = std::max(bucket, e);
  }
  std::printf("affine: end error %.3g, interior %.3g (range 12)\n", err_end, err_mid);
  EXPECT_LT(err_end, 1e-6 * 12.0);
  EXPECT_LT(err_mid, 1e-9);
}

TEST(IdentifySignal, FiltfiltHalfwidthBoundsTheImpulseResponse) {
  const LowPass f = butterworth_lowpass(4, 25.0, 1000.0);
  const std::size_t hw = filtfilt_halfwidth(f, 1e-3);
  EXPECT_GT(hw, 20u);   // at least the cutoff period 40 samples / 2
  EXPECT_LT(hw, 400u);
  std::vector<double> x(4001, 0.0);
  x[2000] = 1.0;
  const std::vector<double> y = filtfilt(f, x);
  double total = 0.0, outside = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    total += std::fabs(y[i]);
    if (i + hw < 2000 || i > 2000 + hw) outside += std::fabs(y[i]);
  }
  EXPECT_LE(outside, 1e-3 * total);
  double sum = 0.0;
  for (double v : y) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-9);  // DC gain 1
}

TEST(IdentifySignal, CentralDifferencesAreSecondOrder) {
  auto errors = [](double h) {
    const std::size_t n = static_cast<std::size_t>(std::lround(2.0 / h)) + 1;
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = std::sin(3.0 * h * static_cast<double>(i));
    const std::vector<double> d = derivative(x, h), dd = second_derivative(x, h);
    double e1 = 0.0, e2 = 0.0, e1_end = 0.0, e2_end = 0.0;
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double t = h * static_cast<double>(i);
      e1 = std::max(e1, std::fabs(d[i] - 3.0 * std::cos(3.0 * t)));
      e2 = std::max(e2, std::fabs(dd[i] + 9.0 * std::sin(3.0 * t)));
    }
    e1_end = std::max(std::fabs(d[0] - 3.0), std::fabs(d[n - 1] - 3.0 * std::cos(3.0 * h * static_cast<double>(n - 1))));
    e2_end = std::fabs(dd[0]);
    return std::vector<double>{e1, e2, e1_end, e2_end};
  };
  const auto a = errors(1e-2), b = errors(5e-3);
  // Interior: exactly the leading terms h^2 f'''/6 and h^2 f''''/12: halving h divides by 4.
  EXPECT_NEAR(a[0] / b[0], 4.0, 0.05);
  EXPECT_NEAR(a[1] / b[1], 4.0, 0.05);
  EXPECT_NEAR(a[0], 1e-4 * 27.0 / 6.0, 2e-6);  // max |f'''| h^2 / 6, f = sin 3t
  // Ends: second order as well.
  EXPECT_GT(a[2] / b[2], 3.5);
  EXPECT_GT(a[3] / b[3], 3.5);
}

TEST(IdentifySignal, ParallelDecimationIsLinearAndKeepsEveryNthRow) {
  const double fs = 1000.0;
  const Decimator dec(5000, 10, fs, 4, 30);
  EXPECT_NEAR(dec.filter().cutoff_hz, 0.8 * fs / 20.0, 1e-12);
  const auto& r = dec.rows();
  ASSERT_GT(r.size(), 400u);
  EXPECT_EQ(r.front(), 30 + dec.halfwidth());
  for (std::size_t j = 1; j < r.size(); ++j) EXPECT_EQ(r[j] - r[j - 1], 10u);
  EXPECT_LE(r.back() + 30 + dec.halfwidth(), 4999u);
  std::vector<double> x(5000), y(5000), z(5000);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = std::sin(0.01 * i) + ((i % 7) == 0 ? 1.0 : 0.0);
    y[i] = std::cos(0.003 * i * i / 100.0);
    z[i] = 2.5 * x[i] - 0.5 * y[i];
  }
  const auto dx = dec.apply(x), dy = dec.apply(y), dz = dec.apply(z);
  for (std::size_t j = 0; j < dz.size(); ++j) ASSERT_NEAR(dz[j], 2.5 * dx[j] - 0.5 * dy[j], 1e-12);
  // A slow signal passes unchanged.
  std::vector<double> s(5000);
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = std::sin(2 * kPi * 0.5 * i / fs);
  const auto ds = dec.apply(s);
  for (std::size_t j = 0; j < ds.size(); ++j) ASSERT_NEAR(ds[j], s[r[j]], 1e-6);
}

TEST(IdentifySignal, BadSettingsNameTheArgument) {
  EXPECT_THROW(butterworth_lowpass(0, 10.0, 1000.0), std::invalid_argument);
  try {
    (void)butterworth_lowpass(4, 600.0, 1000.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cutoff_hz"), std::string::npos) << e.what();
  }
  try {
    (void)butterworth_lowpass(13, 10.0, 1000.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("filter_order"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Decimator(100, 0, 1000.0, 4, 0), std::invalid_argument);
  EXPECT_THROW(Decimator(50, 10, 1000.0, 4, 30), std::invalid_argument);  // nothing left
  EXPECT_THROW(derivative(std::vector<double>{1.0, 2.0}, 0.1), std::invalid_argument);
}

}  // namespace
