#include "panel/influence_matrices.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <memory>
#include <optional>

#include "core/error.hpp"
#include "green/deep_water.hpp"
#include "green/deep_water_batch.hpp"
#include "green/finite_depth.hpp"
#include "green/finite_depth_limits.hpp"
#include "green/panel_quadrature.hpp"
#include "green/planar_log_integral.hpp"
#include "green/rankine_panel.hpp"
#include "panel/huge_pages.hpp"
#include "panel/wave_centroid_batch.hpp"

namespace hydrobem::panel {
namespace {

using Complex = std::complex<double>;
using Vec3 = Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;
// Coefficient of the lid strength in the lid rows (see the header: alpha = 4 pi).
constexpr double kLidDiagonal = 4.0 * kPi;

Vec3 reflect_about_free_surface(const Vec3& x) { return {x.x(), x.y(), -x.z()}; }

// S and D of one body panel at one field point, for the chosen Green function (a lid panel: its
// integral int G dS in S, D unused).
struct Influence {
  Complex S{0.0, 0.0};
  Complex D{0.0, 0.0};
};

// The deep-water kernel's point (X, Y) = (K R, -K v) at the field point x and the area centroid c
// of a panel, as the centroid rule samples it: R = |x - c| horizontally, v = min(z + zeta, 0).
std::array<double, 2> centroid_kernel_point(const Vec3& x, const Vec3& centroid, double K) {
  const double px = centroid.x() - x.x(), py = centroid.y() - x.y();
  const double R = std::sqrt(px * px + py * py), v = std::min(x.z() + centroid.z(), 0.0);
  return {K * R, -K * v};
}

// (G_wave, G_R, G_v) there: deep_water_wave_terms(R, v, K).
green::WaveTerms centroid_wave_terms(const Vec3& x, const Vec3& centroid, double K) {
  const auto [X, Y] = centroid_kernel_point(x, centroid, K);
  return green::deep_water_wave_terms(green::deep_water_kernel(X, Y), K);
}

// The influence of one column panel (body or lid) at one field point: the entry of the matrices
// before the symmetry classes are summed. Columns (and rows) number the body panels first, then
// the lid panels.
class InfluenceAssembler {
 public:
  InfluenceAssembler(const BoundarySurface& surface, const GreenFunctionChoice& green)
      : surface_(surface), green_(green) {
    quadrature_.tolerance = green.quadrature_tolerance;
    quadrature_.max_order = 10;
    image_sign_ = green.kind == GreenFunctionChoice::Kind::InfiniteFrequency ? -1.0 : 1.0;
    inv_K_ = 1.0 / green.K;
    // The centroid rule's relative error is about (size / d')^2 / 24: below the tolerance when
    // size / d' < sqrt(24 tolerance).
    wave_one_point_ratio_ = std::sqrt(24.0 * green.quadrature_tolerance);
    if (green.kind == GreenFunctionChoice::Kind::Wave && std::isfinite(green.depth)) {
      // Finite water depth uses the finite-depth Green function at every frequency. The deep-water
      // function is NOT a substitute at large K h: the sea-bed images act on the body's local
      // (non-wave) flow like a wall, an effect that falls only algebraically with h (for a
      // hemisphere of radius a heaving above a bottom at h = 3a, A33 is 1.5% above deep water at
      // K h = 9-11, about the (3/8)(a/h)^3 wall correction of a sphere's added mass), while the
      // waves' sensitivity to the bottom, exp(-2 k0 h), has long vanished.
      finite_.emplace(green.K, green.depth);
    }
    if (green.kind != GreenFunctionChoice::Kind::Wave && std::isfinite(green.depth)) {
      limit_.emplace(green.kind == GreenFunctionChoice::Kind::ZeroFrequency
                         ? green::FrequencyLimit::Zero
                         : green::FrequencyLimit::Infinite,
                     green.depth);
    }
  }

  // Influence of column panel b at the field point x (self = x is panel b's own centroid).
  Influence entry(std::size_t b, const Vec3& x, bool self) const {
    Influence e = rankine_entry(b, x, self);
    add_frequency_part(b, x, self, e);
    return e;
  }

  // The part of entry() that does not depend on the frequency, real: the Rankine potentials of a
  // body panel, 1/r + 1/r' (1/r - 1/r' in the infinite-frequency limit), and 2 (1/r) of a lid
  // panel's S (1/r = 1/r' on z = 0). What RankineInfluences keeps for every frequency.
  Influence rankine_entry(std::size_t b, const Vec3& x, bool self) const {
    const std::size_t nb = surface_.body.count();
    if (b >= nb) {
      const std::size_t l = b - nb;
      const double source = self ? green::rankine_self_influence(surface_.lid.flat[l]).source
                                 : rankine(surface_.lid, l, x).source;
      return {Complex(2.0 * source, 0.0), Complex(0.0, 0.0)};
    }
    // 1/r exactly near the panel, its quadrupole multipole beyond kExactRankineDistance sizes;
    // the free-surface image 1/r' as the integral at the point reflected about z = 0
    // (green/rankine_panel.hpp).
    const green::RankinePotentials direct =
        self ? to_potentials(green::rankine_self_influence(surface_.body.flat[b])) : rankine(b, x);
    const green::RankinePotentials image = image_rankine(b, x, direct);
    return {direct.source + image_sign_ * image.source, direct.dipole + image_sign_ * image.dipole};
  }

  // The rest of entry(), added to its Rankine part `e`: the wave part at a finite frequency, the
  // sea-bed terms of a finite-depth limit.
  void add_frequency_part(std::size_t b, const Vec3& x, bool self, Influence& e) const {
    const std::size_t nb = surface_.body.count();
    if (b < nb) {
      add_body_frequency_part(b, x, e);
    } else if (green_.kind == GreenFunctionChoice::Kind::Wave) {
      e.S += lid_wave_part(b - nb, x, self);
    }
  }

  // Whether the wave part of column panel b at the non-self field point x is the deep-water
  // centroid rule (the same tests as wave_part and lid_wave_part make).
  bool uses_centroid_rule(std::size_t b, const Vec3& x) const {
    if (green_.kind != GreenFunctionChoice::Kind::Wave || finite_) return false;
    const std::size_t nb = surface_.body.count();
    if (b < nb) {
      const double scale =
          std::min((reflect_about_free_surface(x) - surface_.body.centroid[b]).norm(), inv_K_);
      return surface_.body.size[b] / scale < 0.5;
    }
    return lid_wave_rule(b - nb, x) == LidWaveRule::Centroid;
  }

