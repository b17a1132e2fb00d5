// lash routh c_n ... c_0 [--json]
//
// Routh-Hurwitz analysis of any real polynomial given by its coefficients, highest power first:
// the Routh array (both special cases, lash/analysis/routh.hpp), root counts (right half-plane,
// imaginary axis, left half-plane), the verdict, and the roots from the companion matrix as a
// cross-check. JSON schema "lash.routh/1": docs/stability.md.
// Exit status: 0 analysed (whatever the verdict), 2 bad input (degree 0, a leading or trailing zero
// coefficient, a non-finite or unparsable coefficient).
#include <iostream>
#include <memory>
#include <stdexcept>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "lash/analysis/routh.hpp"
#include "lash/io/error.hpp"
#include "lash/io/polynomial_args.hpp"
#include "routh_report.hpp"

namespace {

struct RouthOptions {
  std::vector<std::string> coefficients;
  bool json = false;
};

int run_routh(const RouthOptions& o) {
  const auto P = lash::io::parse_polynomial(o.coefficients);  // ConfigError (exit status 2) naming the argument
  lash::analysis::StabilityAssessment a;
  try {
    a = lash::analysis::assess_stability(P);
  } catch (const std::invalid_argument& e) {  // coefficients beyond what double can analyse
    throw lash::io::ConfigError("coefficients", e.what(), "got " + P.to_string("p", 3));
  }
  if (o.json) {
    nlohmann::json out = {{"schema", "lash.routh/1"}};
    out.update(lash::cli::routh_json(P, a));
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << "P(p) = " << P.to_string() << "\n";
    lash::cli::print_routh(std::cout, P, a);
  }
  return 0;
}

}  // namespace

lash::cli::Command lash::cli::add_routh(CLI::App& root) {
  auto opts = std::make_shared<RouthOptions>();
  CLI::App* sub = root.add_subcommand("routh", "Routh-Hurwitz analysis of a polynomial c_n p^n + ... + c_0");
  sub->add_option("coefficients", opts->coefficients, "c_n ... c_0, highest power first (use -- before a negative first one)")
      ->required()
      ->expected(1, -1);
  sub->add_flag("--json", opts->json, "print JSON (schema lash.routh/1, docs/stability.md)");
  sub->footer(
      "Handles a zero first-column element (array of P(p)(p+a), exact; epsilon below a zero row) and a zero row\n"
      "(auxiliary polynomial: imaginary-axis roots). Exit status: 0 analysed, 2 bad input (degree 0, leading or\n"
      "trailing zero coefficient, non-finite coefficient).");
  return make_command(sub, opts, &run_routh);
}
