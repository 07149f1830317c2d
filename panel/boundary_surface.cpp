#include "panel/boundary_surface.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"
#include "green/panel_quadrature.hpp"
#include "meshes/lid.hpp"
#include "meshes/mesh_operations.hpp"
#include "panel/rigid_body_modes.hpp"

namespace hydrobem::panel {

void PanelSet::add(const std::array<Eigen::Vector3d, 4>& c) {
  const meshes::PanelGeometry geometry = meshes::panel_geometry(c);
  corners.push_back(c);
  flat.push_back(green::make_flat_panel(c));
  multipole.push_back(green::make_panel_multipole(flat.back()));
  const green::PanelMultipole& m = multipole.back();
  Eigen::Matrix<double, 3, 2> axes;
  axes << m.e1, m.e2;
  second_moment.push_back(axes * m.second_moment * axes.transpose());
  centroid.push_back(geometry.centroid);
  normal.push_back(geometry.normal);
  area.push_back(geometry.area);
  size.push_back(geometry.size);
  const green::detail::BilinearPanel bilinear{c};
  for (int n = 1; n <= kMaxStoredOrder; ++n) {
    const green::GaussLegendreRule gauss = green::gauss_legendre(n);
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < n; ++k) {
        const double u = gauss.node[i], v = gauss.node[k];
        rule[static_cast<std::size_t>(n - 1)].push_back(
            {bilinear.point(u, v), gauss.weight[i] * gauss.weight[k] * bilinear.jacobian(u, v)});
      }
    }
  }
}

namespace {
// Generated lid panels are this many times the median body panel: the lid only has to suppress
// the interior eigenmodes (its unknowns vanish for the true solution), so it can be coarser than
// the body, and its unknowns add to every LU.
constexpr double kLidSizeFactor = 2.0;

double median_size(const meshes::Mesh& mesh) {
  std::vector<double> sizes;
  const auto geometry = meshes::panel_geometry(mesh);
  for (std::size_t i = 0; i < geometry.size(); ++i) {
    if (mesh.panels[i].kind == meshes::PanelKind::Body) sizes.push_back(geometry[i].size);
  }
  HYDROBEM_VERIFY(!sizes.empty(), "mesh has no body panels");
  std::nth_element(sizes.begin(), sizes.begin() + sizes.size() / 2, sizes.end());
  return sizes[sizes.size() / 2];
}
}  // namespace

namespace {

// The mesh as solved: expanded unless `keep_symmetry`, with a generated lid when one is wanted and
// the mesh has none.
meshes::Mesh prepared(const meshes::Mesh& input, bool keep_symmetry, const SolverOptions& options) {
  meshes::Mesh mesh = keep_symmetry ? input : meshes::expand_symmetry(input);
  if (mesh.count(meshes::PanelKind::Body) == 0) {
    throw InputError(mesh.name, 0, "panels", "the mesh has no wetted body panels");
  }
  const bool has_lid = mesh.count(meshes::PanelKind::Lid) > 0;
  if (has_lid && options.remove_irregular_frequencies && options.lid_panel_size > 0.0) {
    throw InputError(mesh.name, 0, "lid_panel_size",
                     "the mesh has its own " + std::to_string(mesh.count(meshes::PanelKind::Lid)) +
                         " lid panels: a lid panel size applies to a generated lid only");
  }
  if (options.remove_irregular_frequencies && !has_lid) {
    meshes::LidOptions lid_options;
    lid_options.panel_size =
        options.lid_panel_size > 0.0 ? options.lid_panel_size : kLidSizeFactor * median_size(mesh);
    mesh = meshes::add_lid(mesh, lid_options);
  }
  return mesh;
}

// Appends the body and lid panels of one body's mesh; returns its body panel count.
std::size_t append_panels(const meshes::Mesh& mesh, const SolverOptions& options,
                          BoundarySurface& surface) {
  const double height_tolerance = 1e-6 * meshes::bounding_box_diagonal(mesh);
  std::size_t added = 0;
  for (std::size_t i = 0; i < mesh.panel_count(); ++i) {
    const auto corners = mesh.corners(i);
    if (mesh.panels[i].kind == meshes::PanelKind::Lid) {
      if (options.remove_irregular_frequencies) surface.lid.add(corners);
      continue;
    }
    for (const auto& c : corners) {
      if (c.z() > height_tolerance) {
        throw InputError(mesh.name, 0, "panel " + std::to_string(i + 1),
                         "vertex above the waterline (z = " + std::to_string(c.z()) +
                             " m): clip the mesh at z = 0 first");
      }
    }
    surface.body.add(corners);
    ++added;
  }
  return added;
}

BoundarySurface build(const std::vector<const meshes::Mesh*>& bodies, const SolverOptions& options) {
  options.validate();
  HYDROBEM_VERIFY(!bodies.empty(), "no body");
  // A symmetry plane serves several bodies when every body keeps it (each is its own mirror
  // image, so the image of a body's mode is a mode of that body).
  const bool keep_symmetry =
      options.use_symmetry &&
      std::all_of(bodies.begin(), bodies.end(), [&](const meshes::Mesh* body) {
        return body->symmetry.x_plane == bodies.front()->symmetry.x_plane &&
               body->symmetry.y_plane == bodies.front()->symmetry.y_plane;
      });
  BoundarySurface surface;
  for (const meshes::Mesh* body : bodies) {
    const meshes::Mesh mesh = prepared(*body, keep_symmetry, options);
    surface.symmetry = mesh.symmetry;
    surface.body_panels.push_back(append_panels(mesh, options, surface));
  }
  surface.mode_normal.setZero(static_cast<Eigen::Index>(surface.body.count()),
                              6 * static_cast<Eigen::Index>(bodies.size()));
  std::size_t first = 0;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    for (std::size_t i = first; i < first + surface.body_panels[b]; ++i) {
      surface.mode_normal.block<1, 6>(static_cast<Eigen::Index>(i), 6 * static_cast<Eigen::Index>(b)) =
          rigid_body_normal(surface.body.centroid[i], surface.body.normal[i]).transpose();
    }
    first += surface.body_panels[b];
  }
  return surface;
}

}  // namespace

BoundarySurface build_boundary_surface(const meshes::Mesh& mesh, const SolverOptions& options) {
  return build({&mesh}, options);
}

BoundarySurface build_boundary_surface(const std::vector<meshes::Mesh>& bodies,
                                       const SolverOptions& options) {
  std::vector<const meshes::Mesh*> pointers;
  for (const meshes::Mesh& body : bodies) pointers.push_back(&body);
  return build(pointers, options);
}

}  // namespace hydrobem::panel
