#include "meshes/assimp_io.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <memory>
#include <system_error>

#include "core/error.hpp"
#include "meshes/mesh_operations.hpp"
#include "meshes/ply_header.hpp"

namespace hydrobem::meshes {
namespace {

constexpr double kMergeRelativeTolerance = 1e-6;
constexpr double kLidRelativeTolerance = 1e-6;

struct FormatName {
  ExportFormat format;
  const char* name;  // assimp's exporter id; also the text accepted by from_string
};
constexpr std::array<FormatName, 5> kFormats{{{ExportFormat::StlAscii, "stl"},
                                              {ExportFormat::StlBinary, "stlb"},
                                              {ExportFormat::Obj, "obj"},
                                              {ExportFormat::PlyAscii, "ply"},
                                              {ExportFormat::PlyBinary, "plyb"}}};

// assimp's exporter id: OBJ goes without the .mtl material file the plain "obj" exporter
// writes beside it.
std::string assimp_id(ExportFormat format) {
  return format == ExportFormat::Obj ? "objnomtl" : to_string(format);
}

bool triangles_only(ExportFormat format) {
  return format == ExportFormat::StlAscii || format == ExportFormat::StlBinary;
}

// Builds an assimp scene holding the mesh as one aiMesh with one default material. The scene
// owns everything it points to (aiScene's destructor frees it).
std::unique_ptr<aiScene> make_scene(const Mesh& mesh, bool split_quads) {
  auto scene = std::make_unique<aiScene>();
  scene->mRootNode = new aiNode();
  scene->mRootNode->mNumMeshes = 1;
  scene->mRootNode->mMeshes = new unsigned[1]{0};
  scene->mNumMaterials = 1;
  scene->mMaterials = new aiMaterial* [1] { new aiMaterial() };
  scene->mNumMeshes = 1;
  auto* out = new aiMesh();
  scene->mMeshes = new aiMesh* [1] { out };
  out->mMaterialIndex = 0;
  out->mNumVertices = static_cast<unsigned>(mesh.vertices.size());
  out->mVertices = new aiVector3D[out->mNumVertices];
  for (unsigned i = 0; i < out->mNumVertices; ++i) {
    const Vec3& x = mesh.vertices[i];
    out->mVertices[i] = aiVector3D(static_cast<ai_real>(x.x()), static_cast<ai_real>(x.y()),
                                   static_cast<ai_real>(x.z()));
  }
  std::vector<std::vector<unsigned>> faces;
  for (const Panel& p : mesh.panels) {
    const auto v = [&p](int k) { return static_cast<unsigned>(p.vertex[k]); };
    if (p.is_triangle()) {
      faces.push_back({v(0), v(1), v(2)});
    } else if (split_quads) {
      faces.push_back({v(0), v(1), v(2)});
      faces.push_back({v(0), v(2), v(3)});
    } else {
      faces.push_back({v(0), v(1), v(2), v(3)});
    }
  }
  out->mNumFaces = static_cast<unsigned>(faces.size());
  out->mFaces = new aiFace[out->mNumFaces];
  bool any_quad = false;
  for (unsigned f = 0; f < out->mNumFaces; ++f) {
    aiFace& face = out->mFaces[f];
    face.mNumIndices = static_cast<unsigned>(faces[f].size());
    face.mIndices = new unsigned[face.mNumIndices];
    std::copy(faces[f].begin(), faces[f].end(), face.mIndices);
    any_quad = any_quad || face.mNumIndices == 4;
  }
  out->mPrimitiveTypes = aiPrimitiveType_TRIANGLE | (any_quad ? aiPrimitiveType_POLYGON : 0);
  return scene;
}

}  // namespace

std::string to_string(ExportFormat format) {
  for (const auto& f : kFormats) {
    if (f.format == format) return f.name;
  }
  return "";
}

ExportFormat export_format_from_string(const std::string& text) {
  for (const auto& f : kFormats) {
    if (text == f.name) return f.format;
  }
  throw InputError("", 0, "format", "'" + text + "' is not one of: stl, stlb, obj, ply, plyb");
}

Mesh read_with_assimp(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path, 0, "", "cannot open file (missing or unreadable)");
  }
  if (looks_like_ply(path)) check_ply_header(path);  // assimp's PLY reader hangs on some headers
  Assimp::Importer importer;
  // aiProcess_ValidateDataStructure runs first (before the other steps): without it a face
  // index beyond the vertex list crashed assimp's JoinIdenticalVertices (fuzz_ply).
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_ValidateDataStructure | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
  if (scene == nullptr) {
    throw InputError(path, 0, "", std::string("cannot read mesh: ") + importer.GetErrorString());
  }
  Mesh mesh;
  mesh.source = path;
  mesh.name = std::filesystem::path(path).stem().string();
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* in = scene->mMeshes[m];
    const int base = static_cast<int>(mesh.vertices.size());
    for (unsigned i = 0; i < in->mNumVertices; ++i) {
      const aiVector3D& x = in->mVertices[i];
      if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z))
        throw InputError(path, 0, "vertex " + std::to_string(mesh.vertices.size() + 1), "NaN or infinite coordinate");
      mesh.vertices.emplace_back(x.x, x.y, x.z);
    }
    for (unsigned f = 0; f < in->mNumFaces; ++f) {
      const aiFace& face = in->mFaces[f];
      for (unsigned k = 0; k < face.mNumIndices; ++k)
        if (face.mIndices[k] >= in->mNumVertices)
          throw InputError(path, 0, "face " + std::to_string(f + 1), "vertex index beyond the vertex list");
      const auto v = [&](unsigned k) { return base + static_cast<int>(face.mIndices[k]); };
      if (face.mNumIndices == 3) {
        mesh.panels.push_back({{v(0), v(1), v(2), v(2)}, PanelKind::Body});
      } else if (face.mNumIndices == 4) {
        mesh.panels.push_back({{v(0), v(1), v(2), v(3)}, PanelKind::Body});
      } else {
        for (unsigned k = 1; k + 1 < face.mNumIndices; ++k) {
          mesh.panels.push_back({{v(0), v(k), v(k + 1), v(k + 1)}, PanelKind::Body});
        }
      }
    }
  }
  if (mesh.panels.empty()) throw InputError(path, 0, "", "the file holds no faces");
  const double diagonal = bounding_box_diagonal(mesh);
  merge_duplicate_vertices(mesh, kMergeRelativeTolerance * diagonal);
  mark_waterplane_lids(mesh, kLidRelativeTolerance * diagonal);
  return mesh;
}

void write_with_assimp(const Mesh& mesh, const std::string& path, ExportFormat format) {
  const Mesh full = expand_symmetry(mesh);
  const std::unique_ptr<aiScene> scene = make_scene(full, triangles_only(format));
  const std::filesystem::path target(path);
  const std::filesystem::path temporary =
      target.parent_path() / (target.filename().string() + ".part");
  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), assimp_id(format), temporary.string()) != AI_SUCCESS) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw InputError(path, 0, "", std::string("cannot write mesh: ") + exporter.GetErrorString());
  }
  std::error_code ec;
  std::filesystem::rename(temporary, target, ec);
  if (ec) throw InputError(path, 0, "", "cannot write mesh: " + ec.message());
}

}  // namespace hydrobem::meshes
