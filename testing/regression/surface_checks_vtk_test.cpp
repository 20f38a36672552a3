// The surface checks against VTK's own filters: the mesh written to binary STL by libhuman's
// writer, read back by vtkSTLReader (which merges the corners into shared points again), then
// counted by vtkFeatureEdges, vtkPolyDataConnectivityFilter and vtkMassProperties.
#include <gtest/gtest.h>
#include <vtkFeatureEdges.h>
#include <vtkMassProperties.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataConnectivityFilter.h>
#include <vtkSTLReader.h>

#include <fstream>
#include <string>

#include "human/io.h"
#include "human/joined_surface.h"
#include "human/mesh_export.h"
#include "human/posture.h"
#include "human/surface_checks.h"
#include "human/tessellate.h"

using namespace human;

namespace {

const std::string kData = HUMAN_DATA_DIR;

vtkSmartPointer<vtkPolyData> throughStl(const Mesh& mesh, const Body& body, const char* name) {
  const std::string file = ::testing::TempDir() + "/surface_checks_" + name + ".stl";
  {
    std::ofstream out(file, std::ios::binary);
    out << stlBytes(mesh, body);
  }
  vtkNew<vtkSTLReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> p = reader->GetOutput();
  EXPECT_EQ(p->GetNumberOfPoints(), static_cast<vtkIdType>(mesh.positions.size()));
  return p;
}

vtkIdType featureEdges(vtkPolyData* p, bool boundary) {
  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputData(p);
  edges->SetBoundaryEdges(boundary);
  edges->SetNonManifoldEdges(!boundary);
  edges->FeatureEdgesOff();
  edges->ManifoldEdgesOff();
  edges->Update();
  return edges->GetOutput()->GetNumberOfLines();
}

int regions(vtkPolyData* p) {
  vtkNew<vtkPolyDataConnectivityFilter> c;
  c->SetInputData(p);
  c->SetExtractionModeToAllRegions();
  c->Update();
  return c->GetNumberOfExtractedRegions();
}

// The triangles of one chain, with its vertices renumbered.
Mesh chainMesh(const Mesh& m, int chain) {
  Mesh out;
  std::vector<int32_t> index(m.positions.size(), -1);
  for (size_t v = 0; v < m.positions.size(); ++v) {
    if (m.chainOfVertex[v] != chain) continue;
    index[v] = static_cast<int32_t>(out.positions.size());
    out.positions.push_back(m.positions[v]);
    out.normals.push_back(m.normals[v]);
    out.uv.push_back(m.uv[v]);
    out.segment.push_back(m.segment[v]);
    out.chainOfVertex.push_back(0);
  }
  for (const auto& t : m.triangles) {
    if (index[t[0]] >= 0) out.triangles.push_back({index[t[0]], index[t[1]], index[t[2]]});
  }
  return out;
}

Body posed(const char* posture) {
  Body body = loadBody(kData + "/default.json");
  if (posture) applyPosture(body, loadPosture(kData + "/postures/rom/" + posture));
  return body;
}

}  // namespace

TEST(SurfaceChecksAgreeWithVtk, EdgesAndRegionsOfTheFigure) {
  for (const char* posture :
       {static_cast<const char*>(nullptr), "shoulder_abduction_090.json", "deep_squat.json"}) {
    const Body body = posed(posture);
    Tessellator tess(5);
    const Mesh& mesh = tess.build(body);
    const SurfaceReport r = checkMesh(mesh, body.size());
    vtkSmartPointer<vtkPolyData> p = throughStl(mesh, body, "figure");
    EXPECT_EQ(featureEdges(p, true), r.boundaryEdges);
    EXPECT_EQ(featureEdges(p, false), r.nonManifoldEdges);
    EXPECT_EQ(regions(p), r.components);
    EXPECT_EQ(r.components, static_cast<int>(body.chains().size()));
  }
}

TEST(SurfaceChecksAgreeWithVtk, HolesAreCountedAlike) {
  const Body body = posed(nullptr);
  Tessellator tess(5);
  Mesh mesh = tess.build(body);
  // Every 37th triangle removed: holes all over the figure.
  std::vector<std::array<int32_t, 3>> kept;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (t % 37 != 0) kept.push_back(mesh.triangles[t]);
  }
  mesh.triangles = kept;
  const SurfaceReport r = checkMesh(mesh, body.size());
  ASSERT_GT(r.boundaryEdges, 1000);
  vtkSmartPointer<vtkPolyData> p = throughStl(mesh, body, "holes");
  EXPECT_EQ(featureEdges(p, true), r.boundaryEdges);
  EXPECT_EQ(regions(p), r.components);
}

TEST(SurfaceChecksAgreeWithVtk, VolumeOfEachClosedChain) {
  const Body body = posed("sitting.json");
  Tessellator tess(9);
  const Mesh& mesh = tess.build(body);
  for (int c = 0; c < static_cast<int>(body.chains().size()); ++c) {
    const Mesh one = chainMesh(mesh, c);
    const SurfaceReport r = checkMesh(one, body.size());
    ASSERT_EQ(r.components, 1);
    ASSERT_EQ(r.boundaryEdges, 0);
    vtkSmartPointer<vtkPolyData> p = throughStl(one, body, "chain");
    EXPECT_EQ(regions(p), 1);
    vtkNew<vtkMassProperties> mass;
    mass->SetInputData(p);
    mass->Update();
    // STL keeps single-precision coordinates: about 1e-7 of the size, a little more in volume.
    EXPECT_NEAR(mass->GetVolume(), r.volume, 1e-5 * r.volume) << "chain " << c;
  }
}

// The joined surface (human/joined_surface.h) as the exporters write it: one closed manifold
// piece for VTK's filters too, enclosing the volume the library reports.
TEST(SurfaceChecksAgreeWithVtk, TheJoinedSurfaceIsOneClosedMesh) {
  for (const char* posture : {static_cast<const char*>(nullptr), "shoulder_abduction_170.json",
                              "hip_flexion_120.json", "sitting.json", "deep_squat.json"}) {
    const Body body = posed(posture);
    const JoinedSurface joined = joinedSurface(body);
    const SurfaceReport r = checkMesh(joined.mesh, body.size());
    vtkSmartPointer<vtkPolyData> p = throughStl(joined.mesh, body, "joined");
    const std::string what = posture ? posture : "rest";
    EXPECT_EQ(featureEdges(p, true), 0) << what;
    EXPECT_EQ(featureEdges(p, false), 0) << what;
    EXPECT_EQ(regions(p), 1) << what;
    EXPECT_EQ(r.components, 1) << what;
    vtkNew<vtkMassProperties> mass;
    mass->SetInputData(p);
    mass->Update();
    EXPECT_NEAR(mass->GetVolume(), r.volume, 1e-5 * r.volume) << what;
  }
}
