// Round trips of the mesh files through VTK's readers: the same vertex count, bounds and
// normals come back, and the per-segment groups or ids are there.
#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkCompositeDataIterator.h>
#include <vtkDataArray.h>
#include <vtkGLTFReader.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkXMLPolyDataReader.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <set>

#include "human/io.h"
#include "human/mesh_export.h"
#include "human/posture.h"
#include "human/tessellate.h"
#include "human/widgets/mesh_writer.h"

using namespace human;

namespace {

struct Fixture {
  Body body;
  Mesh mesh;
  MeshMeasures measures;
};

const Fixture& posedFigure() {
  static const Fixture f = [] {
    Fixture x;
    x.body = loadBody(std::string(HUMAN_DATA_DIR) + "/default.json");
    x.body.segment(x.body.find("right_shank")).pose.x() = -1.0;
    x.body.segment(x.body.find("left_upper_arm")).pose = Eigen::Vector3d(-0.5, 0.3, 0.2);
    Tessellator t(5);
    x.mesh = t.build(x.body);
    x.measures = measure(x.mesh);
    return x;
  }();
  return f;
}

std::string path(const char* name) { return ::testing::TempDir() + "/export_" + name; }

std::string bytesOf(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void expectBounds(const double b[6], const MeshMeasures& m, double tol) {
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(b[2 * a], m.boundsMin[a], tol) << "axis " << a;
    EXPECT_NEAR(b[2 * a + 1], m.boundsMax[a], tol) << "axis " << a;
  }
}

// Largest difference between the normals read back and the mesh's, matched by vertex index.
double worstNormal(vtkDataArray* normals, const Mesh& mesh) {
  double worst = 0;
  for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); ++i) {
    double n[3];
    normals->GetTuple(i, n);
    worst = std::max(worst, (Eigen::Vector3d(n[0], n[1], n[2]) - mesh.normals[i]).norm());
  }
  return worst;
}

}  // namespace

TEST(ExportRoundTrip, VtpKeepsPointsNormalsAndSegmentsExactly) {
  const Fixture& f = posedFigure();
  widgets::writeMesh(f.mesh, f.body, path("a.vtp"));
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(path("a.vtp").c_str());
  r->Update();
  vtkPolyData* p = r->GetOutput();
  ASSERT_EQ(p->GetNumberOfPoints(), static_cast<vtkIdType>(f.mesh.positions.size()));
  EXPECT_EQ(p->GetNumberOfPolys(), static_cast<vtkIdType>(f.mesh.triangles.size()));
  expectBounds(p->GetBounds(), f.measures, 0);
  ASSERT_NE(p->GetPointData()->GetNormals(), nullptr);
  EXPECT_LT(worstNormal(p->GetPointData()->GetNormals(), f.mesh), 1e-6);
  vtkDataArray* seg = p->GetPointData()->GetArray("segment");
  ASSERT_NE(seg, nullptr);
  for (vtkIdType i = 0; i < seg->GetNumberOfTuples(); i += 97) {
    EXPECT_EQ(seg->GetTuple1(i), f.mesh.segment[i]);
  }
}

TEST(ExportRoundTrip, ObjKeepsPointsNormalsAndOneGroupPerSegment) {
  const Fixture& f = posedFigure();
  widgets::writeMesh(f.mesh, f.body, path("a.obj"));
  vtkNew<vtkOBJReader> r;
  r->SetFileName(path("a.obj").c_str());
  r->Update();
  vtkPolyData* p = r->GetOutput();
  ASSERT_EQ(p->GetNumberOfPoints(), static_cast<vtkIdType>(f.mesh.positions.size()));
  EXPECT_EQ(p->GetNumberOfPolys(), static_cast<vtkIdType>(f.mesh.triangles.size()));
  expectBounds(p->GetBounds(), f.measures, 1e-6);  // VTK reads OBJ into float
  ASSERT_NE(p->GetPointData()->GetNormals(), nullptr);
  EXPECT_LT(worstNormal(p->GetPointData()->GetNormals(), f.mesh), 1e-6);
  vtkDataArray* groups = p->GetCellData()->GetArray("GroupIds");
  ASSERT_NE(groups, nullptr);
  std::set<int> distinct;
  for (vtkIdType c = 0; c < groups->GetNumberOfTuples(); ++c) {
    distinct.insert(static_cast<int>(groups->GetTuple1(c)));
  }
  EXPECT_EQ(distinct.size(), static_cast<size_t>(f.body.size()));
  const std::string text = bytesOf(path("a.obj"));
  for (const Segment& s : f.body.segments()) {
    EXPECT_NE(text.find("\ng " + s.name + "\n"), std::string::npos) << s.name;
  }
}