  // The kernel's point (X, Y) = (K R, -K v) of the wave terms the centroid rule of column panel
  // b samples at the field point x (centroid_wave_terms: deep_water_wave_terms(R, v, K)).
  std::array<double, 2> centroid_kernel_point(std::size_t b, const Vec3& x) const {
    const std::size_t nb = surface_.body.count();
    const PanelSet& set = b < nb ? surface_.body : surface_.lid;
    return panel::centroid_kernel_point(x, set.multipole[b < nb ? b : b - nb].centroid, green_.K);
  }

  // entry(b, x, false) in two parts, for a pair that uses_centroid_rule: its Rankine part
  // rankine_entry(b, x, false), and the centroid rule's inputs appended to `batch` (returns their
  // index; the wave terms are set there later). Once the batch is evaluated,
  // add_wave_part(b, batch, index, entry) gives entry() its bits.
  int add_centroid_rule(std::size_t b, const Vec3& x, WaveCentroidBatch& batch) const {
    const std::size_t nb = surface_.body.count();
    if (b < nb) {
      const green::PanelMultipole& m = surface_.body.multipole[b];
      return batch.add(x, m.centroid, m.area, surface_.body.second_moment[b], surface_.body.normal[b]);
    }
    const green::PanelMultipole& m = surface_.lid.multipole[b - nb];
    return batch.add(x, m.centroid, m.area, surface_.lid.second_moment[b - nb], m.normal);
  }
  void add_wave_part(std::size_t b, const WaveCentroidBatch& batch, int i, Influence& entry) const {
    entry.S += Complex(batch.S_re[i], batch.S_im[i]);
    if (b < surface_.body.count()) entry.D += Complex(batch.D_re[i], batch.D_im[i]);
  }

 private:
  // The frequency's part of body panel j's influence at the field point x, added to its Rankine
  // part `e`: the wave part (Kind::Wave), or a finite-depth limit's sea-bed terms.
  void add_body_frequency_part(std::size_t j, const Vec3& x, Influence& e) const {
    const double size = surface_.body.size[j];
    if (green_.kind == GreenFunctionChoice::Kind::Wave) {
      const Eigen::Vector2cd wave =
          wave_part(j, surface_.body.corners[j], surface_.body.normal[j], size, x);
      e.S += wave[0];
      e.D += wave[1];
    }
    if (limit_) {
      // Finite depth limits (green/finite_depth_limits.hpp): the sea-bed image 1/r2 exactly (the
      // integral at the point reflected about z = -h), the smooth remainder by quadrature.
      const green::RankinePotentials bottom =
          rankine(j, green::reflect_about_horizontal_plane(x, -limit_->depth()));
      const Eigen::Vector2d rest = limit_remainder(j, surface_.body.normal[j], size, x);
      e.S += bottom.source + rest[0];
      e.D += bottom.dipole + rest[1];
    }
  }

  // The wave part of int_{lid panel l} G(x, xi) dS with xi on z = 0 (its Rankine part, where
  // 1/r = 1/r', is rankine_entry's 2 S_rankine).
  Complex lid_wave_part(std::size_t l, const Vec3& x, bool self) const {
    const green::FlatPanel& panel = surface_.lid.flat[l];
    const auto& corners = surface_.lid.corners[l];
    auto integrand = [&](const Vec3& xi) { return wave_green(x, xi); };
    // Both points on the free surface (a lid row): Re G_wave = -2K ln R + a remainder with
    // R^2 ln R at worst (green/deep_water.hpp: Re F = S - 2 e^-Y J0(X) ln rho, J0 - 1 = O(X^2)).
    // The log is integrated exactly (green/planar_log_integral.hpp), the remainder by a rule.
    auto remainder = [&](const Vec3& xi) {
      const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
      const double R = std::sqrt(dx * dx + dy * dy);
      return green::deep_water_wave_green(R, 0.0, green_.K) + 2.0 * green_.K * std::log(R);
    };
    Complex wave;
    if (self && !finite_) {
      // The remainder by the Duffy rule: 4 points, 1 graded level reach 2e-8 relative against a
      // 10-point, 14-level reference (tests/panel/lid_self_influence_test.cpp; 6 points and 2
      // levels: 1e-12 for 4 times the evaluations, an accuracy nothing else in the matrices has).
      wave = green::integrate_singular(panel, x, 4, 1, remainder) -
             2.0 * green_.K * green::planar_log_integral(panel, x);
    } else if (self) {
      // Finite depth: G_wave ~ log R at xi = x (Duffy-graded rule on G_wave itself).
      wave = green::integrate_singular(panel, x, 6, 8, integrand);
    } else if (finite_) {
      wave = green::integrate_adaptive(corners, x, integrand, options_for(surface_.lid.size[l]));
    } else {
      switch (lid_wave_rule(l, x)) {
        case LidWaveRule::Centroid: {
          const green::PanelMultipole& m = surface_.lid.multipole[l];
          const green::WaveTerms t = centroid_wave_terms(x, m.centroid, green_.K);
          wave = wave_centroid_rule(t, x, m.centroid, m.area, surface_.lid.second_moment[l],
                                    m.normal, green_.K)[0];
          break;
        }
        case LidWaveRule::Gauss:
          // gauss_sum(points, kLidGaussOrder, integrand), its G_wave in one batch.
          wave = wave_gauss_sum(surface_.lid.points(l, kLidGaussOrder), kLidGaussOrder, x, false,
                                [](Complex G, double) { return G; });
          break;
        case LidWaveRule::LidRow: {
          // Off the panel the remainder's next term, -2K^2 R (from -pi H0(KR), Struve), is taken
          // out exactly too (green/planar_log_integral.hpp, planar_distance_integral): what is
          // left, G_wave + 2K (ln R + K R), K^3 R^2 ln R at worst, is smooth enough for the 4 x 4
          // Gauss rule even on a neighbouring panel (its G_wave in one batch: wave_gauss_sum).
          const QuadraturePoint* points = surface_.lid.points(l, kMaxStoredOrder);
          const double K = green_.K;
          wave = wave_gauss_sum(points, kMaxStoredOrder, x, true,
                                [K](Complex G, double R) {
                                  return G + 2.0 * K * (std::log(R) + K * R);
                                }) -
                 2.0 * green_.K *
                     (green::planar_log_integral(panel, x) +
                      green_.K * green::planar_distance_integral(panel, x));
          break;
        }
        case LidWaveRule::Adaptive:
          wave = green::integrate_adaptive(corners, x, integrand,
                                           options_for(surface_.lid.size[l]));
          break;
      }
    }
    return wave;
  }

