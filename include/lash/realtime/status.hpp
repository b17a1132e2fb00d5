#pragma once
// Outcome of one RealtimeCompensator::step() and the fault bits that say why a reading was rejected.
// Outcomes are results, not errors: step() never throws. C++17, no allocation.
#include <cstdint>

namespace lash {

/// Outcome of one step() (an outcome, not an error). Ordered by increasing severity.
enum class CompensatorStatus : std::uint8_t {
  ok = 0,                   ///< normal operation
  saturated = 1,            ///< |U| clipped to U_max; observers protected from wind-up
  load_encoder_lost = 2,    ///< load reading unusable this sample; `on_load_lost` policy applied
  invalid_measurement = 3,  ///< motor reading unusable; safe command `on_invalid`
  invalid_reference = 4,    ///< reference sample non-finite; safe command `on_invalid`
  numerical_fault = 5,      ///< the law produced a non-finite value; safe command, state not committed
  not_configured = 6        ///< configure() has not succeeded; U = 0
};

inline constexpr const char* to_string(CompensatorStatus s) noexcept {
  switch (s) {
    case CompensatorStatus::ok: return "ok";
    case CompensatorStatus::saturated: return "saturated";
    case CompensatorStatus::load_encoder_lost: return "load_encoder_lost";
    case CompensatorStatus::invalid_measurement: return "invalid_measurement";
    case CompensatorStatus::invalid_reference: return "invalid_reference";
    case CompensatorStatus::numerical_fault: return "numerical_fault";
    case CompensatorStatus::not_configured: return "not_configured";
  }
  return "?";
}

/// Fault bits in Diagnostics::faults (why a reading was rejected).
namespace fault {
constexpr std::uint16_t motor_flag = 1u << 0;         ///< theta_e_valid == false
constexpr std::uint16_t motor_nonfinite = 1u << 1;    ///< theta_e NaN/inf
constexpr std::uint16_t motor_jump = 1u << 2;         ///< |theta_e - last| > n max_jump_e
constexpr std::uint16_t load_flag = 1u << 3;
constexpr std::uint16_t load_nonfinite = 1u << 4;
constexpr std::uint16_t load_jump = 1u << 5;
constexpr std::uint16_t velocity_nonfinite = 1u << 6; ///< a supplied velocity was non-finite (estimate used)
constexpr std::uint16_t accel_nonfinite = 1u << 7;    ///< the supplied acceleration was non-finite (estimate used)
constexpr std::uint16_t reference_nonfinite = 1u << 8;
constexpr std::uint16_t output_nonfinite = 1u << 9;
constexpr std::uint16_t hold_expired = 1u << 10;      ///< hold lasted max_hold_samples: zero torque
constexpr std::uint16_t motor_resync = 1u << 11;      ///< motor estimator re-seeded after a gap (> 4 samples)
constexpr std::uint16_t load_resync = 1u << 12;       ///< load estimator re-seeded after a gap
}  // namespace fault

}  // namespace lash
