// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

namespace deroa::planner {

/// Arithmetic mean (0 for no values).
double mean(const std::vector<double>& x);

/// Sample variance with the n − 1 denominator (0 for fewer than two values). The paper's
/// tables give "mean ± variance"; we report this unbiased estimate.
double sampleVariance(const std::vector<double>& x);

/// Regularized incomplete beta function I_x(a, b) for a, b > 0, x ∈ [0, 1]: the continued
/// fraction of Numerical Recipes (3rd ed., §6.4, modified Lentz), using the symmetry
/// I_x(a, b) = 1 − I_{1−x}(b, a) where the fraction converges slowly.
double regularizedIncompleteBeta(double a, double b, double x);

/// Two-sided tail probability of Student's t distribution with ν > 0 degrees of freedom (ν may
/// be fractional): P(|T| ≥ |t|) = I_{ν/(ν+t²)}(ν/2, 1/2).
double studentTTwoSidedP(double t, double nu);

/// Welch's unequal-variances t-test of the means of two samples.
struct WelchResult {
  double t = 0.0;        ///< (mean_a − mean_b) / sqrt(s_a²/n_a + s_b²/n_b)
  double df = 0.0;       ///< Welch–Satterthwaite degrees of freedom
  double p_value = 1.0;  ///< two-sided
  bool valid = false;    ///< false when n < 2 in a sample (p = 1)
  /// Both samples without spread: the test is undefined (p is set to 0 or 1 by convention).
  bool no_variance = false;
};

/// Welch's t-test. When both variances are 0: p = 1 if the means are equal, else 0 (t = ±inf).
WelchResult welchTTest(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace deroa::planner