  // gauss_sum(points, order, g) for g(xi) = f(G_wave(x, xi), R) in deep water, R the horizontal
  // distance and G_wave = deep_water_wave_green(R, v, K) with v = min(z + zeta, 0), or v = 0 when
  // `surface` (both points on z = 0): the same bits, the kernel evaluated at all the points in
  // one batch (green/deep_water_batch.hpp).
  template <class F>
  Complex wave_gauss_sum(const QuadraturePoint* points, int order, const Vec3& x, bool surface,
                         const F& f) const {
    const double K = green_.K;
    HYDROBEM_VERIFY(order <= kMaxStoredOrder, "a " << order << " x " << order << " rule");
    const int count = order * order;
    green::DeepWaterKernelBatch batch;
    std::array<double, kMaxStoredOrder * kMaxStoredOrder> R;
    for (int k = 0; k < count; ++k) {
      const Vec3& xi = points[k].point;
      const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
      R[static_cast<std::size_t>(k)] = std::sqrt(dx * dx + dy * dy);
      const double v = surface ? 0.0 : std::min(x.z() + xi.z(), 0.0);
      batch.add(K * R[static_cast<std::size_t>(k)], -K * v);
    }
    green::evaluate_values(batch);
    Complex sum = points[0].weight * f(K * batch.F(0), R[0]);
    for (int k = 1; k < count; ++k) {
      sum += points[k].weight * f(K * batch.F(k), R[static_cast<std::size_t>(k)]);
    }
    return sum;
  }

  // The weighted sum of f over the order^2 points of a stored Gauss rule.
  template <class F>
  static Complex gauss_sum(const QuadraturePoint* points, int order, F& f) {
    Complex sum = points[0].weight * f(points[0].point);
    for (int k = 1; k < order * order; ++k) sum += points[k].weight * f(points[k].point);
    return sum;
  }

  // The rule for the wave part of lid panel l at the non-self field point x in deep water, by the
  // panel's size s against the distance d from x (or its image: the lid lies on z = 0) to the
  // panel's centroid, near which G_wave is singular, and against the wavelength (K s). Errors
  // relative to the entry on the lid of a 968-panel hemisphere (tests/panel/
  // lid_wave_quadrature_test.cpp):
  //   d > 2 s and K s < 0.5: the corrected centroid rule, as a body panel's (2.1e-4 at worst, at
  //     d = 2 s: the largest of the four);
  //   a lid row (x on z = 0 too) with K s < kLidGaussWavenumberSize: beyond kLidRowGaussDistance
  //     sizes the 3 x 3 Gauss rule (3.1e-6; the log there is smooth), closer the log and distance
  //     terms exactly and the rest by 4 x 4 Gauss points (1.6e-5);
  //   a body row with d > s and K s < kLidGaussWavenumberSize: the 3 x 3 Gauss rule (2.6e-5;
  //     the adaptive rule took 4 to 30 points there, for up to 8.6e-5);
  //   closer, or K s larger: adaptive subdivision (integrate_adaptive; 1.7e-6 closer than s).
  enum class LidWaveRule { Centroid, Gauss, LidRow, Adaptive };
  static constexpr double kLidGaussWavenumberSize = 1.5;
  static constexpr double kLidRowGaussDistance = 2.0;
  static constexpr int kLidGaussOrder = 3;
  LidWaveRule lid_wave_rule(std::size_t l, const Vec3& x) const {
    const double size = surface_.lid.size[l];
    const double d = (x - surface_.lid.multipole[l].centroid).norm();
    if (size < 0.5 * std::min(d, inv_K_)) return LidWaveRule::Centroid;
    if (size >= kLidGaussWavenumberSize * inv_K_) return LidWaveRule::Adaptive;
    const bool lid_row = x.z() == 0.0;
    if (d > (lid_row ? kLidRowGaussDistance : 1.0) * size) return LidWaveRule::Gauss;
    return lid_row ? LidWaveRule::LidRow : LidWaveRule::Adaptive;
  }

  static green::RankinePotentials to_potentials(const green::RankineIntegrals& r) {
    return {r.source, r.dipole};
  }

  // Within this many panel sizes (centroid distance) the 1/r integrals are exact; beyond, the
  // quadrupole multipole of the same flat panel (green/panel_multipole.hpp), whose error there is
  // below 5e-5 of S and 1.4e-4 of A/R^2 in D, measured on the 6748-panel Esso Osaka hull (warped
  // bow panels included). (A Gauss rule on the bilinear surface would differ from the exact flat
  // integrals by up to 0.45% there: its area is not the projected one.)
  static constexpr double kExactRankineDistance = 5.0;

  green::RankinePotentials rankine(std::size_t j, const Vec3& x) const {
    return rankine(surface_.body, j, x);
  }
  // Body panel j's Rankine potentials at the free-surface image (x, y, -z) of the non-self field
  // point x, given those at x itself (`direct`): a point on z = 0 (a lid row) is its own image,
  // and the integral is not evaluated twice.
  green::RankinePotentials image_rankine(std::size_t j, const Vec3& x,
                                         const green::RankinePotentials& direct) const {
    return x.z() == 0.0 ? direct : rankine(j, reflect_about_free_surface(x));
  }
  static green::RankinePotentials rankine(const PanelSet& set, std::size_t j, const Vec3& x) {
    const green::FlatPanel& panel = set.flat[j];
    const green::PanelMultipole& m = set.multipole[j];
    const Vec3 d = x - m.centroid;
    const double r2 = d.squaredNorm();
    if (r2 < kExactRankineDistance * kExactRankineDistance * panel.size * panel.size) {
      return green::rankine_potentials(panel, x);
    }
    return quadrupole_potentials(m, d, r2);
  }

  // S = A/R + Q_ij (3 X_i X_j - R^2 delta_ij) / (2 R^5) and D = -dS/dn (the Taylor expansion of
  // 1/|X - s| about the area centroid; Jackson, Classical Electrodynamics, sec. 4.1), in the
  // panel frame (e1, e2, n), where Q is in-plane: X.QX and tr Q only need X_1, X_2.
  static green::RankinePotentials quadrupole_potentials(const green::PanelMultipole& m,
                                                        const Vec3& d, double r2) {
    const double x1 = d.dot(m.e1), x2 = d.dot(m.e2), x3 = d.dot(m.normal);
    const Eigen::Matrix2d& q = m.second_moment;
    const double xqx = q(0, 0) * x1 * x1 + 2.0 * q(0, 1) * x1 * x2 + q(1, 1) * x2 * x2;
    const double tr = q(0, 0) + q(1, 1);
    const double inv_r = 1.0 / std::sqrt(r2);
    const double inv_r2 = inv_r * inv_r;
    const double inv_r3 = inv_r * inv_r2;
    const double inv_r5 = inv_r3 * inv_r2;
    const double source = m.area * inv_r + 0.5 * (3.0 * xqx - r2 * tr) * inv_r5;
    const double dipole = x3 * (m.area * inv_r3 + (7.5 * xqx * inv_r2 - 1.5 * tr) * inv_r5);
    return {source, dipole};
  }

