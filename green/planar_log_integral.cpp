#include "green/planar_log_integral.hpp"

#include <cmath>

namespace hydrobem::green {

double planar_log_integral(const FlatPanel& panel, const Vec3& point) {
  const Vec3 d = point - panel.origin;
  const Vec2 p(d.dot(panel.e1), d.dot(panel.e2));
  double sum = 0.0;
  for (int k = 0; k < panel.vertex_count; ++k) {
    const double len = panel.edge_length[k];
    if (len == 0.0) continue;
    const Vec2 a = panel.vertex[k] - p;
    const Vec2 b = panel.vertex[(k + 1) % panel.vertex_count] - p;
    const Vec2 e = (b - a) / len;
    const double h = (a.x() * b.y() - a.y() * b.x()) / len;  // signed: + for a counter-clockwise triangle
    if (std::abs(h) <= 1e-14 * panel.size) continue;         // p on this side's line: no area
    // The antiderivative of the header, at the side's ends t = a.e and t = b.e.
    const auto antiderivative = [h](double t) {
      return 0.5 * h * t * (0.5 * std::log(h * h + t * t) - 1.5) + 0.5 * h * h * std::atan(t / h);
    };
    sum += antiderivative(b.dot(e)) - antiderivative(a.dot(e));
  }
  return sum;
}

double planar_distance_integral(const FlatPanel& panel, const Vec3& point) {
  const Vec3 d = point - panel.origin;
  const Vec2 p(d.dot(panel.e1), d.dot(panel.e2));
  double sum = 0.0;
  for (int k = 0; k < panel.vertex_count; ++k) {
    const double len = panel.edge_length[k];
    if (len == 0.0) continue;
    const Vec2 a = panel.vertex[k] - p;
    const Vec2 b = panel.vertex[(k + 1) % panel.vertex_count] - p;
    const Vec2 e = (b - a) / len;
    const double h = (a.x() * b.y() - a.y() * b.x()) / len;  // signed, as in planar_log_integral
    if (std::abs(h) <= 1e-14 * panel.size) continue;
    const double abs_h = std::abs(h);
    const auto antiderivative = [h, abs_h](double t) {
      return h / 6.0 * (t * std::sqrt(h * h + t * t) + h * h * std::asinh(t / abs_h));
    };
    sum += antiderivative(b.dot(e)) - antiderivative(a.dot(e));
  }
  return sum;
}

}  // namespace hydrobem::green
