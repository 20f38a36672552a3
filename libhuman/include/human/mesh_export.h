// Mesh files without VTK: Wavefront OBJ, binary STL, binary PLY and glTF 2.0 binary (GLB), each
// keeping the analytic normals and which segment each triangle belongs to (docs/formats/export.md).
#pragma once

#include <string>
#include <vector>

#include "human/body.h"
#include "human/mesh.h"

namespace human {

/// The segment of each triangle: the segment of its first vertex (the ring row it starts on).
std::vector<int> triangleSegments(const Mesh& mesh);

/// OBJ text: v, vn and vt per vertex, then one group ("g <segment name>") of faces per segment.
std::string objText(const Mesh& mesh, const Body& body);
/// Binary STL: facet normals from the triangles, the segment index in each attribute word.
std::string stlBytes(const Mesh& mesh, const Body& body);
/// Binary little-endian PLY: x y z nx ny nz u v and an int "segment" per vertex; the segment
/// names in comments.
std::string plyBytes(const Mesh& mesh, const Body& body);
/// GLB: one node and mesh per segment, named after it (vertices on a seam appear in each
/// segment that uses them), POSITION, NORMAL and TEXCOORD_0, unsigned-int indices.
std::string glbBytes(const Mesh& mesh, const Body& body);

}  // namespace human