  // G_wave(x, xi), deep or finite depth.
  Complex wave_green(const Vec3& x, const Vec3& xi) const {
    const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
    const double R = std::sqrt(dx * dx + dy * dy);
    if (finite_) return finite_->wave_terms(R, std::min(x.z(), 0.0), std::min(xi.z(), 0.0)).G;
    return green::deep_water_wave_green(R, std::min(x.z() + xi.z(), 0.0), green_.K);
  }

  // (G_wave, dG_wave/dn_xi) for the source normal n (wave_green_and_source_derivative).
  Eigen::Vector2cd wave_kernel(const Vec3& x, const Vec3& xi, const Vec3& n) const {
    return wave_green_and_source_derivative(finite_ ? &*finite_ : nullptr, green_.K, x, xi, n);
  }

  // (int H dS, int dH/dn_xi dS) over a body panel for the remainder H of a finite-depth limit,
  // smooth on the scale of the depth h (its singularities lie at least h away): the centroid
  // rule when size / h is below sqrt(24 tolerance) (error ~ (size/h)^2 / 24), Gauss beyond.
  Eigen::Vector2d limit_remainder(std::size_t j, const Vec3& n, double size, const Vec3& x) const {
    const double ratio = size / limit_->depth();
    const int order = ratio < wave_one_point_ratio_ ? 1 : ratio < 0.3 ? 2 : ratio < 0.6 ? 3 : 4;
    const QuadraturePoint* points = surface_.body.points(j, order);
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (int k = 0; k < order * order; ++k) {
      const Vec3& xi = points[k].point;
      const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
      const double R = std::sqrt(dx * dx + dy * dy);
      const green::LimitRemainderTerms t =
          limit_->remainder(R, std::min(x.z(), 0.0), std::min(xi.z(), 0.0));
      double dG_dn = t.dG_dzeta * n.z();
      if (R > 0.0) dG_dn -= t.dG_dR * ((dx * n.x() + dy * n.y()) / R);
      sum += points[k].weight * Eigen::Vector2d(t.G, dG_dn);
    }
    return sum;
  }

  green::PanelQuadratureOptions options_for(double size) const {
    green::PanelQuadratureOptions options = quadrature_;
    // The wave part oscillates with wavelength 2 pi / K: at least ~2 points per radian of K*size.
    const int min_order = static_cast<int>(std::ceil(green_.K * size)) + 1;
    options.max_order = std::max(options.max_order, std::min(min_order, green::kMaxGaussOrder));
    return options;
  }

  // (int G_wave dS, int dG_wave/dn_xi dS) over a body panel. G_wave(R, v) is singular only at the
  // image of the field point (v = 0, R = 0) and varies on the scale of the distance d' to it, so
  // the rule depends on size / d': the centroid rule (error ~ (size/d')^2 / 24 relative) when the
  // panel is small seen from the image point, 2x2 and 3x3 Gauss closer, and adaptive subdivision
  // when the image point is within about a panel size.
  Eigen::Vector2cd wave_part(std::size_t j, const std::array<Vec3, 4>& corners, const Vec3& n,
                             double size, const Vec3& x) const {
    auto integrand = [&](const Vec3& xi) { return wave_kernel(x, xi, n); };
    const Vec3 x_image = reflect_about_free_surface(x);
    // The wave part also oscillates with wavelength 2 pi / K: count that as a length scale.
    const double scale = std::min((x_image - surface_.body.centroid[j]).norm(), inv_K_);
    const double ratio = size / scale;
    if (!finite_ && ratio < 0.5) {
      const green::PanelMultipole& m = surface_.body.multipole[j];
      const green::WaveTerms t = centroid_wave_terms(x, m.centroid, green_.K);
      return wave_centroid_rule(t, x, m.centroid, m.area, surface_.body.second_moment[j], n,
                                green_.K);
    }
    const int order = ratio < wave_one_point_ratio_ ? 1 : ratio < 0.5 ? 2 : ratio < 1.0 ? 3 : 0;
    if (order == 0) return green::integrate_adaptive(corners, x_image, integrand, options_for(size));
    const QuadraturePoint* points = surface_.body.points(j, order);
    Eigen::Vector2cd sum = points[0].weight * integrand(points[0].point);
    for (int k = 1; k < order * order; ++k) sum += points[k].weight * integrand(points[k].point);
    return sum;
  }

