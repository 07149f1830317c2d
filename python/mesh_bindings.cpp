// Meshes as numpy arrays (meshes/mesh.hpp), their files (meshes/mesh_io.hpp), the generators (as
// a run file's [mesh] names them, run/run_file.hpp) and the hydrostatics (meshes/hydrostatics.hpp,
// the keys of `hydrobem hydrostatics --json`).
//
//   vertices  (N, 3) float, m
//   panels    (M, 4) int, 0-based vertex indices, a triangle repeating its third vertex (a (M, 3)
//             array of triangles is accepted too); the normal points out of the body by the right
//             hand rule over the vertex order, as in a GDF file
//   lid       (M,) bool, True for the lid panels of the interior free surface
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <string>

#include "core/error.hpp"
#include "meshes/generators.hpp"
#include "meshes/hydrostatics.hpp"
#include "meshes/mesh.hpp"
#include "meshes/mesh_io.hpp"
#include "python/bindings.hpp"
#include "python/conversions.hpp"
#include "run/run_file.hpp"
#include "run/run_pipeline.hpp"

namespace py = pybind11;

namespace hydrobem::python {
namespace {

using meshes::Mesh;

Mesh mesh_from_arrays(const py::array_t<double>& vertices, const py::array_t<long>& panels,
                      const std::optional<py::array_t<bool>>& lid, const std::string& name,
                      bool x_symmetry, bool y_symmetry) {
  if (vertices.ndim() != 2 || vertices.shape(1) != 3) {
    throw InputError("", 0, "vertices", "must be an (N, 3) array of coordinates (m)");
  }
  if (panels.ndim() != 2 || (panels.shape(1) != 4 && panels.shape(1) != 3)) {
    throw InputError("", 0, "panels", "must be an (M, 4) array of vertex indices, or (M, 3)");
  }
  Mesh mesh;
  mesh.name = name;
  mesh.symmetry = {x_symmetry, y_symmetry};
  const auto v = vertices.unchecked<2>();
  for (py::ssize_t i = 0; i < v.shape(0); ++i) {
    const meshes::Vec3 x(v(i, 0), v(i, 1), v(i, 2));
    if (!x.allFinite()) {
      throw InputError("", 0, "vertices", "vertex " + std::to_string(i) + " is not finite");
    }
    mesh.vertices.push_back(x);
  }
  const auto p = panels.unchecked<2>();
  for (py::ssize_t i = 0; i < p.shape(0); ++i) {
    meshes::Panel panel;
    for (int c = 0; c < 4; ++c) {
      const long index = p(i, std::min<py::ssize_t>(c, p.shape(1) - 1));
      if (index < 0 || index >= v.shape(0)) {
        throw InputError("", 0, "panels",
                         "panel " + std::to_string(i) + " names vertex " + std::to_string(index) +
                             ", not one of the " + std::to_string(v.shape(0)) + " vertices");
      }
      panel.vertex[static_cast<std::size_t>(c)] = static_cast<int>(index);
    }
    mesh.panels.push_back(panel);
  }
  if (lid) {
    if (lid->ndim() != 1 || lid->shape(0) != p.shape(0)) {
      throw InputError("", 0, "lid", "must be a bool array with one entry per panel");
    }
    const auto l = lid->unchecked<1>();
    for (py::ssize_t i = 0; i < l.shape(0); ++i) {
      if (l(i)) mesh.panels[static_cast<std::size_t>(i)].kind = meshes::PanelKind::Lid;
    }
  }
  return mesh;
}

py::array_t<double> vertex_array(const Mesh& mesh) {
  py::array_t<double> out({static_cast<py::ssize_t>(mesh.vertices.size()), py::ssize_t{3}});
  auto o = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int d = 0; d < 3; ++d) o(static_cast<py::ssize_t>(i), d) = mesh.vertices[i][d];
  }
  return out;
}

py::array_t<long> panel_array(const Mesh& mesh) {
  py::array_t<long> out({static_cast<py::ssize_t>(mesh.panels.size()), py::ssize_t{4}});
  auto o = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < mesh.panels.size(); ++i) {
    for (int c = 0; c < 4; ++c) o(static_cast<py::ssize_t>(i), c) = mesh.panels[i].vertex[c];
  }
  return out;
}

py::array_t<bool> lid_array(const Mesh& mesh) {
  py::array_t<bool> out(static_cast<py::ssize_t>(mesh.panels.size()));
  auto o = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < mesh.panels.size(); ++i) {
    o(static_cast<py::ssize_t>(i)) = mesh.panels[i].kind == meshes::PanelKind::Lid;
  }
  return out;
}

// A generator's mesh as a run file's [mesh] table describes it (run/run_pipeline.hpp's
// build_mesh); `symmetry` keeps only the part the generator stores (y >= 0, or a quarter).
Mesh generate(const std::string& generator, std::size_t panels, bool symmetry,
              const py::kwargs& dimensions) {
  run::RunSpec spec;
  run::BodySpec& body = spec.bodies.emplace_back();
  body.mesh.generator = meshes::generator_kind_from_string(generator);
  body.mesh.panels = panels;
  body.mesh.use_symmetry = symmetry;
  for (const auto& [key, value] : dimensions) {
    run::set_generator_dimension(body.mesh, py::str(key).cast<std::string>(), value.cast<double>());
  }
  return run::build_mesh(spec, body).mesh;
}