TEST(ExportRoundTrip, BinaryStlKeepsTrianglesFacetNormalsAndSegmentIds) {
  const Fixture& f = posedFigure();
  widgets::writeMesh(f.mesh, f.body, path("a.stl"));
  const std::string bytes = bytesOf(path("a.stl"));
  ASSERT_EQ(bytes.size(), 84 + 50 * f.mesh.triangles.size()) << "binary STL size";
  vtkNew<vtkSTLReader> r;
  r->SetFileName(path("a.stl").c_str());
  r->Update();
  vtkPolyData* p = r->GetOutput();
  // The reader merges the corners of the triangles back into the mesh's shared vertices.
  EXPECT_EQ(p->GetNumberOfPoints(), static_cast<vtkIdType>(f.mesh.positions.size()));
  EXPECT_EQ(p->GetNumberOfPolys(), static_cast<vtkIdType>(f.mesh.triangles.size()));
  expectBounds(p->GetBounds(), f.measures, 1e-6);
  const std::vector<int> seg = triangleSegments(f.mesh);
  size_t agree = 0;
  for (size_t t = 0; t < f.mesh.triangles.size(); ++t) {
    const char* rec = bytes.data() + 84 + 50 * t;
    float n[3];
    uint16_t id;
    std::memcpy(n, rec, sizeof n);
    std::memcpy(&id, rec + 48, 2);
    const auto& tri = f.mesh.triangles[t];
    const Eigen::Vector3d facet = (f.mesh.positions[tri[1]] - f.mesh.positions[tri[0]])
                                      .cross(f.mesh.positions[tri[2]] - f.mesh.positions[tri[0]])
                                      .normalized();
    if (facet.allFinite()) {
      EXPECT_LT((Eigen::Vector3d(n[0], n[1], n[2]) - facet).norm(), 1e-5);
    }
    EXPECT_EQ(id, seg[t]);
    agree += facet.dot(f.mesh.normals[tri[0]]) > 0;
  }
  // Facets wind outwards, as the analytic normals point (a fold in the bent knee aside).
  EXPECT_GT(agree, 0.99 * f.mesh.triangles.size());
}

TEST(ExportRoundTrip, PlyKeepsPointsNormalsAndASegmentProperty) {
  const Fixture& f = posedFigure();
  widgets::writeMesh(f.mesh, f.body, path("a.ply"));
  vtkNew<vtkPLYReader> r;
  r->SetFileName(path("a.ply").c_str());
  r->Update();
  vtkPolyData* p = r->GetOutput();
  ASSERT_EQ(p->GetNumberOfPoints(), static_cast<vtkIdType>(f.mesh.positions.size()));
  EXPECT_EQ(p->GetNumberOfPolys(), static_cast<vtkIdType>(f.mesh.triangles.size()));
  expectBounds(p->GetBounds(), f.measures, 1e-6);
  ASSERT_NE(p->GetPointData()->GetNormals(), nullptr);
  EXPECT_LT(worstNormal(p->GetPointData()->GetNormals(), f.mesh), 1e-6);
  // VTK's reader skips the int property; read it from the file.
  const std::string bytes = bytesOf(path("a.ply"));
  const size_t body = bytes.find("end_header\n") + 11;
  ASSERT_NE(bytes.find("property int segment\n"), std::string::npos);
  for (size_t i = 0; i < f.mesh.positions.size(); i += 101) {
    int32_t s;
    std::memcpy(&s, bytes.data() + body + 36 * i + 32, 4);
    EXPECT_EQ(s, f.mesh.segment[i]);
  }
}