  const BoundarySurface& surface_;
  GreenFunctionChoice green_;
  green::PanelQuadratureOptions quadrature_;
  double image_sign_ = 1.0;
  double inv_K_ = 0.0;  // 1 / K (m): the wave part's length scale (inf for the limits, K = 0)
  double wave_one_point_ratio_ = 0.1;
  std::optional<green::FiniteDepthGreen> finite_;  // set in finite water depth
  std::optional<green::FiniteDepthLimitGreen> limit_;  // a zero/infinite limit in finite depth
};

// Reciprocity of the sampled wave terms: (G, G_R, G_v) depend on the two points only through the
// horizontal distance R and v = z + zeta, both symmetric, and every mirror M is an isometry with
// M = M^-1 that leaves z alone, so R(M x_a, c_b) = R(M x_b, c_a) when each collocation point is its
// panel's area centroid (x = c). A node counts as such within this fraction of its panel size
// (the terms then change by about that fraction of the sampled distance: below 1e-10 relative).
constexpr double kReciprocityTolerance = 1e-10;

// The (row, column) grid is assembled in square tiles of this many nodes; the tiles (I, J) and
// (J, I) together, so that an entry's wave terms serve its reciprocal entry, and each tile is
// written column by column (the matrices are column-major).
constexpr Eigen::Index kTile = 32;

// The entry (row, column) of class c's matrices from the influences of column panel `col` at the
// images of row's collocation point (images[im * image_stride], im = 0 .. classes - 1): source =
// sum_m chi(c, m) S_m, system = 4 pi delta - sum_m chi(c, m) D_m in a body column and
// K sum_m chi(c, m) L_m + 4 pi delta (kLidDiagonal) in a lid one, whose source entry is 0 (S has
// body columns only).
struct ClassEntry {
  Complex system;
  Complex source;
};
inline ClassEntry class_entry(const Influence* images, std::size_t image_stride,
                              const std::array<double, 4>& chi_c, int classes, Eigen::Index row,
                              Eigen::Index col, Eigen::Index nb, double K) {
  Complex S{0.0, 0.0}, D{0.0, 0.0};
  for (int im = 0; im < classes; ++im) {
    const Influence& f = images[static_cast<std::size_t>(im) * image_stride];
    S += chi_c[static_cast<std::size_t>(im)] * f.S;
    D += chi_c[static_cast<std::size_t>(im)] * f.D;
  }
  if (col < nb) {
    const double diagonal = row == col ? 4.0 * kPi : 0.0;
    return {-D + diagonal, S};
  }
  return {K * S + (row == col ? kLidDiagonal : 0.0), Complex(0.0, 0.0)};
}

// Where the source entries S of a tile go: into the matrix S itself (no multipliers), or, for
// each class c, into the product S M_c of this column tile alone, partial[c].middleCols(J m_c,
// m_c) for the column tile J (summed over J in order once every tile is written).
struct SourceTarget {
  const std::vector<Eigen::MatrixXd>* multipliers = nullptr;  // per class: Nb x m_c; null: store S
  std::vector<Eigen::MatrixXcd>* partial = nullptr;            // per class: n x (tiles m_c)
};

// Writes one tile (rows r0.., columns c0.., `values` laid out [image][local column][local row])
// of every class: source = sum_m chi(c, m) S_m (or its product with the multipliers), system =
// 4 pi I - sum_m chi(c, m) D_m in the body columns and K sum_m chi(c, m) L_m (+ 4 pi on the
// diagonal, kLidDiagonal) in the lid ones. `scratch` holds kTile x (largest m_c) entries.
void write_tile(const Influence* values, Eigen::Index r0, Eigen::Index r1, Eigen::Index c0,
                Eigen::Index c1, Eigen::Index nb, double K,
                const std::array<std::array<double, 4>, 4>& chi, const SourceTarget& sources,
                Complex* scratch, std::vector<ClassSystem>& out) {
  const int classes = static_cast<int>(out.size());
  const std::size_t image_stride = static_cast<std::size_t>(kTile * kTile);
  for (int c = 0; c < classes; ++c) {
    ClassSystem& target = out[static_cast<std::size_t>(c)];
    const auto& chi_c = chi[static_cast<std::size_t>(c)];
    const Eigen::MatrixXd* multipliers =
        sources.multipliers ? &(*sources.multipliers)[static_cast<std::size_t>(c)] : nullptr;
    const Eigen::Index m = multipliers ? multipliers->cols() : 0;
    // scratch[k kTile + local row]: this tile's part of (S M_c)(row, k).
    std::fill(scratch, scratch + static_cast<std::size_t>(m * kTile), Complex(0.0, 0.0));
    for (Eigen::Index col = c0; col < c1; ++col) {
      const Influence* column = values + static_cast<std::size_t>((col - c0) * kTile);
      for (Eigen::Index row = r0; row < r1; ++row) {
        const std::size_t k = static_cast<std::size_t>(row - r0);
        const ClassEntry e = class_entry(column + k, image_stride, chi_c, classes, row, col, nb, K);
        if (col < nb) {
          if (multipliers) {
            for (Eigen::Index q = 0; q < m; ++q) {
              scratch[static_cast<std::size_t>(q * kTile) + k] += e.source * (*multipliers)(col, q);
            }
          } else {
            target.source(row, col) = e.source;
          }
        }
        target.system(row, col) = e.system;
      }
    }
    if (m > 0) {
      Eigen::MatrixXcd& partial = (*sources.partial)[static_cast<std::size_t>(c)];
      const Eigen::Index first = (c0 / kTile) * m;
      for (Eigen::Index q = 0; q < m; ++q) {
        for (Eigen::Index row = r0; row < r1; ++row) {
          partial(row, first + q) = scratch[static_cast<std::size_t>(q * kTile + (row - r0))];
        }
      }
    }
  }
}

// The unknowns (nodes) of the class systems: body panels, then lid panels (for Kind::Wave only:
// the limits have no irregular frequencies). Node k (row k, column k) has its collocation point
// and a flag: whether that is its panel's area centroid (kReciprocityTolerance), so that
// reciprocal entries can share their wave terms. chi[c][m] = group.character(c, m).
struct Nodes {
  Nodes(const BoundarySurface& surface, const SymmetryGroup& group,
        const GreenFunctionChoice& green) {
    if (green.kind == GreenFunctionChoice::Kind::Wave) {
      HYDROBEM_VERIFY(green.K > 0.0, "K = " << green.K);
    }
    const bool with_lid = green.kind == GreenFunctionChoice::Kind::Wave && surface.lid.count() > 0;
    nb = static_cast<Eigen::Index>(surface.body.count());
    n = nb + (with_lid ? static_cast<Eigen::Index>(surface.lid.count()) : 0);
    classes = group.size();
    for (int c = 0; c < classes; ++c) {
      for (int m = 0; m < classes; ++m) {
        chi[static_cast<std::size_t>(c)][static_cast<std::size_t>(m)] = group.character(c, m);
      }
    }
    point.resize(static_cast<std::size_t>(n));
    reciprocal.resize(static_cast<std::size_t>(n));
    for (Eigen::Index k = 0; k < n; ++k) {
      const bool lid = k >= nb;
      const PanelSet& set = lid ? surface.lid : surface.body;
      const std::size_t i = static_cast<std::size_t>(lid ? k - nb : k);
      point[static_cast<std::size_t>(k)] = set.centroid[i];
      reciprocal[static_cast<std::size_t>(k)] =
          (set.centroid[i] - set.multipole[i].centroid).norm() <= kReciprocityTolerance * set.size[i];
    }
  }
  Eigen::Index nb = 0, n = 0;
  int classes = 0;
  std::array<std::array<double, 4>, 4> chi{};
  std::vector<Vec3> point;
  std::vector<char> reciprocal;
};

// The tile pairs (I, J), J >= I, of an n x n grid, in the order the assembly hands them out.
std::vector<std::array<Eigen::Index, 2>> tile_pairs(Eigen::Index n) {
  const Eigen::Index tiles = (n + kTile - 1) / kTile;
  std::vector<std::array<Eigen::Index, 2>> pairs;
  for (Eigen::Index I = 0; I < tiles; ++I) {
    for (Eigen::Index J = I; J < tiles; ++J) pairs.push_back({I, J});
  }
  return pairs;
}

// One entry's Rankine part (InfluenceAssembler::rankine_entry: real).
struct RankinePart {
  double S, D;
};

}  // namespace

// The Rankine parts of the tile pairs' entries, laid out as the assembly's tile values:
// [pair][direction][image][local column][local row] (direction 0: tile (I, J), 1: tile (J, I);
// a diagonal tile's second direction unused).
struct RankineInfluences::Impl {
  const BoundarySurface* surface = nullptr;
  meshes::Symmetry symmetry;  // of the group the images were built with
  Eigen::Index n = 0;
  int classes = 0;
  std::unique_ptr<RankinePart[]> values;  // the entries of the tiles, written by the constructor
  static std::size_t tile_values(int classes) {
    return 2 * static_cast<std::size_t>(classes) * static_cast<std::size_t>(kTile * kTile);
  }
  // The values of tile pair p in direction d, image m.
  std::size_t offset(std::size_t p, int d, int m) const {
    return p * tile_values(classes) +
           static_cast<std::size_t>(d * classes + m) * static_cast<std::size_t>(kTile * kTile);
  }
  const RankinePart* tile(std::size_t p, int d, int m) const { return values.get() + offset(p, d, m); }
  RankinePart* tile(std::size_t p, int d, int m) { return values.get() + offset(p, d, m); }
};

namespace {

// The assembly, storing S or (multipliers given) only its products with them, with the Rankine
// parts from `rankine` when given.
std::vector<ClassSystem> assemble(const BoundarySurface& surface, const SymmetryGroup& group,
                                  const GreenFunctionChoice& green,
                                  const std::vector<Eigen::MatrixXd>* multipliers,
                                  const RankineInfluences::Impl* rankine);

// Any Kind::Wave choice: the Rankine parts do not depend on K or the depth.
GreenFunctionChoice rankine_choice() {
  GreenFunctionChoice choice;
  choice.kind = GreenFunctionChoice::Kind::Wave;
  choice.K = 1.0;
  return choice;
}

}  // namespace

RankineInfluences::RankineInfluences(const BoundarySurface& surface, const SymmetryGroup& group)
    : impl_(std::make_unique<Impl>()) {
  const GreenFunctionChoice choice = rankine_choice();
  const Nodes nodes(surface, group, choice);
  const InfluenceAssembler assembler(surface, choice);
  const auto pairs = tile_pairs(nodes.n);
  Impl& impl = *impl_;
  impl.surface = &surface;
  impl.symmetry = group.symmetry();
  impl.n = nodes.n;
  impl.classes = nodes.classes;
  const std::size_t count = pairs.size() * Impl::tile_values(nodes.classes);
  impl.values.reset(new RankinePart[count]);  // not zeroed: only the tiles' own entries are read
  advise_huge_pages(impl.values.get(), count * sizeof(RankinePart));
  const Eigen::Index n = nodes.n;
  // The assembly's loop over the tile pairs (assemble), with the Rankine parts alone.
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const Eigen::Index r0 = pairs[p][0] * kTile, r1 = std::min(n, r0 + kTile);
    const Eigen::Index c0 = pairs[p][1] * kTile, c1 = std::min(n, c0 + kTile);
    const bool diagonal = r0 == c0;
    for (int m = 0; m < nodes.classes; ++m) {
      RankinePart* forward = impl.tile(p, 0, m);
      RankinePart* backward = impl.tile(p, 1, m);
      for (Eigen::Index b = c0; b < c1; ++b) {
        const auto bu = static_cast<std::size_t>(b);
        const Vec3 xb = group.reflect(nodes.point[bu], m);
        for (Eigen::Index a = r0; a < r1; ++a) {
          const auto au = static_cast<std::size_t>(a);
          const Vec3 xa = group.reflect(nodes.point[au], m);
          const Influence ab = assembler.rankine_entry(bu, xa, diagonal && m == 0 && a == b);
          forward[(b - c0) * kTile + (a - r0)] = {ab.S.real(), ab.D.real()};
          if (diagonal) continue;
          const Influence ba = assembler.rankine_entry(au, xb, false);
          backward[(a - r0) * kTile + (b - c0)] = {ba.S.real(), ba.D.real()};
        }
      }
    }
  }
}

