#include "human/mesh_export.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <sstream>

#include "human/format.h"
#include "human/json.h"

namespace human {
namespace {

template <typename T>
void put(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));  // the machines this builds for are little-endian
  out.append(b, sizeof(T));
}

std::string segmentName(const Body& body, int s) {
  return s >= 0 && s < body.size() ? body.segment(s).name : "segment_" + std::to_string(s);
}

// Triangles grouped by segment, in segment order, each group in mesh order.
std::vector<std::vector<int>> trianglesBySegment(const Mesh& mesh, int segments) {
  std::vector<std::vector<int>> groups(std::max(segments, 1));
  const std::vector<int> seg = triangleSegments(mesh);
  for (size_t t = 0; t < seg.size(); ++t) {
    const int s = seg[t] >= 0 && seg[t] < segments ? seg[t] : 0;
    groups[s].push_back(static_cast<int>(t));
  }
  return groups;
}

}  // namespace

std::vector<int> triangleSegments(const Mesh& mesh) {
  std::vector<int> out(mesh.triangles.size());
  for (size_t t = 0; t < out.size(); ++t) out[t] = mesh.segment[mesh.triangles[t][0]];
  return out;
}

std::string objText(const Mesh& mesh, const Body& body) {
  std::string o;
  o.reserve(mesh.positions.size() * 110 + mesh.triangles.size() * 40);
  o += "# human: " + (body.name.empty() ? std::string("(unnamed)") : body.name) +
       "; metres, z up, the figure faces +y\n";
  char buf[160];
  for (const auto& p : mesh.positions) {
    std::snprintf(buf, sizeof buf, "v %.9g %.9g %.9g\n", p.x(), p.y(), p.z());
    o += buf;
  }
  for (const auto& n : mesh.normals) {
    std::snprintf(buf, sizeof buf, "vn %.7g %.7g %.7g\n", n.x(), n.y(), n.z());
    o += buf;
  }
  for (const auto& t : mesh.uv) {
    std::snprintf(buf, sizeof buf, "vt %.7g %.7g\n", t.x(), t.y());
    o += buf;
  }
  const auto groups = trianglesBySegment(mesh, body.size());
  for (size_t s = 0; s < groups.size(); ++s) {
    if (groups[s].empty()) continue;
    o += "g " + segmentName(body, static_cast<int>(s)) + "\n";
    for (int t : groups[s]) {
      const auto& tri = mesh.triangles[t];
      std::snprintf(buf, sizeof buf, "f %d/%d/%d %d/%d/%d %d/%d/%d\n", tri[0] + 1, tri[0] + 1,
                    tri[0] + 1, tri[1] + 1, tri[1] + 1, tri[1] + 1, tri[2] + 1, tri[2] + 1,
                    tri[2] + 1);
      o += buf;
    }
  }
  return o;
}

std::string stlBytes(const Mesh& mesh, const Body& body) {
  std::string o;
  std::string header = "human " + body.name + " (binary STL; attribute = segment index)";
  header.resize(80, ' ');
  o += header;
  put<uint32_t>(o, static_cast<uint32_t>(mesh.triangles.size()));
  const std::vector<int> seg = triangleSegments(mesh);
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d &a = mesh.positions[tri[0]], &b = mesh.positions[tri[1]],
                          &c = mesh.positions[tri[2]];
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    const Eigen::Vector3d n = cross.norm() > 0 ? Eigen::Vector3d(cross.normalized()) : cross;
    for (const Eigen::Vector3d* v : {&n, &a, &b, &c}) {
      for (int k = 0; k < 3; ++k) put<float>(o, static_cast<float>((*v)[k]));
    }
    put<uint16_t>(o, static_cast<uint16_t>(std::clamp(seg[t], 0, 65535)));
  }
  return o;
}

