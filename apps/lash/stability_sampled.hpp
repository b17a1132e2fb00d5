#pragma once
// lash stability --sampled: the sampled-data loop (lash/analysis/sampled_loop.hpp) of a scenario's
// plant and controller as RealtimeCompensator runs it: z-plane eigenvalues, verdict, slowest mode,
// margins at the torque input, and with --out the frequency response (CSV), Bode and Nyquist figures.
#include <CLI/CLI.hpp>
#include <string>

#include "lash/analysis/error_system.hpp"
#include "lash/control/controller_params.hpp"
#include "lash/model/plant.hpp"
#include "lash/sim/sensors.hpp"

namespace lash::cli {

struct SampledOptions {
  bool enabled = false;
  double rate = 0.0;           ///< [Hz]; 0: the scenario's sample_rate, else 1000
  int delay = 1;               ///< computation delay [samples], added to sensors.delay_samples
  bool ideal_sensors = false;  ///< measured velocities (the simulator's ideal sampled loop)
  double velocity = 0.0;       ///< operating-point load velocity [rad/s]; 0: default
  bool no_figures = false;
  std::string out;             ///< set from stability's --out

  void add_to(CLI::App& sub) {
    sub.add_flag("--sampled", enabled, "sampled-data analysis: the loop as RealtimeCompensator runs it (docs/stability.md)");
    sub.add_option("--rate", rate, "with --sampled: controller rate [Hz] (default: the scenario's sample_rate, else 1000)")
        ->check(CLI::PositiveNumber);
    sub.add_option("--delay", delay, "with --sampled: computation delay [samples] (default 1), added to sensors.delay_samples")
        ->check(CLI::Range(0, 1000));
    sub.add_flag("--ideal-sensors", ideal_sensors,
                 "with --sampled: exact velocities (as lash simulate's ideal sensors) instead of the encoder estimators");
    sub.add_option("--velocity", velocity, "with --sampled: operating-point load velocity [rad/s] (default max(10 v_s, 1000 eps))")
        ->check(CLI::PositiveNumber);
    sub.add_flag("--no-figures", no_figures, "with --sampled --out: write the CSV and JSON only");
  }
};

struct SampledSetup {
  PlantParams<double> plant;
  ControllerParams<double> controller;
  sim::SensorParams sensors;
  double scenario_rate = 0.0;
  analysis::Side side = analysis::Side::positive;
  std::string source, preset, gains;
  std::string continuous_verdict;  ///< of the error system (40), for the report
};

/// Runs the analysis, prints text or JSON; returns the exit status (0, or 1 when a figure failed).
int run_sampled_stability(const SampledOptions& o, const SampledSetup& s, bool json);

}  // namespace lash::cli
