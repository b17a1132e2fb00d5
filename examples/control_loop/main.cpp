// A fixed-rate control loop driving a simulated bench through the API a hardware driver would use:
//
//     every 1 ms:  counts = driver.read_encoders();          // two incremental encoders
//                  m      = to_measurement(counts);           // counts -> rad, validity flags
//                  cmd    = compensator.step(m, reference);   // noexcept, no heap, bounded time
//                  driver.write_torque(cmd.U);                // always finite, |U| <= U_max
//
// The "driver" here is a simulated bench (lash::Plant integrated at 10 kHz by RK4, 4096 / 65536-count
// encoders, 100 N m amplifier limit); on hardware only the Bench class changes. The compensator runs in
// float, as it would on a Cortex-M4F. Scenario: the paper's experiment (docs/model.md §7.2), regulation from
// theta_s = -pi/2 to 0, with a 50 ms load-encoder dropout injected at t = 8 s to show the status path.
//
//   lash_control_loop [--seconds S] [--realtime]
//     --realtime  pace the loop on CLOCK_MONOTONIC (clock_nanosleep, absolute deadlines) and report
//                 the worst step() time and overruns; otherwise the loop runs as fast as it can.
// Prints a few lines and `static_error_rad=<value>`; exits 0 when the static error is below 0.05 rad
// and every command was finite.
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>

#include "lash/core/paper_constants.hpp"
#include "lash/control/presets.hpp"
#include "lash/realtime/compensator.hpp"
#include "lash/model/plant.hpp"
#include "lash/sim/sensors.hpp"

namespace {

constexpr double kPi = lash::pi;

/// What an encoder driver returns: raw counts and a validity flag per channel.
struct EncoderCounts {
  std::int64_t motor = 0, load = 0;
  bool motor_ok = true, load_ok = true;
};

/// The simulated bench behind a hardware-like driver interface.
class Bench {
 public:
  static constexpr double kMotorCpr = 4096, kLoadCpr = 65536;

  Bench() {
    p_.K = lash::paper::experiment::K;  // docs/model.md §7.2
    p_.backlash.j0 = lash::paper::experiment::j0;
    plant_ = lash::Plant<double>(p_);
    x_[lash::PlantIndex::theta_s] = lash::paper::experiment::theta_s0;
    x_[lash::PlantIndex::theta_e] = p_.N0 * x_[lash::PlantIndex::theta_s];
  }
  const lash::PlantParams<double>& params() const { return p_; }

