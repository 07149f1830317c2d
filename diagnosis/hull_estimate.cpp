#include "diagnosis/hull_estimate.hpp"

#include <cmath>
#include <limits>

namespace hydrobem::diagnosis {
namespace {

// L, B, T of the family member with exponent s for the given V, A_wp and I_L (hull_estimate.hpp).
MainDimensions member(double s, double volume, double area, double inertia) {
  MainDimensions d;
  d.length = std::sqrt(12.0 * (s + 3.0) * inertia / ((s + 1.0) * area));
  d.beam = area * (s + 1.0) / (s * d.length);
  d.block_coefficient = std::pow(s / (s + 1.0), 2);
  d.draft = volume / (d.block_coefficient * d.length * d.beam);
  return d;
}

}  // namespace

std::optional<MainDimensions> main_dimensions_from_hydrostatics(double mass, double rho, double g, double c33, double c55,
                                                               std::string& why_not) {
  if (!(mass > 0.0) || !(rho > 0.0) || !(g > 0.0)) {
    why_not = "no positive mass, density and gravity to estimate the hull from";
    return std::nullopt;
  }
  if (!(c33 > 0.0) || !(c55 > 0.0)) {
    why_not = "the tables' restoring has no positive C33 and C55 to estimate the hull's waterplane from";
    return std::nullopt;
  }
  const double volume = mass / rho, area = c33 / (rho * g), inertia = c55 / (rho * g);
  // The exponent whose B / T is nearest the assumed ratio, scanned over the family's range
  // (s from 1, Cb = 0.25, to 99, Cb = 0.98) on a fine logarithmic grid.
  std::optional<MainDimensions> best;
  double best_miss = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 2000; ++i) {
    const double s = std::exp(std::log(99.0) * i / 2000.0);
    const MainDimensions d = member(s, volume, area, inertia);
    const double miss = std::abs(std::log(d.beam / d.draft / kAssumedBeamToDraft));
    if (std::isfinite(miss) && miss < best_miss) best_miss = miss, best = d;
  }
  if (!best || !(best->length > 0.0)) {
    why_not = "no hull of the family has the tables' waterplane and the stated mass";
    return std::nullopt;
  }
  return best;
}

}  // namespace hydrobem::diagnosis