py::dict hydrostatics(const Mesh& mesh, double rho, double g, double mass,
                      const std::optional<Eigen::Vector3d>& cog,
                      const std::optional<Eigen::Vector3d>& gyration_radii,
                      const std::optional<Eigen::Matrix3d>& inertia, const std::string& integration) {
  meshes::HydrostaticsOptions options;
  options.rho = rho;
  options.g = g;
  options.mass.mass = mass;
  if (cog) options.mass.cog = *cog;
  options.mass.gyration_radii = gyration_radii;
  options.mass.inertia = inertia;
  options.integration = meshes::hydrostatics_integration_from_string(integration);
  const meshes::Hydrostatics h = meshes::compute_hydrostatics(mesh, options);
  const meshes::WaterplaneMoments& w = h.waterplane;
  py::dict moments;
  moments["x"] = w.first_x;
  moments["y"] = w.first_y;
  moments["xx"] = w.second_xx;
  moments["yy"] = w.second_yy;
  moments["xy"] = w.second_xy;
  py::dict out;
  out["mesh"] = mesh.name;
  out["wetted_panels"] = h.wetted_panels;
  out["rho"] = h.rho;
  out["g"] = h.g;
  out["integration"] = integration;
  out["volume"] = h.volume;
  out["volume_estimates"] = vector_array(h.volume_estimates);
  out["volume_spread"] = h.volume_spread;
  out["displacement_mass"] = h.rho * h.volume;
  out["center_of_buoyancy"] = vector_array(h.center_of_buoyancy);
  out["waterplane_area"] = h.waterplane_area;
  out["center_of_flotation"] = vector_array(h.center_of_flotation);
  out["waterplane_moments"] = moments;
  out["bm_transverse"] = h.bm_transverse;
  out["bm_longitudinal"] = h.bm_longitudinal;
  out["gm_transverse"] = h.gm_transverse;
  out["gm_longitudinal"] = h.gm_longitudinal;
  out["mass"] = h.mass;
  out["cog"] = vector_array(h.cog);
  out["restoring"] = matrix_array(h.restoring);
  out["mass_matrix"] = matrix_array(h.mass_matrix);
  out["warnings"] = h.warnings;
  return out;
}

}  // namespace

void bind_meshes(py::module_& module) {
  py::class_<Mesh>(module, "Mesh",
                   "A panel mesh: vertices (N, 3) in m, panels (M, 4) of 0-based vertex indices "
                   "(a triangle repeats its third vertex), lid (M,) True for lid panels")
      .def(py::init(&mesh_from_arrays), py::arg("vertices"), py::arg("panels"), py::kw_only(),
           py::arg("lid") = py::none(), py::arg("name") = "", py::arg("x_symmetry") = false,
           py::arg("y_symmetry") = false)
      .def_property_readonly("vertices", &vertex_array)
      .def_property_readonly("panels", &panel_array)
      .def_property_readonly("lid", &lid_array)
      .def_readonly("name", &Mesh::name)
      .def_readonly("source", &Mesh::source)
      .def_property_readonly("x_symmetry", [](const Mesh& m) { return m.symmetry.x_plane; })
      .def_property_readonly("y_symmetry", [](const Mesh& m) { return m.symmetry.y_plane; })
      .def("__len__", &Mesh::panel_count)
      .def("__repr__",
           [](const Mesh& m) {
             return "<hydrobem.Mesh '" + m.name + "': " + std::to_string(m.vertices.size()) +
                    " vertices, " + std::to_string(m.count(meshes::PanelKind::Body)) +
                    " body and " + std::to_string(m.count(meshes::PanelKind::Lid)) +
                    " lid panels" + (m.symmetry.copies() > 1 ? ", symmetric" : "") + ">";
           })
      .def(
          "write", [](const Mesh& m, const std::filesystem::path& path) {
            meshes::write_mesh(m, path.string());
          },
          py::arg("path"), "Writes the mesh in the format its extension names (.gdf, .stl, ...)");
  module.def(
      "read_mesh", [](const std::filesystem::path& path) { return meshes::read_mesh(path.string()); },
      py::arg("path"));
  module.def("generate_mesh", &generate, py::arg("generator"), py::arg("panels") = 1000,
             py::arg("symmetry") = false);
  module.def("generator_dimensions", [](const std::string& generator) {
    std::vector<std::string> names;
    for (auto name : run::generator_dimensions(meshes::generator_kind_from_string(generator)))
      names.emplace_back(name);
    return names;
  });
  module.def("hydrostatics", &hydrostatics, py::arg("mesh"), py::kw_only(), py::arg("rho") = 1025.0,
             py::arg("g") = 9.80665, py::arg("mass") = 0.0, py::arg("cog") = py::none(),
             py::arg("gyration_radii") = py::none(), py::arg("inertia") = py::none(),
             py::arg("integration") = "exact");
}

}  // namespace hydrobem::python
