#include "meshes/hydrostatics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "meshes/waterline_clip.hpp"

namespace hydrobem::meshes {
namespace {

std::string number(double value, int precision = 6) {
  std::ostringstream out;
  out.precision(precision);
  out << value;
  return out.str();
}

// Mass and rho V further apart than this (relative) give a warning.
constexpr double kMassMismatchThreshold = 0.01;
// Volume estimates further apart than this (relative) suggest a mesh that is not closed.
constexpr double kVolumeSpreadThreshold = 1e-3;

// Surface integrals over the wetted surface S, n out of the body, dS the area element.
struct SurfaceSums {
  Vec3 volume = Vec3::Zero();         // ∬ (x n_x, y n_y, z n_z) dS
  Vec3 volume_moment = Vec3::Zero();  // ½ ∬ (x² n_x, y² n_y, z² n_z) dS = ∭ (x, y, z) dV
  double n_z = 0.0;                   // ∬ n_z dS ... and f n_z for f = x, y, x², y², xy
  double x_n_z = 0.0, y_n_z = 0.0, xx_n_z = 0.0, yy_n_z = 0.0, xy_n_z = 0.0;

  void add(const Vec3& r, const Vec3& n_ds) {
    volume += r.cwiseProduct(n_ds);
    volume_moment += 0.5 * r.cwiseProduct(r).cwiseProduct(n_ds);
    n_z += n_ds.z();
    x_n_z += r.x() * n_ds.z();
    y_n_z += r.y() * n_ds.z();
    xx_n_z += r.x() * r.x() * n_ds.z();
    yy_n_z += r.y() * r.y() * n_ds.z();
    xy_n_z += r.x() * r.y() * n_ds.z();
  }
};

// Adds one panel and its mirror images. The panel is the bilinear surface
// r(u,v) = (1-u)(1-v) c0 + u(1-v) c1 + uv c2 + (1-u)v c3 on [0,1]^2, whose r_u x r_v is linear in
// (u, v); with 2x2 Gauss-Legendre points the integrals of (polynomial of degree <= 2 in r) x n dS
// are exact, and the total vector area is (c2 - c0) x (c3 - c1) / 2, the mesh's diagonal normal.
void add_mirrored(const Vec3& r, const Vec3& n_ds, const Symmetry& symmetry, SurfaceSums& sums) {
  for (int mx = 0; mx < (symmetry.x_plane ? 2 : 1); ++mx) {
    for (int my = 0; my < (symmetry.y_plane ? 2 : 1); ++my) {
      // The mirror image of an outward normal is the mirrored vector (dS unchanged).
      const Vec3 flip(mx ? -1.0 : 1.0, my ? -1.0 : 1.0, 1.0);
      sums.add(r.cwiseProduct(flip), n_ds.cwiseProduct(flip));
    }
  }
}

void add_panel(const std::array<Vec3, 4>& c, const Symmetry& symmetry,
               HydrostaticsIntegration integration, SurfaceSums& sums) {
  if (integration == HydrostaticsIntegration::PanelCentroid) {
    const PanelGeometry p = panel_geometry(c);
    add_mirrored(p.centroid, p.area * p.normal, symmetry, sums);
    return;
  }
  const double g = 0.5 / std::sqrt(3.0);
  const double nodes[2] = {0.5 - g, 0.5 + g};
  for (double u : nodes) {
    for (double v : nodes) {
      const Vec3 r = (1 - u) * (1 - v) * c[0] + u * (1 - v) * c[1] + u * v * c[2] + (1 - u) * v * c[3];
      const Vec3 r_u = (1 - v) * (c[1] - c[0]) + v * (c[2] - c[3]);
      const Vec3 r_v = (1 - u) * (c[3] - c[0]) + u * (c[2] - c[1]);
      add_mirrored(r, 0.25 * r_u.cross(r_v), symmetry, sums);  // Gauss weight 1/4 on [0,1]^2
    }
  }
}

}  // namespace

std::string to_string(HydrostaticsIntegration integration) {
  return integration == HydrostaticsIntegration::Exact ? "exact" : "centroid";
}

HydrostaticsIntegration hydrostatics_integration_from_string(const std::string& text) {
  if (text == "exact") return HydrostaticsIntegration::Exact;
  if (text == "centroid") return HydrostaticsIntegration::PanelCentroid;
  throw InputError("", 0, "integration", "'" + text + "' is not one of: exact, centroid");
}

void HydrostaticsOptions::validate() const {
  if (!std::isfinite(rho) || rho <= 0.0) {
    throw InputError("", 0, "rho", number(rho) + " kg/m^3: the water density must be positive");
  }
  if (!std::isfinite(g) || g <= 0.0) {
    throw InputError("", 0, "g", number(g) + " m/s^2: gravity must be positive");
  }
  if (!reference.allFinite()) {
    throw InputError("", 0, "reference", "every component of the reference point must be finite");
  }
  mass.validate();
}

Hydrostatics compute_hydrostatics(const Mesh& mesh, const HydrostaticsOptions& options) {
  options.validate();
  Hydrostatics h;
  h.rho = options.rho;
  h.g = options.g;

  if (mesh.count(PanelKind::Body) == 0) {
    throw InputError(mesh.name, 0, "panels", "the mesh has no body panels (" +
                     std::to_string(mesh.panel_count()) + " panels, all of them lid panels or none)");
  }
  // Panels that reach above the waterline are cut at z = 0 first.
  const ClipResult wetted = clip_below_waterplane(mesh);
  if (wetted.mesh.panels.empty()) {
    throw InputError(mesh.name, 0, "panels",
                     "no body panel is below the waterline z = 0: the mesh is entirely above it");
  }
  if (wetted.panels_cut > 0 ||
      wetted.panels_removed > mesh.count(PanelKind::Lid)) {
    h.warnings.push_back(std::to_string(wetted.panels_cut) + " panels crossing and " +
                         std::to_string(wetted.panels_removed - mesh.count(PanelKind::Lid)) +
                         " panels above the waterline z = 0 were cut away; the hydrostatics are "
                         "for the part below z = 0");
  }

  SurfaceSums s;
  for (std::size_t i = 0; i < wetted.mesh.panel_count(); ++i) {
    add_panel(wetted.mesh.corners(i), wetted.mesh.symmetry, options.integration, s);
  }
  h.wetted_panels = wetted.mesh.panel_count() * static_cast<std::size_t>(mesh.symmetry.copies());

  h.volume_estimates = s.volume;
  h.volume = s.volume.z();
  if (!(h.volume > 0.0)) {
    throw InputError(mesh.name, 0, "panels",
                     "the displaced volume V_z = " + number(h.volume) +
                         " m^3 is not positive: the normals may point into the body");
  }
  h.volume_spread = (s.volume.maxCoeff() - s.volume.minCoeff()) / std::abs(h.volume);
  const Vec3& r = options.reference;
  h.center_of_buoyancy = s.volume_moment / h.volume - r;

  // Waterplane integrals: ∬_Awp f dA = -∬_S f n_z dS, then about the reference's vertical:
  // ∬(x - xR) dA = ∬x dA - Awp xR, ∬(x - xR)^2 dA = ∬x^2 dA - 2 xR ∬x dA + xR^2 Awp, and so on.
  h.waterplane_area = -s.n_z;
  const double area = h.waterplane_area;
  const double fx = -s.x_n_z, fy = -s.y_n_z;
  h.waterplane = {fx - area * r.x(), fy - area * r.y(),
                  -s.xx_n_z - 2.0 * r.x() * fx + r.x() * r.x() * area,
                  -s.yy_n_z - 2.0 * r.y() * fy + r.y() * r.y() * area,
                  -s.xy_n_z - r.x() * fy - r.y() * fx + r.x() * r.y() * area};
  const WaterplaneMoments& w = h.waterplane;
  if (h.waterplane_area > 0.0) {
    h.center_of_flotation =
        Vec3(w.first_x / h.waterplane_area, w.first_y / h.waterplane_area, -r.z());
  }

  h.mass = options.mass.mass > 0.0 ? options.mass.mass : options.rho * h.volume;
  h.cog = options.mass.cog;
  const double rho_g = options.rho * options.g;
  const double m_g = h.mass * options.g;
  const Vec3& b = h.center_of_buoyancy;
  const Vec3& cg = h.cog;

  // WAMIT User Manual v7, section 3.1 (hydrostatic restoring), about the reference.
  auto& c = h.restoring;
  c.setZero();
  c(2, 2) = rho_g * h.waterplane_area;
  c(2, 3) = c(3, 2) = rho_g * w.first_y;
  c(2, 4) = c(4, 2) = -rho_g * w.first_x;
  c(3, 3) = rho_g * (w.second_yy + h.volume * b.z()) - m_g * cg.z();
  c(3, 4) = c(4, 3) = -rho_g * w.second_xy;
  c(4, 4) = rho_g * (w.second_xx + h.volume * b.z()) - m_g * cg.z();
  c(3, 5) = -rho_g * h.volume * b.x() + m_g * cg.x();
  c(4, 5) = -rho_g * h.volume * b.y() + m_g * cg.y();

  // Metacentric heights about axes through the centre of flotation F (parallel-axis theorem on
  // the waterplane: ∬(y - yF)² dA = ∬y² dA - Awp yF²).
  const Vec3& f = h.center_of_flotation;
  h.bm_transverse = (w.second_yy - h.waterplane_area * f.y() * f.y()) / h.volume;
  h.bm_longitudinal = (w.second_xx - h.waterplane_area * f.x() * f.x()) / h.volume;
  h.gm_transverse = b.z() + h.bm_transverse - cg.z();
  h.gm_longitudinal = b.z() + h.bm_longitudinal - cg.z();

  h.mass_matrix = rigid_body_mass_matrix(options.mass, h.mass);

  if (h.volume_spread > kVolumeSpreadThreshold) {
    h.warnings.push_back("the volume estimates V_x, V_y, V_z = " + number(s.volume.x()) + ", " +
                         number(s.volume.y()) + ", " + number(s.volume.z()) +
                         " m^3 differ by " + number(100.0 * h.volume_spread, 3) +
                         " %, more than " + number(100.0 * kVolumeSpreadThreshold) +
                         " %: the wetted surface may not be closed or consistently oriented");
  }
  const double displaced = options.rho * h.volume;
  if (options.mass.mass > 0.0 &&
      std::abs(h.mass - displaced) > kMassMismatchThreshold * displaced) {
    h.warnings.push_back("the mass " + number(h.mass) + " kg and rho V = " + number(displaced) +
                         " kg differ by " + number(100.0 * (h.mass - displaced) / displaced, 3) +
                         " %, more than the " + number(100.0 * kMassMismatchThreshold) +
                         " % threshold: the body does not float in equilibrium at this draft");
  }
  if (h.gm_transverse < 0.0) {
    h.warnings.push_back("GM transverse = " + number(h.gm_transverse) +
                         " m is negative: the body is unstable in roll");
  }
  if (h.gm_longitudinal < 0.0) {
    h.warnings.push_back("GM longitudinal = " + number(h.gm_longitudinal) +
                         " m is negative: the body is unstable in pitch");
  }
  return h;
}

}  // namespace hydrobem::meshes
