#include "preprocessing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lash::identify::detail {
namespace {

/// Sample intervals may differ from their mean by this fraction (the log reader is stricter).
constexpr double kSamplingTolerance = 0.05;
/// Automatic position cutoff: fs / 20, at most this [Hz].
constexpr double kMaxAutomaticCutoff = 50.0;
/// Automatic velocity threshold: this fraction of the 99th-percentile speed, or this many velocity
/// noise standard deviations, whichever is larger.
constexpr double kThresholdSpeedFraction = 0.01;
constexpr double kThresholdNoiseMultiple = 5.0;
/// Weight of the filters' impulse responses left outside the dilation of the excluded rows.
constexpr double kDilationTolerance = 1e-2;

void check_signal(const std::vector<double>& x, std::size_t n, const char* name) {
  if (x.size() != n)
    throw std::invalid_argument(std::string("log: ") + name + " has " + std::to_string(x.size()) +
                                " samples, time has " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(x[i]))
      throw std::invalid_argument(std::string("log: sample ") + std::to_string(i) + ": " + name + " is not finite");
}

void check_log(const Log& log, Encoders enc) {
  const std::size_t n = log.size();
  if (n < 16) throw std::invalid_argument("log: too few samples (" + std::to_string(n) + "; at least 16)");
  check_signal(log.t, n, "time");
  check_signal(log.motor_position, n, "motor_position");
  check_signal(log.torque, n, "torque");
  if (enc == Encoders::motor_and_load) {
    if (!log.has_load())
      throw std::invalid_argument("log: the two-mass model needs load_position (a load encoder); the log has none");
    check_signal(log.load_position, n, "load_position");
  }
  const double Ts = log.sample_period();
  for (std::size_t i = 1; i < n; ++i) {
    const double dt = log.t[i] - log.t[i - 1];
    if (!(dt > 0.0))
      throw std::invalid_argument("log: sample " + std::to_string(i) + ": time " + number(log.t[i]) +
                                  " s does not increase (previous " + number(log.t[i - 1]) + " s)");
    if (std::fabs(dt - Ts) > kSamplingTolerance * Ts)
      throw std::invalid_argument("log: sample " + std::to_string(i) + ": interval " + number(dt) +
                                  " s differs from the mean " + number(Ts) + " s by more than 5 % (irregular sampling)");
  }
}

Preprocessing resolve(const Preprocessing& p, double fs) {
  if (!std::isfinite(p.cutoff_hz) || p.cutoff_hz < 0.0)
    throw std::invalid_argument("preprocessing.cutoff_hz: must be >= 0 (0 = automatic) (got " + number(p.cutoff_hz) + ")");
  if (p.decimation < 0)
    throw std::invalid_argument("preprocessing.decimation: must be >= 0 (0 = automatic) (got " +
                                std::to_string(p.decimation) + ")");
  if (!std::isfinite(p.velocity_threshold) || p.velocity_threshold < 0.0)
    throw std::invalid_argument("preprocessing.velocity_threshold: must be >= 0 (0 = automatic) (got " +
                                number(p.velocity_threshold) + ")");
  Preprocessing r = p;
  if (r.cutoff_hz == 0.0) r.cutoff_hz = std::min(fs / 20.0, kMaxAutomaticCutoff);
  // Automatic decimation: the decimation filter's cutoff 0.8 fs / (2 n) at or just above half the
  // position cutoff, where the position filter is still flat (|H|^2 > 0.996 for order 4).
  if (r.decimation == 0) r.decimation = std::max(1, static_cast<int>(std::floor(0.8 * fs / r.cutoff_hz)));
  return r;
}

Channel make_channel(const std::vector<double>& raw, const LowPass& f, double Ts, double velocity_gain,
                     std::size_t edge) {
  Channel c;
  c.position = filtfilt(f, raw);
  c.velocity = derivative(c.position, Ts);
  c.acceleration = second_derivative(c.position, Ts);
  const std::size_t n = raw.size();
  double s2 = 0.0;
  std::size_t m = 0;
  std::vector<double> speed;
  speed.reserve(n);
  for (std::size_t i = edge; i + edge < n; ++i) {
    const double d = raw[i] - c.position[i];
    s2 += d * d;
    ++m;
    speed.push_back(std::fabs(c.velocity[i]));
  }
  c.noise_std = m > 0 ? std::sqrt(s2 / static_cast<double>(m)) : 0.0;
  c.velocity_noise_std = c.noise_std * velocity_gain;
  if (!speed.empty()) {
    const std::size_t k = static_cast<std::size_t>(0.99 * static_cast<double>(speed.size() - 1));
    std::nth_element(speed.begin(), speed.begin() + static_cast<std::ptrdiff_t>(k), speed.end());
    c.speed_p99 = speed[k];
  }
  return c;
}

void check_motion(const Channel& c, const char* name) {
  if (!(c.speed_p99 > kThresholdNoiseMultiple * c.velocity_noise_std) || !(c.speed_p99 > 0.0))
    throw std::invalid_argument(std::string("log: no motion: the ") + name +
                                " velocity (99th percentile " + number(c.speed_p99) +
                                ") does not rise above its noise level (" + number(c.velocity_noise_std) + ")");
}

Prepared build(const Log& log, const Preprocessing& r, Encoders enc, bool resolve_threshold) {
  const std::size_t n = log.size();
  const double Ts = log.sample_period();
  const double fs = 1.0 / Ts;
  Prepared p;
  p.settings = r;
  p.sample_period = Ts;
  p.t = log.t;
  p.position_filter = butterworth_lowpass(r.filter_order, r.cutoff_hz, fs);
  p.position_halfwidth = filtfilt_halfwidth(p.position_filter);
  const std::size_t edge = p.position_halfwidth + 2;
  if (n < 4 * edge + 8)
    throw std::invalid_argument("log: too few samples (" + std::to_string(n) + ") for the position filter at " +
                                number(r.cutoff_hz) + " Hz, which needs at least " + std::to_string(4 * edge + 8) +
                                " (raise preprocessing.cutoff_hz or use a longer log)");
  // Velocity noise gain of the whole chain (filtfilt then central difference) for white position noise.
  double velocity_gain = 0.0;
  {
    std::vector<double> imp(4 * p.position_halfwidth + 9, 0.0);
    imp[imp.size() / 2] = 1.0;
    const std::vector<double> h = derivative(filtfilt(p.position_filter, imp), Ts);
    for (double v : h) velocity_gain += v * v;
    velocity_gain = std::sqrt(velocity_gain);
  }
  p.motor = make_channel(log.motor_position, p.position_filter, Ts, velocity_gain, edge);
  if (enc == Encoders::motor_and_load) p.load = make_channel(log.load_position, p.position_filter, Ts, velocity_gain, edge);
  p.torque = log.torque;
  if (r.torque_zero_order_hold)
    for (std::size_t i = n - 1; i > 0; --i) p.torque[i] = 0.5 * (log.torque[i] + log.torque[i - 1]);
  p.decimator = Decimator(n, r.decimation, fs, r.filter_order, edge);
  // The dilation counts the filters' responses down to 1 % of their weight: a row the friction model
  // cannot describe is off by at most twice the Coulomb level, so its trace on the neighbours beyond
  // is below 2 % of that for a few such rows.
  p.dilation = filtfilt_halfwidth(p.position_filter, kDilationTolerance) +
               (r.decimation > 1 ? filtfilt_halfwidth(p.decimator.filter(), kDilationTolerance) : 0);
  check_motion(p.motor, "motor");
  if (enc == Encoders::motor_and_load) check_motion(p.load, "load");
  if (resolve_threshold && p.settings.velocity_threshold == 0.0) {
    const Channel& c = enc == Encoders::motor_and_load ? p.load : p.motor;
    p.settings.velocity_threshold =
        std::max(kThresholdSpeedFraction * c.speed_p99, kThresholdNoiseMultiple * c.velocity_noise_std);
  }
  return p;
}

}  // namespace


