// lash routh c_n ... c_0 [--json]
//
// Routh-Hurwitz analysis of any real polynomial given by its coefficients, highest power first:
// the Routh array (both special cases, lash/analysis/routh.hpp), root counts (right half-plane,
// imaginary axis, left half-plane), the verdict, and the roots from the companion matrix as a
// cross-check. JSON schema "lash.routh/1": docs/stability.md.
// Exit status: 0 analysed (whatever the verdict), 2 bad input (degree 0, a leading or trailing zero
// coefficient, a non-finite or unparsable coefficient).
//
// The text and JSON renderers of a Routh result defined here (lash::cli::routh_json,
// lash::cli::print_routh) are shared with cmd_stability.cpp.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "lash/analysis/routh.hpp"

namespace lash::cli {

nlohmann::json complex_list_json(const std::vector<std::complex<double>>& z) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& x : z) a.push_back({{"re", x.real()}, {"im", x.imag()}});
  return a;
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

/// JSON of a polynomial's stability assessment (see docs/stability.md, "routh object").
nlohmann::json routh_json(const analysis::Polynomial& P, const analysis::StabilityAssessment& a) {
  using nlohmann::json;
  json j;
  j["coefficients"] = P.descending();
  j["degree"] = P.degree();
  j["zero_roots"] = a.zero_roots;
  j["counts"] = {{"rhp", a.rhp}, {"imag", a.imag}, {"lhp", a.lhp}};
  j["verdict"] = analysis::to_string(a.verdict);
  if (a.routh) {
    const analysis::RouthResult& r = *a.routh;
    j["analysed_coefficients"] = r.analysed.descending();
    j["shifts"] = r.shifts;
    json rows = json::array();
    for (const auto& row : r.table) {
      const char* origin = row.origin == analysis::RouthRowOrigin::coefficients ? "coefficients"
                           : row.origin == analysis::RouthRowOrigin::computed   ? "computed"
                                                                                : "auxiliary_derivative";
      rows.push_back({{"power", row.power}, {"entries", row.entries}, {"origin", origin}, {"epsilon", row.epsilon}});
    }
    j["table"] = rows;
    json ev = json::array();
    for (const auto& e : r.events) ev.push_back({{"kind", analysis::to_string(e.kind)}, {"power", e.power}, {"value", e.value}});
    j["events"] = ev;
    json aux = json::array();
    for (const auto& A : r.auxiliary) aux.push_back(A.descending());
    j["auxiliary_polynomials"] = aux;
    j["sign_changes"] = r.sign_changes;
    j["repeated_imaginary"] = r.repeated_imaginary;
    j["imaginary_roots"] = complex_list_json(r.imaginary_roots);
  } else {
    j["analysed_coefficients"] = json::array();
    j["shifts"] = json::array();
    j["table"] = json::array();
    j["events"] = json::array();
    j["auxiliary_polynomials"] = json::array();
    j["sign_changes"] = 0;
    j["repeated_imaginary"] = false;
    j["imaginary_roots"] = json::array();
  }
  const auto roots = P.roots();
  const auto ec = analysis::count_roots(roots, 1e-9);
  j["roots"] = complex_list_json(roots);
  j["eigen_counts"] = {{"rhp", ec.rhp}, {"imag", ec.imag}, {"lhp", ec.lhp}};
  j["max_real_part"] = number_or_null(analysis::max_real_part(roots));
  return j;
}

std::string fmt_g(double v, int digits = 6) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

std::string fmt_complex(const std::complex<double>& z, int digits = 6) {
  if (z.imag() == 0.0) return fmt_g(z.real(), digits);
  return fmt_g(z.real(), digits) + (z.imag() < 0 ? " - " : " + ") + fmt_g(std::fabs(z.imag()), digits) + "j";
}

/// Text rendering: Routh array, events, counts, verdict, roots. `indent` prefixes every line.
void print_routh(std::ostream& os, const analysis::Polynomial& P, const analysis::StabilityAssessment& a,
                 const std::string& indent = "") {
  if (a.zero_roots > 0)
    os << indent << "root at p = 0 of multiplicity " << a.zero_roots << " (trailing zero coefficients); array of P / p^"
       << a.zero_roots << "\n";
  if (a.routh) {
    const analysis::RouthResult& r = *a.routh;
    if (!r.shifts.empty()) {
      os << indent << "zero first-column element: array of P(p)";
      for (double s : r.shifts) os << " (p + " << fmt_g(s) << ")";
      os << " = " << r.analysed.to_string() << "\n";
    }
    os << indent << "Routh array:\n";
    for (const auto& row : r.table) {
      char head[32];
      std::snprintf(head, sizeof head, "  p^%-2d |", row.power);
      os << indent << head;
      for (double x : row.entries) {
        char b[32];
        std::snprintf(b, sizeof b, " %13.6g", x);
        os << b;
      }
      if (row.origin == analysis::RouthRowOrigin::auxiliary_derivative) os << "   <- zero row: A'(p)";
      if (row.epsilon) os << "   <- zero first element: epsilon";
      os << "\n";
    }
    for (std::size_t i = 0; i < r.auxiliary.size(); ++i)
      os << indent << "auxiliary polynomial " << i + 1 << ": A(p) = " << r.auxiliary[i].to_string() << "\n";
    if (!r.imaginary_roots.empty()) {
      os << indent << "imaginary-axis roots:";
      for (const auto& z : r.imaginary_roots) os << "  " << fmt_complex(z);
      os << "\n";
    }
    os << indent << "sign changes in the first column: " << r.sign_changes << "\n";
    if (r.repeated_imaginary) os << indent << "repeated imaginary-axis roots\n";
  }
  os << indent << "roots: " << a.rhp << " in Re p > 0, " << a.imag << " on the imaginary axis, " << a.lhp
     << " in Re p < 0\n";
  os << indent << "verdict: " << analysis::to_string(a.verdict) << "\n";
  const auto roots = P.roots();
  os << indent << "roots (companion-matrix eigenvalues):\n";
  for (const auto& z : roots) os << indent << "  " << fmt_complex(z, 8) << "\n";
}

}  // namespace lash::cli

namespace {

struct RouthOptions {
  std::vector<std::string> coefficients;
  bool json = false;
};

double parse_coefficient(const std::string& s, std::size_t index) {
  const char* b = s.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(b, &end);
  if (end == b || *end != '\0')
    throw lash::cli::UsageError("coefficient " + std::to_string(index) + ": not a number (" + s + ")");
  if (!std::isfinite(v) || errno == ERANGE)
    throw lash::cli::UsageError("coefficient " + std::to_string(index) + ": must be finite (" + s + ")");
  return v;
}

int run_routh(const RouthOptions& o) {
  std::vector<double> c;
  for (std::size_t i = 0; i < o.coefficients.size(); ++i) c.push_back(parse_coefficient(o.coefficients[i], i));
  const auto P = lash::analysis::Polynomial::from_descending(c);
  try {
    lash::analysis::validate_for_routh(P);
  } catch (const std::invalid_argument& e) {
    throw lash::cli::UsageError(e.what());
  }
  const auto a = lash::analysis::assess_stability(P);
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

const lash::cli::Registrar reg{"routh", [](CLI::App& root) -> lash::cli::Runner {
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
  return [opts] { return run_routh(*opts); };
}};

}  // namespace
