#pragma once
// Text and JSON renderings of a Routh-Hurwitz assessment, shared by `lash routh` and `lash stability`.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "lash/analysis/polynomial.hpp"
#include "lash/analysis/routh.hpp"

namespace lash::cli {

/// JSON of a polynomial's stability assessment (docs/stability.md, "routh object").
nlohmann::json routh_json(const analysis::Polynomial& P, const analysis::StabilityAssessment& a);

/// Text: Routh array, events, counts, verdict, roots; `indent` prefixes every line.
void print_routh(std::ostream& os, const analysis::Polynomial& P, const analysis::StabilityAssessment& a,
                 const std::string& indent = "");

}  // namespace lash::cli
