#pragma once
// JSON numbers for the reports (metrics.json, run.json, identification.json, tune.json, compare.json,
// the CLI's --json): JSON has no NaN or infinity, so a non-finite value, or an empty optional, is null.
#include <cmath>
#include <optional>

#include <nlohmann/json.hpp>

namespace lash::io {

/// v, or null when v is not finite.
inline nlohmann::json json_number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

/// *v, or null when v is empty or not finite.
inline nlohmann::json json_number(const std::optional<double>& v) { return v ? json_number(*v) : nlohmann::json(nullptr); }

}  // namespace lash::io
