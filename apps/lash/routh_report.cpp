// Text and JSON renderings of a Routh-Hurwitz assessment (lash routh, lash stability).
#include "routh_report.hpp"

#include <cstdio>
#include <stdexcept>

#include "format.hpp"

namespace lash::cli {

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
    j["scaling"] = {{"coefficient_exponent", r.coefficient_exponent}, {"variable_exponent", r.variable_exponent}};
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
    j["scaling"] = {{"coefficient_exponent", 0}, {"variable_exponent", 0}};
    j["shifts"] = json::array();
    j["table"] = json::array();
    j["events"] = json::array();
    j["auxiliary_polynomials"] = json::array();
    j["sign_changes"] = 0;
    j["repeated_imaginary"] = false;
    j["imaginary_roots"] = json::array();
  }
  try {
    const auto roots = P.roots();
    const auto ec = analysis::count_roots(roots, 1e-9);
    j["roots"] = complex_list_json(roots);
    j["eigen_counts"] = {{"rhp", ec.rhp}, {"imag", ec.imag}, {"lhp", ec.lhp}};
    j["max_real_part"] = io::json_number(analysis::max_real_part(roots));
  } catch (const std::range_error&) {  // roots outside the range of double: no cross-check
    j["roots"] = nullptr;
    j["eigen_counts"] = nullptr;
    j["max_real_part"] = nullptr;
  }
  return j;
}

/// Text rendering: Routh array, events, counts, verdict, roots. `indent` prefixes every line.
void print_routh(std::ostream& os, const analysis::Polynomial& P, const analysis::StabilityAssessment& a,
                 const std::string& indent) {
  if (a.zero_roots > 0)
    os << indent << "root at p = 0 of multiplicity " << a.zero_roots << " (trailing zero coefficients); array of P / p^"
       << a.zero_roots << "\n";
  if (a.routh) {
    const analysis::RouthResult& r = *a.routh;
    if (r.coefficient_exponent != 0 || r.variable_exponent != 0)
      os << indent << "scaled (coefficients span too many decades for the array of P itself): array of Q(s) = 2^"
         << r.coefficient_exponent << " P(2^" << r.variable_exponent << " s), p = 2^" << r.variable_exponent
         << " s; same root counts; entry j of row s^m = 2^(" << r.coefficient_exponent << " + " << r.variable_exponent
         << " (m - 2j)) x entry of P's array\n";
    if (!r.shifts.empty()) {
      os << indent << "zero first-column element: array of " << (r.coefficient_exponent != 0 || r.variable_exponent != 0 ? "Q(s)" : "P(p)");
      for (double s : r.shifts) os << " (p + " << fmt_g(s) << ")";
      os << " = " << r.analysed.to_string() << "\n";
    }
    const bool scaled = r.coefficient_exponent != 0 || r.variable_exponent != 0;
    os << indent << "Routh array:\n";
    for (const auto& row : r.table) {
      char head[32];
      std::snprintf(head, sizeof head, "  %s^%-2d |", scaled ? "s" : "p", row.power);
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
  try {
    const auto roots = P.roots();
    os << indent << "roots (companion-matrix eigenvalues):\n";
    for (const auto& z : roots) os << indent << "  " << fmt_complex(z, 8) << "\n";
  } catch (const std::range_error&) {
    os << indent << "roots (companion-matrix eigenvalues): outside the range of double, not computed\n";
  }
}

}  // namespace lash::cli
