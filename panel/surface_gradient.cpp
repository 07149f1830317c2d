#include "panel/surface_gradient.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include <Eigen/Dense>

#include "core/error.hpp"

namespace hydrobem::panel {
namespace {

using Vec3 = Eigen::Vector3d;
constexpr int kMaxRings = 3;

// For every panel, the panels that share a corner with it (itself excluded). Corners match
// within 1e-6 of the body's extent (grid cells of that size, the 27 around a corner searched).
std::vector<std::vector<std::size_t>> corner_neighbours(const SurfacePanels& p) {
  const std::size_t n = p.centroid.size();
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const auto& c : p.corners) {
    for (const Vec3& v : c) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  }
  const double tolerance = 1e-6 * std::max((hi - lo).norm(), 1e-3);
  using Key = std::array<long long, 3>;
  const auto key = [&](const Vec3& v) {
    return Key{std::llround(v.x() / tolerance), std::llround(v.y() / tolerance),
               std::llround(v.z() / tolerance)};
  };
  std::map<Key, std::vector<std::size_t>> cells;
  for (std::size_t k = 0; k < n; ++k) {
    for (const Vec3& v : p.corners[k]) cells[key(v)].push_back(k);
  }
  std::vector<std::vector<std::size_t>> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    for (const Vec3& v : p.corners[k]) {
      const Key c = key(v);
      for (long long dx = -1; dx <= 1; ++dx) {
        for (long long dy = -1; dy <= 1; ++dy) {
          for (long long dz = -1; dz <= 1; ++dz) {
            const auto it = cells.find(Key{c[0] + dx, c[1] + dy, c[2] + dz});
            if (it == cells.end()) continue;
            for (std::size_t g : it->second) {
              if (g != k) out[k].push_back(g);
            }
          }
        }
      }
    }
    std::sort(out[k].begin(), out[k].end());
    out[k].erase(std::unique(out[k].begin(), out[k].end()), out[k].end());
  }
  return out;
}

}  // namespace

SurfaceGradient::SurfaceGradient(const SurfacePanels& p, double min_cosine, int min_stencil) {
  if (min_stencil < 3) {
    throw InputError("", 0, "min_stencil",
                     std::to_string(min_stencil) + ": a plane fit needs at least 3 panels");
  }
  if (!(min_cosine > -1.0 && min_cosine < 1.0)) {
    throw InputError("", 0, "min_cosine", std::to_string(min_cosine) + ": must lie in (-1, 1)");
  }
  const std::size_t n = p.centroid.size();
  const std::vector<std::vector<std::size_t>> adjacent = corner_neighbours(p);
  stencil_.resize(n);
  c1_.resize(n);
  c2_.resize(n);
  e1_.resize(n);
  e2_.resize(n);
  std::vector<int> ring(n, -1);  // ring of each panel in the current stencil (-1: not in it)
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3& normal = p.normal[k];
    // A tangent basis: the coordinate axis least aligned with n, projected.
    Vec3 axis = Vec3::Zero();
    Eigen::Index least;
    normal.cwiseAbs().minCoeff(&least);
    axis[least] = 1.0;
    const Vec3 e1 = (axis - axis.dot(normal) * normal).normalized();
    const Vec3 e2 = normal.cross(e1);
    e1_[k] = e1;
    e2_[k] = e2;
    // Grow the stencil over shared corners, same face only.
    std::vector<std::size_t>& s = stencil_[k];
    s.assign(1, k);
    ring[k] = 0;
    std::size_t frontier_begin = 0;
    for (int r = 1; r <= kMaxRings && static_cast<int>(s.size()) < min_stencil; ++r) {
      const std::size_t frontier_end = s.size();
      for (std::size_t i = frontier_begin; i < frontier_end; ++i) {
        for (std::size_t g : adjacent[s[i]]) {
          if (ring[g] < 0 && p.normal[g].dot(normal) >= min_cosine) {
            ring[g] = r;
            s.push_back(g);
          }
        }
      }
      frontier_begin = frontier_end;
    }
    for (std::size_t g : s) ring[g] = -1;

    const double h = p.size[k];
    const bool quadratic = s.size() >= 9;
    const Eigen::Index columns = quadratic ? 6 : 3;
    Eigen::MatrixXd V(static_cast<Eigen::Index>(s.size()), columns);
    Eigen::VectorXd w(static_cast<Eigen::Index>(s.size()));
    for (std::size_t i = 0; i < s.size(); ++i) {
      const Vec3 d = (p.centroid[s[i]] - p.centroid[k]) / h;  // in panel sizes
      const double t1 = d.dot(e1), t2 = d.dot(e2);
      const auto row = static_cast<Eigen::Index>(i);
      w[row] = 1.0 / std::sqrt(d.squaredNorm() + 0.25);  // sqrt of the weight 1 / (d^2 + 1/4)
      V(row, 0) = w[row];
      V(row, 1) = w[row] * t1;
      V(row, 2) = w[row] * t2;
      if (quadratic) {
        V(row, 3) = w[row] * t1 * t1;
        V(row, 4) = w[row] * t1 * t2;
        V(row, 5) = w[row] * t2 * t2;
      }
    }
    const Eigen::MatrixXd pinv = V.completeOrthogonalDecomposition().pseudoInverse();
    c1_[k] = pinv.row(1).transpose().cwiseProduct(w) / h;
    c2_[k] = pinv.row(2).transpose().cwiseProduct(w) / h;
  }
}

Eigen::Vector3cd SurfaceGradient::tangential(std::size_t k, const Eigen::VectorXcd& f) const {
  std::complex<double> g1{0.0, 0.0}, g2{0.0, 0.0};
  const std::vector<std::size_t>& s = stencil_[k];
  for (std::size_t i = 0; i < s.size(); ++i) {
    const std::complex<double> v = f[static_cast<Eigen::Index>(s[i])];
    g1 += c1_[k][static_cast<Eigen::Index>(i)] * v;
    g2 += c2_[k][static_cast<Eigen::Index>(i)] * v;
  }
  return e1_[k].cast<std::complex<double>>() * g1 + e2_[k].cast<std::complex<double>>() * g2;
}

}  // namespace hydrobem::panel