  EncoderCounts read_encoders() const {
    EncoderCounts c;
    c.motor = static_cast<std::int64_t>(std::floor(x_[lash::PlantIndex::theta_e] / (2 * kPi) * kMotorCpr));
    c.load = static_cast<std::int64_t>(std::floor(x_[lash::PlantIndex::theta_s] / (2 * kPi) * kLoadCpr));
    c.load_ok = !(t_ >= 8.0 && t_ < 8.05);  // injected dropout
    return c;
  }
  void write_torque(double U) { U_ = lash::clamp_abs(U, 100.0); }  // the amplifier's limit
  /// Let the physics run for one control period (RK4 at 10 kHz).
  void advance(double Ts) {
    const int n = static_cast<int>(std::lround(Ts / 1e-4));
    const double h = Ts / n;
    for (int i = 0; i < n; ++i) {
      State k1, k2, k3, k4, y;
      plant_.derivatives(x_, U_, k1);
      for (int j = 0; j < 5; ++j) y[j] = x_[j] + 0.5 * h * k1[j];
      plant_.derivatives(y, U_, k2);
      for (int j = 0; j < 5; ++j) y[j] = x_[j] + 0.5 * h * k2[j];
      plant_.derivatives(y, U_, k3);
      for (int j = 0; j < 5; ++j) y[j] = x_[j] + h * k3[j];
      plant_.derivatives(y, U_, k4);
      for (int j = 0; j < 5; ++j) x_[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
    t_ += Ts;
  }
  double theta_s() const { return x_[lash::PlantIndex::theta_s]; }
  double time() const { return t_; }

 private:
  using State = lash::Plant<double>::State;
  lash::PlantParams<double> p_{};
  lash::Plant<double> plant_{};
  State x_{};
  double U_ = 0, t_ = 0;
};

/// Driver side: counts -> radians (what the compensator's Measurement expects).
lash::Measurement<float> to_measurement(const EncoderCounts& c) {
  lash::Measurement<float> m;
  m.theta_e = static_cast<float>(static_cast<double>(c.motor) * 2 * kPi / Bench::kMotorCpr);
  m.theta_s = static_cast<float>(static_cast<double>(c.load) * 2 * kPi / Bench::kLoadCpr);
  m.theta_e_valid = c.motor_ok;
  m.theta_s_valid = c.load_ok;
  return m;
}

double now_s() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 20.0;
  bool realtime = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--realtime")) realtime = true;
    else if (!std::strcmp(argv[i], "--seconds") && i + 1 < argc) seconds = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "usage: %s [--seconds S] [--realtime]\n", argv[0]);
      return 2;
    }
  }

  Bench bench;
  // Configure once (non-real-time): the paper's experimental gains (docs/model.md §7.2), 1 kHz.
  lash::RealtimeParams<float> p;
  lash::PlantParams<float> plant_f;  // the law's nominal model: the bench's K and j0
  lash::apply_paper_experiment(plant_f, p.law);
  p.sample_period = 1e-3f;
  p.motor_filter.bandwidth = 300.0f;
  p.load_filter.bandwidth = 300.0f;
  p.U_max = 100.0f;
  p.max_jump_e = 2.0f;   // rad per sample, on the innovation (reading - prediction): catches glitches
  p.max_jump_s = 0.05f;  // (lost counts, wrap errors), far above what the dynamics can do
  lash::RealtimeCompensator<float> comp;
  const lash::ConfigureResult cr = comp.configure(p);
  if (!cr.ok()) {
    char msg[256];
    cr.format(msg, sizeof msg);
    std::fprintf(stderr, "configure: %s\n", msg);
    return 2;
  }
  // Bumpless start on the first reading.
  comp.reset(to_measurement(bench.read_encoders()), lash::ReferenceSample<float>{});

  const double Ts = static_cast<double>(p.sample_period);
  const long n = std::lround(seconds / Ts);
  long status_count[7] = {};
  double worst_step = 0, err_sum = 0;
  long err_n = 0, overruns = 0;
  bool finite = true;
  timespec next{};
  clock_gettime(CLOCK_MONOTONIC, &next);
  std::printf("%8s %10s %10s %8s %8s  %s\n", "t [s]", "theta_s", "U [N m]", "j0_hat", "mu_hat", "status");
  lash::Command<float> cmd;  // owned by the loop, overwritten by every step()
  for (long k = 0; k < n; ++k) {
    const lash::ReferenceSample<float> ref{};  // theta_s^d = 0 (regulation)
    const double t0 = realtime ? now_s() : 0.0;
    const lash::Measurement<float> m = to_measurement(bench.read_encoders());
    comp.step(m, ref, cmd);  // writes every field of the loop's one Command (no per-sample construction)
    bench.write_torque(static_cast<double>(cmd.U));
    if (realtime) worst_step = std::fmax(worst_step, now_s() - t0);
    finite = finite && std::isfinite(cmd.U);
    ++status_count[static_cast<int>(cmd.status)];
    if (k % 2000 == 0 || (cmd.status == lash::CompensatorStatus::load_encoder_lost &&
                          status_count[static_cast<int>(cmd.status)] == 1))
      std::printf("%8.3f %10.5f %10.3f %8.4f %8.4f  %s\n", bench.time(), bench.theta_s(),
                  static_cast<double>(cmd.U), static_cast<double>(cmd.diag.law.j0_hat),
                  static_cast<double>(cmd.diag.law.mu_hat), lash::to_string(cmd.status));
    bench.advance(Ts);
    if (bench.time() > seconds - 2.0) {  // static error: mean |e_s| over the final 2 s
      err_sum += std::fabs(bench.theta_s());
      ++err_n;
    }
    if (realtime) {
      next.tv_nsec += static_cast<long>(Ts * 1e9);
      while (next.tv_nsec >= 1000000000L) {
        next.tv_nsec -= 1000000000L;
        ++next.tv_sec;
      }
      timespec cur{};
      clock_gettime(CLOCK_MONOTONIC, &cur);
      if (cur.tv_sec > next.tv_sec || (cur.tv_sec == next.tv_sec && cur.tv_nsec > next.tv_nsec)) ++overruns;
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
    }
  }
  const double static_error = err_n > 0 ? err_sum / static_cast<double>(err_n) : NAN;
  std::printf("samples=%ld ok=%ld saturated=%ld load_encoder_lost=%ld invalid=%ld\n", n, status_count[0],
              status_count[1], status_count[2], status_count[3] + status_count[4] + status_count[5]);
  if (realtime) std::printf("worst_step_us=%.2f overruns=%ld\n", worst_step * 1e6, overruns);
  std::printf("static_error_rad=%.6f\n", static_error);
  return (finite && static_error < 0.05) ? 0 : 1;
}