std::string plyBytes(const Mesh& mesh, const Body& body) {
  std::ostringstream h;
  h << "ply\nformat binary_little_endian 1.0\ncomment human: "
    << (body.name.empty() ? "(unnamed)" : body.name) << "; metres, z up, the figure faces +y\n";
  for (int s = 0; s < body.size(); ++s)
    h << "comment segment " << s << " " << segmentName(body, s) << "\n";
  h << "element vertex " << mesh.positions.size() << "\n"
    << "property float x\nproperty float y\nproperty float z\n"
    << "property float nx\nproperty float ny\nproperty float nz\n"
    << "property float u\nproperty float v\nproperty int segment\n"
    << "element face " << mesh.triangles.size() << "\n"
    << "property list uchar int vertex_indices\nend_header\n";
  std::string o = h.str();
  o.reserve(o.size() + mesh.positions.size() * 36 + mesh.triangles.size() * 13);
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    for (int k = 0; k < 3; ++k) put<float>(o, static_cast<float>(mesh.positions[i][k]));
    for (int k = 0; k < 3; ++k) put<float>(o, static_cast<float>(mesh.normals[i][k]));
    for (int k = 0; k < 2; ++k) put<float>(o, static_cast<float>(mesh.uv[i][k]));
    put<int32_t>(o, mesh.segment[i]);
  }
  for (const auto& t : mesh.triangles) {
    put<uint8_t>(o, 3);
    for (int k = 0; k < 3; ++k) put<int32_t>(o, t[k]);
  }
  return o;
}

