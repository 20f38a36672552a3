// Writing a tessellated body to a mesh file chosen by its extension.
#pragma once

#include <string>

#include "human/body.h"
#include "human/mesh.h"

namespace human::widgets {

/// True for the extensions writeMesh() knows: .obj, .stl, .ply, .vtp, .glb (any case).
bool isMeshFormat(const std::string& path);

/// Writes `mesh` atomically in the format of `path`'s extension: VTK XML PolyData (.vtp, with
/// VTK's writer: Normals, uv and segment arrays) or libhuman's OBJ, STL, PLY and GLB writers.
/// Throws OutputError for an unknown extension or a file that cannot be written.
void writeMesh(const human::Mesh& mesh, const human::Body& body, const std::string& path);

}  // namespace human::widgets
