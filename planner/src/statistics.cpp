// SPDX-License-Identifier: MIT
#include "deroa/planner/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace deroa::planner {

double mean(const std::vector<double>& x) {
  if (x.empty()) {
    return 0.0;
  }
  double s = 0.0;
  for (const double v : x) {
    s += v;
  }
  return s / static_cast<double>(x.size());
}

double sampleVariance(const std::vector<double>& x) {
  if (x.size() < 2) {
    return 0.0;
  }
  // Corrected two-pass algorithm (Chan, Golub & LeVeque 1983): the Σd term cancels the
  // rounding of the mean, so equal values give exactly 0.
  const double m = mean(x);
  double s = 0.0;
  double c = 0.0;
  for (const double v : x) {
    s += (v - m) * (v - m);
    c += v - m;
  }
  const double n = static_cast<double>(x.size());
  return std::max(0.0, (s - c * c / n) / (n - 1.0));
}

namespace {

/// Continued fraction for I_x(a, b) (Numerical Recipes betacf), modified Lentz.
double betaContinuedFraction(double a, double b, double x) {
  constexpr int kMaxIterations = 10000;
  constexpr double kEps = 1e-15;
  constexpr double kTiny = 1e-300;
  const double qab = a + b;
  const double qap = a + 1.0;
  const double qam = a - 1.0;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::abs(d) < kTiny) {
    d = kTiny;
  }
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= kMaxIterations; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) {
      d = kTiny;
    }
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) {
      c = kTiny;
    }
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) {
      d = kTiny;
    }
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) {
      c = kTiny;
    }
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < kEps) {
      break;
    }
  }
  return h;
}

}  // namespace

double regularizedIncompleteBeta(double a, double b, double x) {
  if (!(x > 0.0)) {
    return 0.0;
  }
  if (!(x < 1.0)) {
    return 1.0;
  }
  // ln of x^a (1−x)^b / B(a, b)
  const double ln_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(ln_front);
  if (x < (a + 1.0) / (a + b + 2.0)) {
    return front * betaContinuedFraction(a, b, x) / a;
  }
  return 1.0 - front * betaContinuedFraction(b, a, 1.0 - x) / b;
}

double studentTTwoSidedP(double t, double nu) {
  if (std::isinf(t)) {
    return 0.0;
  }
  const double x = nu / (nu + t * t);
  return std::clamp(regularizedIncompleteBeta(0.5 * nu, 0.5, x), 0.0, 1.0);
}

WelchResult welchTTest(const std::vector<double>& a, const std::vector<double>& b) {
  WelchResult r;
  if (a.size() < 2 || b.size() < 2) {
    return r;
  }
  r.valid = true;
  const double na = static_cast<double>(a.size());
  const double nb = static_cast<double>(b.size());
  const double va = sampleVariance(a) / na;
  const double vb = sampleVariance(b) / nb;
  const double diff = mean(a) - mean(b);
  const double se2 = va + vb;
  if (!(se2 > 0.0)) {
    r.no_variance = true;
    r.t = diff == 0.0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), diff);
    r.df = na + nb - 2.0;
    r.p_value = diff == 0.0 ? 1.0 : 0.0;
    return r;
  }
  r.t = diff / std::sqrt(se2);
  r.df = se2 * se2 / (va * va / (na - 1.0) + vb * vb / (nb - 1.0));
  r.p_value = studentTTwoSidedP(r.t, r.df);
  return r;
}

}  // namespace deroa::planner