TEST(ExportRoundTrip, GlbReadsBackAsOneNamedMeshPerSegment) {
  const Fixture& f = posedFigure();
  widgets::writeMesh(f.mesh, f.body, path("a.glb"));
  const std::string bytes = bytesOf(path("a.glb"));
  ASSERT_GE(bytes.size(), 28u);
  uint32_t header[5];
  std::memcpy(header, bytes.data(), sizeof header);
  EXPECT_EQ(header[0], 0x46546C67u);  // glTF
  EXPECT_EQ(header[1], 2u);
  EXPECT_EQ(header[2], bytes.size());
  EXPECT_EQ(header[3] % 4, 0u);
  EXPECT_EQ(header[4], 0x4E4F534Au);  // JSON

  vtkNew<vtkGLTFReader> r;
  r->SetFileName(path("a.glb").c_str());
  r->Update();
  vtkMultiBlockDataSet* out = r->GetOutput();
  ASSERT_NE(out, nullptr);
  // Each segment's vertices: those of its triangles.
  const std::vector<int> seg = triangleSegments(f.mesh);
  std::map<int, std::set<int>> used;
  for (size_t t = 0; t < seg.size(); ++t) {
    for (int k = 0; k < 3; ++k) used[seg[t]].insert(f.mesh.triangles[t][k]);
  }
  vtkIdType points = 0, triangles = 0, blocks = 0;
  double b[6] = {1e300, -1e300, 1e300, -1e300, 1e300, -1e300};
  double worstNormal = 0;
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(out->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem()) {
    auto* p = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
    if (!p) continue;
    ++blocks;
    points += p->GetNumberOfPoints();
    triangles += p->GetNumberOfPolys();
    double pb[6];
    p->GetBounds(pb);
    for (int a = 0; a < 3; ++a) {
      b[2 * a] = std::min(b[2 * a], pb[2 * a]);
      b[2 * a + 1] = std::max(b[2 * a + 1], pb[2 * a + 1]);
    }
    vtkDataArray* n = p->GetPointData()->GetNormals();
    ASSERT_NE(n, nullptr);
    for (vtkIdType i = 0; i < n->GetNumberOfTuples(); ++i) {
      double v[3];
      n->GetTuple(i, v);
      worstNormal = std::max(worstNormal, std::abs(Eigen::Vector3d(v[0], v[1], v[2]).norm() - 1));
    }
  }
  size_t expected = 0;
  for (const auto& [s, vs] : used) expected += vs.size();
  EXPECT_EQ(blocks, static_cast<vtkIdType>(used.size()));
  EXPECT_EQ(points, static_cast<vtkIdType>(expected));
  EXPECT_EQ(triangles, static_cast<vtkIdType>(f.mesh.triangles.size()));
  EXPECT_LT(worstNormal, 1e-5);
  // The file is y up facing +z: its (x, y, z) is the figure's (-x, z, y).
  const MeshMeasures& m = f.measures;
  EXPECT_NEAR(b[0], -m.boundsMax.x(), 1e-6);
  EXPECT_NEAR(b[1], -m.boundsMin.x(), 1e-6);
  EXPECT_NEAR(b[2], m.boundsMin.z(), 1e-6);
  EXPECT_NEAR(b[3], m.boundsMax.z(), 1e-6);
  EXPECT_NEAR(b[4], m.boundsMin.y(), 1e-6);
  EXPECT_NEAR(b[5], m.boundsMax.y(), 1e-6);
  for (const Segment& s : f.body.segments()) {
    EXPECT_NE(bytes.find("\"name\":\"" + s.name + "\""), std::string::npos) << s.name;
  }
}

TEST(ExportRoundTrip, UnknownExtensionIsRefused) {
  const Fixture& f = posedFigure();
  EXPECT_THROW(widgets::writeMesh(f.mesh, f.body, path("a.fbx")), std::runtime_error);
  EXPECT_FALSE(widgets::isMeshFormat("x.gltf"));
  EXPECT_TRUE(widgets::isMeshFormat("X.GLB"));
}