void require_rows(std::size_t have, std::size_t needed, const std::string& what) {
  if (have < needed)
    throw std::invalid_argument("log: too few rows after preprocessing for " + what + ": " + std::to_string(have) +
                                " (needs at least " + std::to_string(needed) +
                                "; a longer log, more motion above the velocity threshold, or a smaller decimation)");
}

std::vector<double> Prepared::at_rows(std::span<const double> x) const {
  const auto& r = rows();
  std::vector<double> out(r.size());
  for (std::size_t j = 0; j < r.size(); ++j) out[j] = x[r[j]];
  return out;
}

std::vector<char> Prepared::moving_rows(std::span<const double> velocity, double threshold) const {
  const std::size_t n = velocity.size();
  std::vector<std::size_t> slow(n + 1, 0);  // slow[k] = number of samples below the threshold in [0, k)
  for (std::size_t i = 0; i < n; ++i) slow[i + 1] = slow[i] + (std::fabs(velocity[i]) < threshold ? 1u : 0u);
  const auto& r = rows();
  std::vector<char> ok(r.size());
  for (std::size_t j = 0; j < r.size(); ++j) {
    const std::size_t lo = r[j] > dilation ? r[j] - dilation : 0;
    const std::size_t hi = std::min(n, r[j] + dilation + 1);
    ok[j] = slow[hi] == slow[lo] ? 1 : 0;
  }
  return ok;
}

Prepared prepare(const Log& log, const Preprocessing& settings, Encoders encoders) {
  check_log(log, encoders);
  return build(log, resolve(settings, 1.0 / log.sample_period()), encoders, true);
}

Prepared prepare_resolved(const Log& log, const Preprocessing& resolved, Encoders encoders) {
  check_log(log, encoders);
  if (!(resolved.cutoff_hz > 0.0) || resolved.decimation < 1 || !(resolved.velocity_threshold > 0.0))
    throw std::invalid_argument("identification: its preprocessing settings are not resolved (cutoff " +
                                number(resolved.cutoff_hz) + " Hz, decimation " + std::to_string(resolved.decimation) +
                                ", velocity threshold " + number(resolved.velocity_threshold) + ")");
  return build(log, resolved, encoders, false);
}

}  // namespace lash::identify::detail
