#include "meshes/pnl_io.hpp"

#include <filesystem>
#include <unordered_map>

#include "core/error.hpp"
#include "core/text_reader.hpp"
#include "meshes/mesh_operations.hpp"

namespace hydrobem::meshes {
namespace {

constexpr double kMergeRelativeTolerance = 1e-6;  // as read_gdf
constexpr double kLidRelativeTolerance = 1e-6;

// The next line holding data: not blank, not a comment or a "----" banner.
std::vector<std::string_view> next_data_fields(TextReader& reader, std::string& line,
                                               const std::string& what) {
  while (true) {
    line = reader.require_line(what);
    const std::string_view t = trim(line);
    if (t.empty() || t.front() == '#' || t.front() == '-' || t.front() == '!') continue;
    return split_fields(line);
  }
}

// Maps the file's node ids to vertex indices and records where each panel starts.
class NodeTable {
 public:
  void add(TextReader& reader, long id, Mesh& mesh, const Vec3& x) {
    if (!index_.emplace(id, static_cast<int>(mesh.vertices.size())).second) {
      reader.fail("node " + std::to_string(id), "defined twice");
    }
    mesh.vertices.push_back(x);
  }
  int index(const TextReader& reader, long id, const std::string& field) const {
    const auto it = index_.find(id);
    if (it == index_.end()) reader.fail(field, "node " + std::to_string(id) + " is not defined");
    return it->second;
  }

 private:
  std::unordered_map<long, int> index_;
};

Vec3 read_point(const TextReader& reader, const std::vector<std::string_view>& f, std::size_t first,
                const std::string& name) {
  return Vec3(reader.to_double(f[first], name + " x"), reader.to_double(f[first + 1], name + " y"),
              reader.to_double(f[first + 2], name + " z"));
}

void finish(Mesh& mesh, const std::string& path) {
  mesh.source = path;
  if (mesh.name.empty()) mesh.name = std::filesystem::path(path).stem().string();
  const double diagonal = bounding_box_diagonal(mesh);
  merge_duplicate_vertices(mesh, kMergeRelativeTolerance * diagonal);  // a repeated corner
                                                                       // becomes a triangle
  mark_waterplane_lids(mesh, kLidRelativeTolerance * diagonal);
}

}  // namespace

Mesh read_hams_pnl(const std::string& path) {
  TextReader reader(path);
  Mesh mesh;
  std::string line;
  auto f = next_data_fields(reader, line, "NPAN NNODE ISX ISY");
  if (f.size() < 4) reader.fail("NPAN NNODE ISX ISY", "expected 4 integers");
  const long npan = reader.to_long(f[0], "NPAN");
  const long nnode = reader.to_long(f[1], "NNODE");
  const long isx = reader.to_long(f[2], "ISX");
  const long isy = reader.to_long(f[3], "ISY");
  if (npan < 1) reader.fail("NPAN", "must be >= 1, found " + std::to_string(npan));
  if (nnode < 3) reader.fail("NNODE", "must be >= 3, found " + std::to_string(nnode));
  if (isx != 0 && isx != 1) reader.fail("ISX", "must be 0 or 1, found " + std::to_string(isx));
  if (isy != 0 && isy != 1) reader.fail("ISY", "must be 0 or 1, found " + std::to_string(isy));
  mesh.symmetry = {isx == 1, isy == 1};

  NodeTable nodes;
  for (long n = 0; n < nnode; ++n) {
    const std::string name = "node " + std::to_string(n + 1);
    f = next_data_fields(reader, line, name);
    if (f.size() < 4) reader.fail(name, "expected: node_number x y z");
    nodes.add(reader, reader.to_long(f[0], name + " number"), mesh, read_point(reader, f, 1, name));
  }
  for (long p = 0; p < npan; ++p) {
    const std::string name = "panel " + std::to_string(p + 1);
    f = next_data_fields(reader, line, name);
    const long corners = f.size() >= 2 ? reader.to_long(f[1], name + " number_of_vertices") : 0;
    if (corners != 3 && corners != 4) reader.fail(name, "number_of_vertices must be 3 or 4");
    if (f.size() < static_cast<std::size_t>(2 + corners)) {
      reader.fail(name, "expected " + std::to_string(corners) + " vertex numbers");
    }
    Panel panel;
    for (int k = 0; k < 4; ++k) {
      const int source = k < corners ? k : 2;  // a triangle repeats its third corner
      const std::string field = name + " vertex " + std::to_string(source + 1);
      panel.vertex[k] = nodes.index(reader, reader.to_long(f[2 + source], field), field);
    }
    mesh.panels.push_back(panel);
    mesh.panel_line.push_back(reader.line_number());
  }
  finish(mesh, path);
  return mesh;
}

Mesh read_nemoh_dat(const std::string& path) {
  TextReader reader(path);
  Mesh mesh;
  std::string line;
  auto f = next_data_fields(reader, line, "header");
  if (f.size() < 2) reader.fail("header", "expected '2 ISYM'");
  const long isym = reader.to_long(f[1], "ISYM");
  if (isym != 0 && isym != 1) reader.fail("ISYM", "must be 0 or 1, found " + std::to_string(isym));
  mesh.symmetry.y_plane = isym == 1;

  NodeTable nodes;
  while (true) {
    f = next_data_fields(reader, line, "node (or the closing '0' line)");
    if (f.empty()) reader.fail("node number", "expected: node_number x y z, or the closing '0' line");
    const long id = reader.to_long(f[0], "node number");
    if (id == 0) break;
    const std::string name = "node " + std::to_string(id);
    if (f.size() < 4) reader.fail(name, "expected: node_number x y z");
    nodes.add(reader, id, mesh, read_point(reader, f, 1, name));
  }
  while (true) {
    const std::string name = "panel " + std::to_string(mesh.panels.size() + 1);
    f = next_data_fields(reader, line, name + " (or the closing '0 0 0 0' line)");
    if (f.size() < 4) reader.fail(name, "expected 4 node numbers");
    if (reader.to_long(f[0], name + " vertex 1") == 0) break;
    Panel panel;
    for (int k = 0; k < 4; ++k) {
      const std::string field = name + " vertex " + std::to_string(k + 1);
      panel.vertex[k] = nodes.index(reader, reader.to_long(f[k], field), field);
    }
    mesh.panels.push_back(panel);
    mesh.panel_line.push_back(reader.line_number());
  }
  if (mesh.panels.empty()) reader.fail("panels", "the file defines no panels");
  finish(mesh, path);
  return mesh;
}

}  // namespace hydrobem::meshes
