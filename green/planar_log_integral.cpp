#include "green/planar_log_integral.hpp"

#include <cmath>

namespace hydrobem::green {

namespace {

// Both integrals by the divergence theorem in the panel's plane: a sum over the sides of the
// antiderivative F(h, t) along each side (the header gives F), h the signed distance from p to
// the side's line (+ for a counter-clockwise triangle) and t the coordinate along it, taken at
// the side's ends t = a.e and t = b.e. A side on whose line p lies adds nothing (no area).
template <class Antiderivative>
double sum_over_sides(const FlatPanel& panel, const Vec3& point, Antiderivative antiderivative) {
  const Vec3 d = point - panel.origin;
  const Vec2 p(d.dot(panel.e1), d.dot(panel.e2));
  double sum = 0.0;
  for (int k = 0; k < panel.vertex_count; ++k) {
    const double len = panel.edge_length[k];
    if (len == 0.0) continue;
    const Vec2 a = panel.vertex[k] - p;
    const Vec2 b = panel.vertex[(k + 1) % panel.vertex_count] - p;
    const Vec2 e = (b - a) / len;
    const double h = (a.x() * b.y() - a.y() * b.x()) / len;
    if (std::abs(h) <= 1e-14 * panel.size) continue;
    sum += antiderivative(h, b.dot(e)) - antiderivative(h, a.dot(e));
  }
  return sum;
}

}  // namespace

double planar_log_integral(const FlatPanel& panel, const Vec3& point) {
  return sum_over_sides(panel, point, [](double h, double t) {
    return 0.5 * h * t * (0.5 * std::log(h * h + t * t) - 1.5) + 0.5 * h * h * std::atan(t / h);
  });
}

double planar_distance_integral(const FlatPanel& panel, const Vec3& point) {
  return sum_over_sides(panel, point, [](double h, double t) {
    return h / 6.0 * (t * std::sqrt(h * h + t * t) + h * h * std::asinh(t / std::abs(h)));
  });
}

}  // namespace hydrobem::green
