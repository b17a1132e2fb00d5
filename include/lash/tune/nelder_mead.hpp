#pragma once
// Nelder-Mead simplex minimisation (derivative-free), deterministic: the standard coefficients
// (reflection 1, expansion 2, contraction 1/2, shrink 1/2), ties broken by vertex order, no
// randomness. Minimises f over R^n from x0 with initial simplex x0 + step e_i; stops after
// max_evaluations, or when the spread of f over the simplex is below f_tolerance (absolute) and its
// diameter below x_tolerance. Not real-time code.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <numeric>
#include <vector>

namespace lash::tune {

struct NelderMeadResult {
  std::vector<double> x;
  double f = 0.0;
  int evaluations = 0;
  int iterations = 0;
};

inline NelderMeadResult nelder_mead(const std::function<double(const std::vector<double>&)>& f, std::vector<double> x0,
                                    double step, int max_evaluations, double f_tolerance = 1e-6,
                                    double x_tolerance = 1e-4) {
  const std::size_t n = x0.size();
  std::vector<std::vector<double>> X(n + 1, x0);
  std::vector<double> F(n + 1);
  NelderMeadResult r;
  auto eval = [&](const std::vector<double>& x) {
    ++r.evaluations;
    const double v = f(x);
    return std::isfinite(v) ? v : 1e300;
  };
  for (std::size_t i = 0; i < n; ++i) X[i + 1][i] += step;
  for (std::size_t i = 0; i <= n; ++i) F[i] = eval(X[i]);
  std::vector<std::size_t> idx(n + 1);
  auto point = [&](const std::vector<double>& c, const std::vector<double>& w, double t) {
    std::vector<double> p(n);
    for (std::size_t k = 0; k < n; ++k) p[k] = c[k] + t * (w[k] - c[k]);
    return p;
  };
  while (r.evaluations < max_evaluations) {
    std::iota(idx.begin(), idx.end(), 0);
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return F[a] < F[b]; });
    std::vector<std::vector<double>> Xs(n + 1);
    std::vector<double> Fs(n + 1);
    for (std::size_t i = 0; i <= n; ++i) {
      Xs[i] = X[idx[i]];
      Fs[i] = F[idx[i]];
    }
    X = Xs;
    F = Fs;
    double diam = 0;
    for (std::size_t i = 1; i <= n; ++i)
      for (std::size_t k = 0; k < n; ++k) diam = std::max(diam, std::fabs(X[i][k] - X[0][k]));
    if (F[n] - F[0] < f_tolerance && diam < x_tolerance) break;
    ++r.iterations;
    std::vector<double> c(n, 0.0);  // centroid of the best n
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < n; ++k) c[k] += X[i][k] / static_cast<double>(n);
    const std::vector<double> xr = point(c, X[n], -1.0);
    const double fr = eval(xr);
    if (fr < F[0]) {
      const std::vector<double> xe = point(c, X[n], -2.0);
      const double fe = eval(xe);
      if (fe < fr) { X[n] = xe; F[n] = fe; } else { X[n] = xr; F[n] = fr; }
      continue;
    }
    if (fr < F[n - 1]) {
      X[n] = xr;
      F[n] = fr;
      continue;
    }
    const bool outside = fr < F[n];
    const std::vector<double> xc = outside ? point(c, xr, 0.5) : point(c, X[n], 0.5);
    const double fc = eval(xc);
    if (fc < (outside ? fr : F[n])) {
      X[n] = xc;
      F[n] = fc;
      continue;
    }
    for (std::size_t i = 1; i <= n; ++i) {  // shrink towards the best
      X[i] = point(X[0], X[i], 0.5);
      F[i] = eval(X[i]);
    }
  }
  const auto best = static_cast<std::size_t>(std::min_element(F.begin(), F.end()) - F.begin());
  r.x = X[best];
  r.f = F[best];
  return r;
}

}  // namespace lash::tune