RankineInfluences::~RankineInfluences() = default;

double RankineInfluences::memory_bytes(const BoundarySurface& surface, const SymmetryGroup& group) {
  const Nodes nodes(surface, group, rankine_choice());
  return static_cast<double>(tile_pairs(nodes.n).size()) *
         static_cast<double>(Impl::tile_values(nodes.classes) * sizeof(RankinePart));
}

Eigen::Vector2cd deep_water_wave_centroid_rule(const Vec3& x, const Vec3& centroid, double area,
                                               const Eigen::Matrix3d& Q, const Vec3& n, double K) {
  return wave_centroid_rule(centroid_wave_terms(x, centroid, K), x, centroid, area, Q, n, K);
}


double influence_memory_bytes(const BoundarySurface& surface, const SymmetryGroup& group) {
  const double n = static_cast<double>(surface.unknowns());
  // Per class: the system n x n (complex double); S is not stored (solve_frequency asks for its
  // products with the normals only). Plus one n x n of headroom: the solve's single-precision
  // copy (n^2 x 8 bytes, panel/dense_lu.hpp) and the assembly's partial products (6 n^2 / 32
  // entries); right-hand sides, solutions and workspace are far smaller.
  return group.size() * n * n * 16.0 + n * n * 16.0;
}

std::vector<ClassSystem> assemble_influence_matrices(const BoundarySurface& surface,
                                                     const SymmetryGroup& group,
                                                     const GreenFunctionChoice& green) {
  return assemble(surface, group, green, nullptr, nullptr);
}

std::vector<ClassSystem> assemble_influence_matrices(
    const BoundarySurface& surface, const SymmetryGroup& group, const GreenFunctionChoice& green,
    const std::vector<Eigen::MatrixXd>& source_multipliers) {
  HYDROBEM_VERIFY(static_cast<int>(source_multipliers.size()) == group.size(),
                  source_multipliers.size() << " multiplier matrices for " << group.size()
                                            << " symmetry classes");
  for (const Eigen::MatrixXd& m : source_multipliers) {
    HYDROBEM_VERIFY(m.rows() == static_cast<Eigen::Index>(surface.body.count()),
                    "multipliers have " << m.rows() << " rows for " << surface.body.count()
                                        << " body panels");
  }
  return assemble(surface, group, green, &source_multipliers, nullptr);
}

