#pragma once
// Mesh files through the Open Asset Import Library (assimp 5.2): every format assimp reads (STL
// ascii and binary, OBJ, PLY, OFF, 3DS, COLLADA, glTF, ...), and STL, OBJ and PLY written with
// its exporter.
//
// Reading: the scene validated by assimp (aiProcess_ValidateDataStructure: face indices within
// the vertex list, ...), all meshes of the file with their node transforms applied
// (aiProcess_PreTransformVertices), identical vertices joined (aiProcess_JoinIdenticalVertices)
// and then vertices within 1e-6 of the bounding-box diagonal merged. Faces are NOT triangulated:
// quadrilaterals stay quadrilaterals (OBJ and PLY keep them; STL has only triangles), polygons
// with more than 4 corners are split into a fan of triangles around their first corner, and
// points and lines are skipped. Vertex order is kept, so normals follow the file's winding
// (counter-clockwise seen from outside for STL/OBJ/PLY: out of the body). Coordinates are taken
// as metres, z up. Panels with all corners on z = 0 become lid panels, as for GDF files.
// No symmetry: these formats store the whole body.
//
// Writing: the whole body (a half or quarter mesh is expanded first), lid panels included.
// STL holds only triangles, so each quadrilateral is written as two triangles split along its
// 1-3 diagonal; OBJ (without a material file) and PLY keep quadrilaterals.
#include <string>

#include "meshes/mesh.hpp"

namespace hydrobem::meshes {

// Throws InputError(path, 0, ...) when the file is missing, assimp cannot read it (with
// assimp's message), it holds no faces, a vertex is NaN or infinite or a face names a vertex
// that does not exist. A PLY file's header is checked first (meshes/ply_header.hpp: assimp hangs
// on some broken ones), with the line of the fault.
Mesh read_with_assimp(const std::string& path);

enum class ExportFormat { StlAscii, StlBinary, Obj, PlyAscii, PlyBinary };
std::string to_string(ExportFormat format);  // "stl", "stlb", "obj", "ply", "plyb"
// Throws InputError naming the text and the choices when it is none of them.
ExportFormat export_format_from_string(const std::string& text);

// Writes the mesh with assimp's exporter, atomically (temporary file, then rename).
void write_with_assimp(const Mesh& mesh, const std::string& path, ExportFormat format);

}  // namespace hydrobem::meshes
