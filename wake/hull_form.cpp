#include "wake/hull_form.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace hydrobem::wake {
void HullForm::validate() const {
  require_option(length > 0.0 && std::isfinite(length), "length", length, "must be positive (m)");
  require_option(beam > 0.0 && std::isfinite(beam), "beam", beam, "must be positive (m)");
  require_option(draft > 0.0 && std::isfinite(draft), "draft", draft, "must be positive (m)");
  require_option(waterline_exponent >= 1.0 && std::isfinite(waterline_exponent), "waterline_exponent", waterline_exponent,
          "must be at least 1 (a finite entrance angle)");
  require_option(section_exponent > 0.0 && std::isfinite(section_exponent), "section_exponent", section_exponent,
          "must be positive");
}

double HullForm::block_coefficient() const {
  const double p = waterline_exponent, q = section_exponent;
  return p * q / ((p + 1.0) * (q + 1.0));
}

double HullForm::volume() const { return block_coefficient() * length * beam * draft; }

double HullForm::half_breadth(double x, double z) const {
  const double u = std::abs(2.0 * x / length), v = std::abs(z / draft);
  if (u > 1.0 || v > 1.0 || z > 0.0) return 0.0;
  return 0.5 * beam * (1.0 - std::pow(u, waterline_exponent)) * (1.0 - std::pow(v, section_exponent));
}

double HullForm::half_breadth_slope(double x, double z) const {
  const double u = std::abs(2.0 * x / length), v = std::abs(z / draft);
  if (u > 1.0 || v > 1.0 || z > 0.0 || u == 0.0) return 0.0;
  // d/dx [1 - |2x/L|^p] = -p |2x/L|^(p-1) sign(x) 2/L
  const double sign = x > 0.0 ? 1.0 : -1.0;
  return -0.5 * beam * waterline_exponent * std::pow(u, waterline_exponent - 1.0) * sign * 2.0 / length *
         (1.0 - std::pow(v, section_exponent));
}

double HullForm::section_area(double x) const {
  const double u = std::abs(2.0 * x / length);
  if (u > 1.0) return 0.0;
  const double q = section_exponent;
  return beam * draft * (1.0 - std::pow(u, waterline_exponent)) * q / (q + 1.0);
}

double HullForm::section_area_slope(double x) const {
  const double u = std::abs(2.0 * x / length);
  if (u > 1.0 || u == 0.0) return 0.0;
  const double q = section_exponent, sign = x > 0.0 ? 1.0 : -1.0;
  return -beam * draft * q / (q + 1.0) * waterline_exponent * std::pow(u, waterline_exponent - 1.0) * sign * 2.0 / length;
}

HullForm hull_from_block_coefficient(double length, double beam, double draft, double block_coefficient) {
  require_option(block_coefficient >= 0.25 && block_coefficient < 1.0, "block_coefficient", block_coefficient,
          "must lie in [0.25, 1) for the Wigley family with equal exponents >= 1");
  const double r = std::sqrt(block_coefficient);  // s / (s + 1)
  HullForm hull{length, beam, draft, r / (1.0 - r), r / (1.0 - r)};
  hull.validate();
  return hull;
}

double block_coefficient_from_mass(double mass, double density, double length, double beam, double draft) {
  require_option(mass > 0.0, "mass", mass, "must be positive (kg)");
  require_option(density > 0.0, "density", density, "must be positive (kg/m^3)");
  const double cb = mass / (density * length * beam * draft);
  require_option(cb >= 0.25 && cb < 1.0, "block_coefficient", cb,
          "(mass / (rho L B T)) must lie in [0.25, 1): check mass, length, beam and draft");
  return cb;
}

}  // namespace hydrobem::wake