std::vector<ClassSystem> assemble_influence_matrices(
    const BoundarySurface& surface, const SymmetryGroup& group, const GreenFunctionChoice& green,
    const std::vector<Eigen::MatrixXd>& source_multipliers, const RankineInfluences& rankine) {
  const RankineInfluences::Impl& impl = *rankine.impl_;
  HYDROBEM_VERIFY(green.kind == GreenFunctionChoice::Kind::Wave,
                  "the Rankine parts of a finite frequency's matrices used for a limit");
  HYDROBEM_VERIFY(impl.surface == &surface && impl.symmetry.x_plane == group.symmetry().x_plane &&
                      impl.symmetry.y_plane == group.symmetry().y_plane,
                  "Rankine parts built for another surface or symmetry");
  HYDROBEM_VERIFY(source_multipliers.size() == static_cast<std::size_t>(group.size()),
                  source_multipliers.size() << " multiplier matrices for " << group.size()
                                            << " symmetry classes");
  return assemble(surface, group, green, &source_multipliers, &impl);
}

namespace {

std::vector<ClassSystem> assemble(const BoundarySurface& surface, const SymmetryGroup& group,
                                  const GreenFunctionChoice& green,
                                  const std::vector<Eigen::MatrixXd>* multipliers,
                                  const RankineInfluences::Impl* rankine) {
  const Nodes nodes(surface, group, green);
  HYDROBEM_VERIFY(!rankine || rankine->n == nodes.n, "Rankine parts of " << rankine->n
                                                                          << " unknowns for " << nodes.n);
  const Eigen::Index nb = nodes.nb, n = nodes.n;
  const int classes = nodes.classes;
  const auto& chi = nodes.chi;
  const std::vector<Vec3>& point = nodes.point;
  const std::vector<char>& reciprocal = nodes.reciprocal;

  const Eigen::Index tiles = (n + kTile - 1) / kTile;
  std::vector<ClassSystem> out(static_cast<std::size_t>(classes));
  std::vector<Eigen::MatrixXcd> partial;  // per class: n x (tiles m_c), every entry written below
  Eigen::Index max_multipliers = 0;
  for (int c = 0; c < classes; ++c) {  // every entry is written below: no zeroing pass
    ClassSystem& system = out[static_cast<std::size_t>(c)];
    system.system.resize(n, n);
    advise_huge_pages(system.system);
    if (multipliers) {
      const Eigen::Index m = (*multipliers)[static_cast<std::size_t>(c)].cols();
      partial.emplace_back(n, tiles * m);
      max_multipliers = std::max(max_multipliers, m);
    } else {
      system.source.resize(n, nb);
      advise_huge_pages(system.source);
    }
  }
  const SourceTarget sources{multipliers, &partial};
  const InfluenceAssembler assembler(surface, green);
  const std::vector<std::array<Eigen::Index, 2>> pairs = tile_pairs(n);
  const std::size_t tile_size = static_cast<std::size_t>(kTile * kTile);

#pragma omp parallel
  {
    // [direction][image][local column][local row]; direction 0: tile (I, J), 1: tile (J, I).
    std::vector<Influence> values(2 * static_cast<std::size_t>(classes) * tile_size);
    Influence* forward_values = values.data();
    Influence* backward_values = values.data() + static_cast<std::size_t>(classes) * tile_size;
    std::vector<Complex> scratch(static_cast<std::size_t>(kTile * max_multipliers));
    // The centroid rules of one tile's reciprocal pairs, evaluated together (SIMD), and the
    // entries they complete (panel/wave_centroid_batch.hpp); their wave terms, one kernel point
    // per pair for its entries 2 p and 2 p + 1, likewise (green/deep_water_batch.hpp).
    auto batch = std::make_unique<WaveCentroidBatch>();
    auto kernels = std::make_unique<green::DeepWaterKernelBatch>();
    static_assert(WaveCentroidBatch::kCapacity == 2 * green::DeepWaterKernelBatch::kCapacity);
    std::array<Influence*, WaveCentroidBatch::kCapacity> batch_entry{};
    std::array<std::size_t, WaveCentroidBatch::kCapacity> batch_column{};
    const auto flush = [&] {
      HYDROBEM_VERIFY(batch->count == 2 * kernels->count,
                      batch->count << " centroid rules for " << kernels->count << " kernel points");
      green::evaluate(*kernels);
      for (int p = 0; p < kernels->count; ++p) {
        const green::WaveTerms terms = green::deep_water_wave_terms(kernels->kernel(p), green.K);
        batch->set_terms(2 * p, terms);
        batch->set_terms(2 * p + 1, terms);
      }
      kernels->count = 0;
      evaluate(*batch, green.K);
      for (int i = 0; i < batch->count; ++i) {
        assembler.add_wave_part(batch_column[static_cast<std::size_t>(i)], *batch, i,
                                *batch_entry[static_cast<std::size_t>(i)]);
      }
      batch->count = 0;
    };
#pragma omp for schedule(dynamic, 1)
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      const Eigen::Index r0 = pairs[p][0] * kTile, r1 = std::min(n, r0 + kTile);
      const Eigen::Index c0 = pairs[p][1] * kTile, c1 = std::min(n, c0 + kTile);
      const bool diagonal = r0 == c0;
      for (int m = 0; m < classes; ++m) {
        Influence* forward = forward_values + static_cast<std::size_t>(m) * tile_size;
        Influence* backward = backward_values + static_cast<std::size_t>(m) * tile_size;
        // The entries' Rankine parts: kept from before, or computed here.
        const RankinePart* kept_forward = rankine ? rankine->tile(p, 0, m) : nullptr;
        const RankinePart* kept_backward = rankine ? rankine->tile(p, 1, m) : nullptr;
        const auto rankine_part = [&](const RankinePart* kept, std::size_t local, std::size_t column,
                                      const Vec3& x, bool self) {
          if (!kept) return assembler.rankine_entry(column, x, self);
          return Influence{Complex(kept[local].S, 0.0), Complex(kept[local].D, 0.0)};
        };
        for (Eigen::Index b = c0; b < c1; ++b) {
          const auto bu = static_cast<std::size_t>(b);
          const Vec3 xb = group.reflect(point[bu], m);
          for (Eigen::Index a = r0; a < r1; ++a) {
            const auto au = static_cast<std::size_t>(a);
            const Vec3 xa = group.reflect(point[au], m);
            // Row a, column b; and (off the diagonal tiles) row b, column a.
            const auto local_ab = static_cast<std::size_t>((b - c0) * kTile + (a - r0));
            Influence& ab = forward[local_ab];
            if (diagonal) {
              const bool self = m == 0 && a == b;
              ab = rankine_part(kept_forward, local_ab, bu, xa, self);
              assembler.add_frequency_part(bu, xa, self, ab);
              continue;
            }
            const auto local_ba = static_cast<std::size_t>((a - r0) * kTile + (b - c0));
            Influence& ba = backward[local_ba];
            ab = rankine_part(kept_forward, local_ab, bu, xa, false);
            ba = rankine_part(kept_backward, local_ba, au, xb, false);
            if (reciprocal[au] && reciprocal[bu] && assembler.uses_centroid_rule(bu, xa) &&
                assembler.uses_centroid_rule(au, xb)) {
              // The wave parts of entry(bu, xa, false) and entry(au, xb, false), which share their
              // wave terms: their centroid rules deferred to the batch.
              if (batch->count + 2 > WaveCentroidBatch::kCapacity) flush();
              const auto [X, Y] = assembler.centroid_kernel_point(bu, xa);
              kernels->add(X, Y);
              const int i = assembler.add_centroid_rule(bu, xa, *batch);
              const int k = assembler.add_centroid_rule(au, xb, *batch);
              batch_entry[static_cast<std::size_t>(i)] = &ab, batch_column[static_cast<std::size_t>(i)] = bu;
              batch_entry[static_cast<std::size_t>(k)] = &ba, batch_column[static_cast<std::size_t>(k)] = au;
            } else {
              assembler.add_frequency_part(bu, xa, false, ab);
              assembler.add_frequency_part(au, xb, false, ba);
            }
          }
        }
      }
      flush();
      write_tile(forward_values, r0, r1, c0, c1, nb, green.K, chi, sources, scratch.data(), out);
      if (!diagonal) {
        write_tile(backward_values, c0, c1, r0, r1, nb, green.K, chi, sources, scratch.data(), out);
      }
    }
  }
  // The products: the column tiles' parts summed in order (the lid's column tiles hold zeros).
  for (std::size_t c = 0; c < partial.size(); ++c) {
    const Eigen::Index m = (*multipliers)[c].cols();
    Eigen::MatrixXcd& product = out[c].source_product;
    product = partial[c].leftCols(m);
    for (Eigen::Index J = 1; J < tiles; ++J) product += partial[c].middleCols(J * m, m);
  }
  return out;
}

}  // namespace

