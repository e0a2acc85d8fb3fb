// Chi-square goodness-of-fit helpers for the statistical tests: the statistic and its
// p-value, the regularised upper incomplete gamma function Q(dof/2, chi2/2).
#pragma once
#include <cmath>
#include <vector>

namespace ocular::test {

// Series for P(a, x) when x < a + 1, Lentz continued fraction for Q(a, x) otherwise.
inline double upper_incomplete_gamma_q(double a, double x) {
  if (x <= 0.0) return 1.0;
  const double log_prefactor = a * std::log(x) - x - std::lgamma(a);
  if (x < a + 1.0) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 10000; ++n) {
      term *= x / (a + n);
      sum += term;
      if (std::fabs(term) < std::fabs(sum) * 1e-16) break;
    }
    return 1.0 - sum * std::exp(log_prefactor);
  }
  const double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int n = 1; n < 10000; ++n) {
    const double an = -n * (n - a);
    b += 2.0;
    d = an * d + b;
    if (std::fabs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1.0) < 1e-16) break;
  }
  return std::exp(log_prefactor) * h;
}

inline double chi_square_p_value(double chi2, int dof) { return upper_incomplete_gamma_q(0.5 * dof, 0.5 * chi2); }

inline double chi_square(const std::vector<double>& observed, double expected_each) {
  double chi2 = 0.0;
  for (double o : observed) chi2 += (o - expected_each) * (o - expected_each) / expected_each;
  return chi2;
}

}  // namespace ocular::test
