// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/fusion.hpp"

#include <cmath>
#include <sstream>
#include <utility>

#include "deroa/geometry/error.hpp"

namespace deroa::mapbuild {

void validateWeights(const FusionWeights& w, const std::string& source, Combine combine) {
  const std::pair<const char*, double> all[] = {
      {"road", w.road},       {"flatness", w.flatness},
      {"shelter", w.shelter}, {"vegetation", w.vegetation},
      {"history", w.history}, {"last_known", w.last_known},
      {"prior", w.prior}};
  double sum = 0.0;
  for (const auto& [name, value] : all) {
    if (!std::isfinite(value) || value < 0.0) {
      throw InputError(source, std::string("weights.") + name + " must be a number ≥ 0, found " +
                                   std::to_string(value));
    }
    sum += value;
  }
  if (combine == Combine::Sum && std::abs(sum - 1.0) > 1e-6) {
    std::ostringstream msg;
    msg << "weights must sum to 1 (Eq. 2), found road " << w.road << " + flatness " << w.flatness
        << " + shelter " << w.shelter << " + vegetation " << w.vegetation;
    if (w.history > 0.0) msg << " + history " << w.history;
    if (w.last_known > 0.0) msg << " + last_known " << w.last_known;
    if (w.prior > 0.0) msg << " + prior " << w.prior;
    msg << " = " << sum;
    throw InputError(source, msg.str());
  }
}

geometry::Raster<float> fuse(const Factors& f, const FusionWeights& w,
                             const geometry::Raster<std::uint8_t>& obstacle, Combine combine) {
  geometry::Raster<float> prior(f.road_buffer.spec());
  cv::Mat& p = prior.mat();
  if (combine == Combine::Sum) {
    cv::addWeighted(f.road_buffer.mat(), w.road, f.flatness.mat(), w.flatness, 0.0, p);
    cv::scaleAdd(f.shelter.mat(), w.shelter, p, p);
    cv::scaleAdd(f.vegetation.mat(), w.vegetation, p, p);
    if (w.history > 0.0) cv::scaleAdd(f.history.mat(), w.history, p, p);
    if (w.last_known > 0.0) cv::scaleAdd(f.last_known.mat(), w.last_known, p, p);
    if (w.prior > 0.0) cv::scaleAdd(f.prior_layer.mat(), w.prior, p, p);
    cv::min(p, 1.0, p);  // rounding only: the weights sum to 1 and the factors are in [0,1]
    p.setTo(0.0f, obstacle.mat());
    return prior;
  }
  // Independent pieces of evidence multiply: where (the other factors, Eq. 2 with their
  // weights renormalized), how far (the rings) and the prior layer. A weighted sum for "where"
  // keeps one factor at 0 (no road within 9 σ, a steep slope) from ruling a cell out.
  cv::Mat where(p.size(), CV_64F, cv::Scalar(0.0));
  cv::Mat term;
  double where_weight = 0.0;
  const std::pair<const geometry::Raster<float>*, double> where_factors[] = {
      {&f.road_buffer, w.road},
      {&f.flatness, w.flatness},
      {&f.shelter, w.shelter},
      {&f.vegetation, w.vegetation},
      {&f.history, w.history}};
  for (const auto& [factor, weight] : where_factors) {
    if (!(weight > 0.0)) continue;
    factor->mat().convertTo(term, CV_64F);
    cv::scaleAdd(term, weight, where, where);
    where_weight += weight;
  }
  cv::Mat product;
  if (where_weight > 0.0) {
    product = where * (1.0 / where_weight);
  } else {
    product = cv::Mat(p.size(), CV_64F, cv::Scalar(1.0));
  }
  const std::pair<const geometry::Raster<float>*, double> exponent_factors[] = {
      {&f.last_known, w.last_known}, {&f.prior_layer, w.prior}};
  for (const auto& [factor, exponent] : exponent_factors) {
    if (!(exponent > 0.0)) continue;
    factor->mat().convertTo(term, CV_64F);
    if (exponent != 1.0) cv::pow(term, exponent, term);
    product = product.mul(term);
  }
  product.setTo(0.0, obstacle.mat());
  double best = 0.0;
  cv::minMaxLoc(product, nullptr, &best);
  product.convertTo(p, CV_32F, best > 0.0 ? 1.0 / best : 0.0);
  return prior;
}

}  // namespace deroa::mapbuild