Eigen::Vector2cd wave_green_and_source_derivative(const green::FiniteDepthGreen* finite, double K,
                                                  const Eigen::Vector3d& x, const Eigen::Vector3d& xi,
                                                  const Eigen::Vector3d& n) {
  const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
  const double R = std::sqrt(dx * dx + dy * dy);
  std::complex<double> G, dG_dR, dG_dzeta;
  if (finite) {
    const green::FiniteDepthWaveAndSourceTerms t =
        finite->wave_and_source_terms(R, std::min(x.z(), 0.0), std::min(xi.z(), 0.0));
    G = t.G;
    dG_dR = t.dG_dR;
    dG_dzeta = t.dG_dzeta;
  } else {
    const green::WaveTerms t = green::deep_water_wave_terms(R, std::min(x.z() + xi.z(), 0.0), K);
    G = t.G;
    dG_dR = t.dG_dR;
    dG_dzeta = t.dG_dv;
  }
  std::complex<double> dG_dn = dG_dzeta * n.z();
  if (R > 0.0) dG_dn -= dG_dR * ((dx * n.x() + dy * n.y()) / R);
  return {G, dG_dn};
}

struct InfluenceEntries::Impl {
  Impl(const BoundarySurface& surface, const SymmetryGroup& group, const GreenFunctionChoice& green)
      : nodes(surface, group, green), group(group), assembler(surface, green), K(green.K) {}
  Nodes nodes;
  SymmetryGroup group;
  InfluenceAssembler assembler;
  double K;
};

InfluenceEntries::InfluenceEntries(const BoundarySurface& surface, const SymmetryGroup& group,
                                   const GreenFunctionChoice& green)
    : impl_(std::make_unique<Impl>(surface, group, green)) {}

InfluenceEntries::~InfluenceEntries() = default;

Eigen::Index InfluenceEntries::unknowns() const { return impl_->nodes.n; }
Eigen::Index InfluenceEntries::body_unknowns() const { return impl_->nodes.nb; }
int InfluenceEntries::classes() const { return impl_->nodes.classes; }
const std::vector<Eigen::Vector3d>& InfluenceEntries::points() const { return impl_->nodes.point; }

void InfluenceEntries::block(std::span<const Eigen::Index> rows,
                             std::span<const Eigen::Index> cols, int first_class, int last_class,
                             Eigen::MatrixXcd* system, Eigen::MatrixXcd* source) const {
  const Nodes& nodes = impl_->nodes;
  HYDROBEM_VERIFY(0 <= first_class && first_class <= last_class && last_class < nodes.classes,
                  "classes " << first_class << ".." << last_class << " of " << nodes.classes);
  const auto nr = static_cast<Eigen::Index>(rows.size());
  const auto nc = static_cast<Eigen::Index>(cols.size());
  for (int c = first_class; c <= last_class; ++c) {
    system[c - first_class].resize(nr, nc);
    if (source) source[c - first_class].resize(nr, nc);
  }
  for (const Eigen::Index a : rows) HYDROBEM_VERIFY(0 <= a && a < nodes.n, "row " << a << " of " << nodes.n);
  // The kernel of the tiled assembly: one column panel at the images of a row's point.
  std::array<Influence, 4> images;
  for (Eigen::Index j = 0; j < nc; ++j) {
    const Eigen::Index b = cols[static_cast<std::size_t>(j)];
    HYDROBEM_VERIFY(0 <= b && b < nodes.n, "column " << b << " of " << nodes.n);
    for (Eigen::Index i = 0; i < nr; ++i) {
      const Eigen::Index a = rows[static_cast<std::size_t>(i)];
      const Vec3& x = nodes.point[static_cast<std::size_t>(a)];
      for (int m = 0; m < nodes.classes; ++m) {
        images[static_cast<std::size_t>(m)] = impl_->assembler.entry(
            static_cast<std::size_t>(b), impl_->group.reflect(x, m), m == 0 && a == b);
      }
      for (int c = first_class; c <= last_class; ++c) {
        const ClassEntry e = class_entry(images.data(), 1, nodes.chi[static_cast<std::size_t>(c)],
                                         nodes.classes, a, b, nodes.nb, impl_->K);
        system[c - first_class](i, j) = e.system;
        if (source) source[c - first_class](i, j) = e.source;
      }
    }
  }
}

}  // namespace hydrobem::panel