std::string glbBytes(const Mesh& mesh, const Body& body) {
  // glTF 2.0: a 12-byte header, a JSON chunk (padded with spaces) and a BIN chunk (padded with
  // zeros), each chunk's length a multiple of 4. Per segment: its own vertices (positions,
  // normals, uv as float32, each in a bufferView of its own) and uint32 indices.
  const auto groups = trianglesBySegment(mesh, body.size());
  std::string bin;
  std::ostringstream views, accessors, meshes, nodes;
  int view = 0, accessor = 0, meshCount = 0;
  std::vector<int> nodeIds;
  auto addView = [&](size_t offset, size_t length, int target) {
    views << (view ? "," : "") << "{\"buffer\":0,\"byteOffset\":" << offset
          << ",\"byteLength\":" << length << ",\"target\":" << target << "}";
    return view++;
  };
  auto addAccessor = [&](int v, int componentType, size_t count, const char* type,
                         const std::string& extra) {
    accessors << (accessor ? "," : "") << "{\"bufferView\":" << v
              << ",\"componentType\":" << componentType << ",\"count\":" << count << ",\"type\":\""
              << type << "\"" << extra << "}";
    return accessor++;
  };
  for (size_t s = 0; s < groups.size(); ++s) {
    if (groups[s].empty()) continue;
    std::vector<int> local(mesh.positions.size(), -1), used;
    for (int t : groups[s]) {
      for (int k = 0; k < 3; ++k) {
        const int v = mesh.triangles[t][k];
        if (local[v] < 0) {
          local[v] = static_cast<int>(used.size());
          used.push_back(v);
        }
      }
    }
    Eigen::Vector3f lo = mesh.positions[used[0]].cast<float>(), hi = lo;
    const size_t posAt = bin.size();
    for (int v : used) {
      const Eigen::Vector3f p = mesh.positions[v].cast<float>();
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
      for (int k = 0; k < 3; ++k) put<float>(bin, p[k]);
    }
    const size_t norAt = bin.size();
    for (int v : used) {
      Eigen::Vector3f n = mesh.normals[v].cast<float>();
      if (n.norm() > 0) n.normalize();  // glTF asks for unit normals
      for (int k = 0; k < 3; ++k) put<float>(bin, n[k]);
    }
    const size_t uvAt = bin.size();
    for (int v : used) {
      put<float>(bin, static_cast<float>(mesh.uv[v].x()));
      put<float>(bin, static_cast<float>(mesh.uv[v].y()));
    }
    const size_t idxAt = bin.size();
    for (int t : groups[s]) {
      for (int k = 0; k < 3; ++k)
        put<uint32_t>(bin, static_cast<uint32_t>(local[mesh.triangles[t][k]]));
    }
    const size_t end = bin.size();
    const size_t n = used.size();
    auto f = [](float x) { return formatNumber(x); };
    const std::string bounds = ",\"min\":[" + f(lo.x()) + "," + f(lo.y()) + "," + f(lo.z()) +
                               "],\"max\":[" + f(hi.x()) + "," + f(hi.y()) + "," + f(hi.z()) + "]";
    const int pos = addAccessor(addView(posAt, norAt - posAt, 34962), 5126, n, "VEC3", bounds);
    const int nor = addAccessor(addView(norAt, uvAt - norAt, 34962), 5126, n, "VEC3", "");
    const int uv = addAccessor(addView(uvAt, idxAt - uvAt, 34962), 5126, n, "VEC2", "");
    const int idx =
        addAccessor(addView(idxAt, end - idxAt, 34963), 5125, 3 * groups[s].size(), "SCALAR", "");
    const std::string name = json::quote(segmentName(body, static_cast<int>(s)));
    meshes << (meshCount ? "," : "") << "{\"name\":" << name
           << ",\"primitives\":[{\"attributes\":{\"POSITION\":" << pos << ",\"NORMAL\":" << nor
           << ",\"TEXCOORD_0\":" << uv << "},\"indices\":" << idx
           << ",\"mode\":4,\"material\":0}]}";
    nodes << (meshCount ? "," : "") << "{\"name\":" << name << ",\"mesh\":" << meshCount << "}";
    nodeIds.push_back(meshCount++);
  }
  // The figure is z up facing +y; a glTF asset is y up facing +z: half a turn about (0,1,1)
  // takes z to y, y to z and x (the figure's right) to -x.
  std::ostringstream j;
  j << "{\"asset\":{\"version\":\"2.0\",\"generator\":\"human\"},\"scene\":0,"
    << "\"scenes\":[{\"name\":" << json::quote(body.name) << ",\"nodes\":[" << meshCount << "]}],"
    << "\"nodes\":[" << nodes.str() << (meshCount ? "," : "")
    << "{\"name\":" << json::quote(body.name.empty() ? std::string("human") : body.name)
    << ",\"rotation\":[0,0.7071067811865476,0.7071067811865476,0],\"children\":[";
  for (size_t k = 0; k < nodeIds.size(); ++k) j << (k ? "," : "") << nodeIds[k];
  j << "]}],\"meshes\":[" << meshes.str() << "],"
    << "\"materials\":[{\"name\":\"skin\",\"pbrMetallicRoughness\":{\"baseColorFactor\":"
       "[0.86,0.63,0.5,1],\"metallicFactor\":0,\"roughnessFactor\":0.6}}],"
    << "\"accessors\":[" << accessors.str() << "],\"bufferViews\":[" << views.str() << "],"
    << "\"buffers\":[{\"byteLength\":" << bin.size() << "}]}";
  std::string jsonChunk = j.str();
  while (jsonChunk.size() % 4) jsonChunk += ' ';
  while (bin.size() % 4) bin += '\0';
  std::string o;
  put<uint32_t>(o, 0x46546C67);  // "glTF"
  put<uint32_t>(o, 2);
  put<uint32_t>(o, static_cast<uint32_t>(12 + 8 + jsonChunk.size() + 8 + bin.size()));
  put<uint32_t>(o, static_cast<uint32_t>(jsonChunk.size()));
  put<uint32_t>(o, 0x4E4F534A);  // "JSON"
  o += jsonChunk;
  put<uint32_t>(o, static_cast<uint32_t>(bin.size()));
  put<uint32_t>(o, 0x004E4942);  // "BIN\0"
  o += bin;
  return o;
}

}  // namespace human
