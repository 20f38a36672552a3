// Checks of human_widgets that need no X server: the VTK data made from a mesh and a body, the
// viewports of make_layout and of the panels, where each camera looks, and which view is under a
// point. Nothing here renders.
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIntArray.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRendererCollection.h>

#include <Eigen/Core>
#include <array>
#include <string>

#include "human/io.h"
#include "human/tessellate.h"
#include "human/widgets/grid_colour.h"
#include "human/widgets/view.h"
#include "navigation.h"
#include "panel_layout.h"
#include "polydata.h"
#include "skeleton.h"
#include "view_layout.h"

namespace hw = human::widgets;
using hw::View;

namespace {

human::Body defaultFigure() {
  return human::loadBody(std::string(HUMAN_DATA_DIR) + "/default.json");
}

// Normalised device coordinates of a world point as seen by a view's camera.
Eigen::Vector3d project(vtkCamera* camera, double aspect, const Eigen::Vector3d& p) {
  vtkMatrix4x4* m = camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
  const double in[4] = {p.x(), p.y(), p.z(), 1};
  double out[4];
  m->MultiplyPoint(in, out);
  return Eigen::Vector3d(out[0], out[1], out[2]) / out[3];
}

double aspectOf(vtkRenderer* r, vtkRenderWindow* w) {
  const double* vp = r->GetViewport();
  return (vp[2] - vp[0]) * w->GetSize()[0] / ((vp[3] - vp[1]) * w->GetSize()[1]);
}

}  // namespace

TEST(ToPolyData, KeepsPointsTrianglesNormalsSegmentsAndUv) {
  human::Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.normals = {{0, 0, -1}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.uv = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  mesh.segment = {3, 3, 4, 4};
  mesh.chainOfVertex = {0, 0, 0, 0};
  mesh.triangles = {{{0, 2, 1}}, {{0, 1, 3}}};

  vtkSmartPointer<vtkPolyData> poly = hw::toPolyData(mesh);
  ASSERT_EQ(poly->GetNumberOfPoints(), 4);
  ASSERT_EQ(poly->GetNumberOfPolys(), 2);
  double p[3];
  poly->GetPoint(1, p);
  EXPECT_EQ(p[0], 1);
  vtkIdType n;
  const vtkIdType* ids;
  poly->GetPolys()->GetCellAtId(1, n, ids);
  ASSERT_EQ(n, 3);
  EXPECT_EQ(ids[0], 0);
  EXPECT_EQ(ids[1], 1);
  EXPECT_EQ(ids[2], 3);
  vtkDataArray* normals = poly->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  EXPECT_EQ(normals->GetTuple3(0)[2], -1);
  vtkDataArray* uv = poly->GetPointData()->GetTCoords();
  ASSERT_NE(uv, nullptr);
  EXPECT_EQ(uv->GetTuple2(3)[1], 1);
  auto* segment = vtkIntArray::SafeDownCast(poly->GetPointData()->GetArray("segment"));
  ASSERT_NE(segment, nullptr);
  EXPECT_EQ(segment->GetValue(2), 4);
}

TEST(ToPolyData, RejectsIndicesOutOfRange) {
  human::Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.normals = mesh.positions;
  mesh.uv = {{0, 0}, {0, 0}, {0, 0}};
  mesh.segment = {0, 0, 0};
  mesh.triangles = {{{0, 1, 3}}};
  EXPECT_THROW(hw::toPolyData(mesh), std::invalid_argument);
}

TEST(ToPolyData, DefaultFigureHasAPolygonPerTriangle) {
  const human::Body body = defaultFigure();
  human::Tessellator tessellator(5);
  const human::Mesh& mesh = tessellator.build(body);
  vtkSmartPointer<vtkPolyData> poly = hw::toPolyData(mesh);
  EXPECT_EQ(poly->GetNumberOfPoints(), static_cast<vtkIdType>(mesh.positions.size()));
  EXPECT_EQ(poly->GetNumberOfPolys(), static_cast<vtkIdType>(mesh.triangles.size()));
}

TEST(Skeleton, OneLinePerSegmentFromProximalToDistalJoint) {
  const human::Body body = defaultFigure();
  const auto world = body.worldTransforms();
  vtkSmartPointer<vtkPolyData> poly = hw::skeletonPolyData(body);
  ASSERT_EQ(poly->GetNumberOfLines(), body.size());
  EXPECT_GT(poly->GetNumberOfVerts(), 0);
  EXPECT_LE(poly->GetNumberOfVerts(), 2 * body.size());
  auto* ids = vtkIntArray::SafeDownCast(poly->GetCellData()->GetArray("segment"));
  ASSERT_NE(ids, nullptr);
  const vtkIdType firstLine = poly->GetNumberOfVerts();
  for (int i = 0; i < body.size(); ++i) {
    EXPECT_EQ(ids->GetValue(firstLine + i), i);
    vtkIdType n;
    const vtkIdType* pts;
    poly->GetLines()->GetCellAtId(i, n, pts);
    ASSERT_EQ(n, 2);
    double a[3], b[3];
    poly->GetPoint(pts[0], a);
    poly->GetPoint(pts[1], b);
    const Eigen::Vector3d wa = world[i] * Eigen::Vector3d::Zero();
    const Eigen::Vector3d wb = world[i] * Eigen::Vector3d(0, 0, body.segment(i).length);
    EXPECT_NEAR((Eigen::Vector3d(a[0], a[1], a[2]) - wa).norm(), 0, 1e-12) << body.segment(i).name;
    EXPECT_NEAR((Eigen::Vector3d(b[0], b[1], b[2]) - wb).norm(), 0, 1e-12) << body.segment(i).name;
  }
}

TEST(View, NamesAndLabels) {
  EXPECT_EQ(hw::parseView("FRONT"), View::Front);
  EXPECT_EQ(hw::parseView("perspective"), View::Global);
  EXPECT_EQ(hw::parseView("global"), View::Global);
  EXPECT_FALSE(hw::parseView("back").has_value());
  EXPECT_STREQ(hw::viewLabel(View::Side), "SIDE");
}

class LayoutTest : public ::testing::Test {
 protected:
  void SetUp() override { window->SetSize(1280, 800); }
  vtkNew<vtkRenderWindow> window;  // never rendered, so no X connection is made
};

TEST_F(LayoutTest, FourViewsTileTheSpaceBetweenTheStrips) {
  hw::ViewLayout layout(window);
  layout.layout(4);
  ASSERT_EQ(layout.views().size(), 4u);
  // FRONT | SIDE on top, TOP | GLOBAL below.
  const double* front = layout.renderer(View::Front)->GetViewport();
  const double* side = layout.renderer(View::Side)->GetViewport();
  const double* top = layout.renderer(View::Top)->GetViewport();
  const double* global = layout.renderer(View::Global)->GetViewport();
  EXPECT_EQ(front[0], 0);
  EXPECT_LT(front[2], side[0]);
  EXPECT_EQ(side[2], 1);
  EXPECT_GT(front[1], top[3]);
  EXPECT_EQ(top[1], global[1]);
  EXPECT_GT(top[1], 0);    // the help strip is below
  EXPECT_LT(front[3], 1);  // the information strip is above
  // Overlay renderers sit on layer 1 with the same viewport and camera.
  int onLayer1 = 0;
  vtkRendererCollection* all = window->GetRenderers();
  all->InitTraversal();
  while (vtkRenderer* r = all->GetNextItem()) {
    if (r->GetLayer() != 1) continue;
    ++onLayer1;
    EXPECT_FALSE(r->GetInteractive());
  }
  EXPECT_EQ(onLayer1, 4);
}

TEST_F(LayoutTest, OneAndTwoViewsAndBadCounts) {
  hw::ViewLayout layout(window);
  layout.setStripsVisible(false);
  layout.layout(1, {View::Top});
  const double* vp = layout.renderer(View::Top)->GetViewport();
  EXPECT_EQ(vp[0], 0);
  EXPECT_EQ(vp[1], 0);
  EXPECT_EQ(vp[2], 1);
  EXPECT_EQ(vp[3], 1);
  layout.layout(2);
  ASSERT_EQ(layout.views().size(), 2u);
  EXPECT_EQ(layout.views()[0], View::Front);
  EXPECT_EQ(layout.views()[1], View::Side);
  EXPECT_LT(layout.renderer(View::Front)->GetViewport()[2],
            layout.renderer(View::Side)->GetViewport()[0]);
  EXPECT_THROW(layout.layout(3), std::invalid_argument);
  EXPECT_THROW(layout.layout(2, {View::Front}), std::invalid_argument);
}

// The world conventions: z up, the figure faces +y, +x is the figure's right.
TEST_F(LayoutTest, CamerasLookFromTheRightPlaces) {
  hw::ViewLayout layout(window);
  layout.layout(4);
  const double bounds[6] = {-0.35, 0.35, -0.15, 0.2, 0, 1.75};
  layout.fitCameras(bounds);
  const Eigen::Vector3d c(0, 0.025, 0.875);
  auto ndc = [&](View v, const Eigen::Vector3d& p) {
    return project(layout.camera(v), aspectOf(layout.renderer(v), window), p);
  };
  // FRONT: facing the figure, its right hand (+x) is on the viewer's left; up is up.
  EXPECT_LT(ndc(View::Front, c + Eigen::Vector3d(0.3, 0, 0)).x(), 0);
  EXPECT_GT(ndc(View::Front, c + Eigen::Vector3d(0, 0, 0.5)).y(), 0);
  EXPECT_TRUE(layout.camera(View::Front)->GetParallelProjection());
  // SIDE: from the figure's right, its front (+y) toward the right of the screen.
  EXPECT_GT(layout.camera(View::Side)->GetPosition()[0], c.x());
  EXPECT_GT(ndc(View::Side, c + Eigen::Vector3d(0, 0.1, 0)).x(), 0);
  EXPECT_GT(ndc(View::Side, c + Eigen::Vector3d(0, 0, 0.5)).y(), 0);
  // TOP: from above, the front toward the top of the screen and the right to the right.
  EXPECT_GT(layout.camera(View::Top)->GetPosition()[2], bounds[5]);
  EXPECT_GT(ndc(View::Top, c + Eigen::Vector3d(0, 0.1, 0)).y(), 0);
  EXPECT_GT(ndc(View::Top, c + Eigen::Vector3d(0.3, 0, 0)).x(), 0);
  // GLOBAL: perspective, from the front, the right and above.
  vtkCamera* g = layout.camera(View::Global);
  EXPECT_FALSE(g->GetParallelProjection());
  EXPECT_GT(g->GetPosition()[0], c.x());
  EXPECT_GT(g->GetPosition()[1], c.y());
  EXPECT_GT(g->GetPosition()[2], c.z());
  // FRONT and SIDE share a scale, so heights line up across the top row.
  EXPECT_EQ(layout.camera(View::Front)->GetParallelScale(),
            layout.camera(View::Side)->GetParallelScale());
}

TEST_F(LayoutTest, EveryViewShowsTheWholeBoxWithASmallMargin) {
  hw::ViewLayout layout(window);
  layout.layout(4);
  const double b[6] = {-0.35, 0.35, -0.15, 0.2, 0, 1.75};
  layout.fitCameras(b);
  for (View v : {View::Front, View::Side, View::Top, View::Global}) {
    double extent = 0;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d corner(b[k & 1 ? 1 : 0], b[k & 2 ? 3 : 2], b[k & 4 ? 5 : 4]);
      const Eigen::Vector3d q =
          project(layout.camera(v), aspectOf(layout.renderer(v), window), corner);
      EXPECT_LT(std::abs(q.x()), 1) << hw::viewLabel(v);
      EXPECT_LT(std::abs(q.y()), 1) << hw::viewLabel(v);
      EXPECT_GT(q.z(), -1) << hw::viewLabel(v) << ": in front of the near plane";
      EXPECT_LT(q.z(), 1) << hw::viewLabel(v) << ": before the far plane";
      extent = std::max({extent, std::abs(q.x()), std::abs(q.y())});
    }
    EXPECT_GT(extent, 0.85) << hw::viewLabel(v) << ": the box should nearly fill the view";
  }
}

TEST_F(LayoutTest, NavigationFindsTheViewUnderAPointThroughTheWindowsInteractor) {
  hw::ViewLayout layout(window);
  layout.layout(4);
  hw::Navigation nav(layout);
  const double* vp = layout.renderer(View::Side)->GetViewport();
  const int x = static_cast<int>((vp[0] + vp[2]) / 2 * 1280);
  const int y = static_cast<int>((vp[1] + vp[3]) / 2 * 800);
  EXPECT_FALSE(nav.viewAt(x, y).has_value()) << "no interactor, no hit test";
  vtkNew<vtkRenderWindowInteractor> interactor;  // never initialized, so no X connection
  interactor->SetRenderWindow(window);
  EXPECT_EQ(nav.viewAt(x, y), View::Side);
  const int gapX = static_cast<int>(std::lround(vp[0] * 1280)) - 1;
  EXPECT_FALSE(nav.viewAt(gapX, y).has_value()) << "the gap left of SIDE";
  EXPECT_FALSE(nav.viewAt(x, 3).has_value()) << "the help strip";
}

TEST_F(LayoutTest, PanelsSitInARowUnderTheirCaptionsAndShareOneCamera) {
  window->SetSize(1500, 800);
  hw::PanelLayout panels(window, 3, true);
  ASSERT_EQ(panels.count(), 3);
  // The backdrop, a caption strip and a scene a panel, and the colour bar's strip.
  EXPECT_EQ(window->GetRenderers()->GetNumberOfItems(), 8);
  const int captionH = 800 / 14, barH = 800 / 11;
  for (int k = 0; k < 3; ++k) {
    const double* vp = panels.scene(k)->GetViewport();
    EXPECT_DOUBLE_EQ(vp[1], barH / 800.0) << "panel " << k << " stands on the colour bar";
    EXPECT_DOUBLE_EQ(vp[3], (800 - captionH) / 800.0) << "panel " << k << " under its caption";
    EXPECT_EQ(panels.scene(k)->GetActiveCamera(), panels.camera());
    if (k > 0) {
      const double* left = panels.scene(k - 1)->GetViewport();
      EXPECT_NEAR((vp[0] - left[2]) * 1500, 2, 1e-9) << "2 pixels between panels";
    }
  }
  EXPECT_EQ(panels.scene(0)->GetViewport()[0], 0);
  EXPECT_EQ(panels.scene(2)->GetViewport()[2], 1);

  const double b[6] = {-0.35, 0.35, -0.15, 0.2, 0, 1.75};
  for (View v : {View::Front, View::Side, View::Top, View::Global}) {
    panels.fitCamera(b, v);
    EXPECT_EQ(panels.camera()->GetParallelProjection() != 0, v != View::Global);
    double extent = 0;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d corner(b[k & 1 ? 1 : 0], b[k & 2 ? 3 : 2], b[k & 4 ? 5 : 4]);
      const Eigen::Vector3d q = project(panels.camera(), aspectOf(panels.scene(1), window), corner);
      EXPECT_LT(std::abs(q.x()), 1) << hw::viewLabel(v);
      EXPECT_LT(std::abs(q.y()), 1) << hw::viewLabel(v);
      EXPECT_GT(q.z(), -1) << hw::viewLabel(v);
      EXPECT_LT(q.z(), 1) << hw::viewLabel(v);
      extent = std::max({extent, std::abs(q.x()), std::abs(q.y())});
    }
    // GLOBAL's distance leaves room for the whole box at any turn, so it fills less.
    EXPECT_GT(extent, v == View::Global ? 0.6 : 0.9) << hw::viewLabel(v);
  }

  vtkNew<vtkRenderWindow> plain;
  plain->SetSize(900, 600);
  hw::PanelLayout two(plain, 2, false);
  EXPECT_EQ(two.scene(0)->GetViewport()[1], 0) << "no colour bar: the panels reach the bottom";
  EXPECT_THROW(two.showColourBar(hw::distanceColours(10), 10, "mm"), std::logic_error);
  EXPECT_THROW(hw::PanelLayout(plain, 0, false), std::invalid_argument);
}

TEST(UpdatePolyData, WritesPointsInPlaceWhileTheLayoutStaysAndRebuildsWhenItChanges) {
  human::Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  mesh.uv = {{0, 0}, {1, 0}, {0, 1}};
  mesh.segment = {0, 0, 0};
  mesh.chainOfVertex = {0, 0, 0};
  mesh.triangles = {{{0, 1, 2}}};
  vtkSmartPointer<vtkPolyData> poly = hw::toPolyData(mesh);
  vtkPoints* before = poly->GetPoints();

  mesh.positions[1] = {2, 0, 0};
  mesh.normals[2] = {0, 1, 0};
  EXPECT_FALSE(hw::updatePolyData(poly, mesh));
  EXPECT_EQ(poly->GetPoints(), before) << "the same layout must be updated in place";
  double p[3];
  poly->GetPoint(1, p);
  EXPECT_EQ(p[0], 2);
  EXPECT_FLOAT_EQ(poly->GetPointData()->GetNormals()->GetComponent(2, 1), 1.0f);

  mesh.positions.push_back({1, 1, 0});
  mesh.normals.push_back({0, 0, 1});
  mesh.uv.push_back({1, 1});
  mesh.segment.push_back(0);
  mesh.chainOfVertex.push_back(0);
  mesh.triangles.push_back({{1, 3, 2}});
  EXPECT_TRUE(hw::updatePolyData(poly, mesh));
  EXPECT_EQ(poly->GetNumberOfPoints(), 4);
  EXPECT_EQ(poly->GetNumberOfPolys(), 2);
}

TEST(OnFrontHalf, SplitsASegmentByThePlaneThroughItsAxisFacingTheViewer) {
  // A segment up the z axis, 1 long; FRONT looks along -y, so +y is the near side.
  const Eigen::Isometry3d upright = Eigen::Isometry3d::Identity();
  hw::GridCamera front;
  front.direction = -Eigen::Vector3d::UnitY();
  EXPECT_TRUE(hw::onFrontHalf({0, 0.1, 0.5}, upright, 1, front));
  EXPECT_FALSE(hw::onFrontHalf({0, -0.1, 0.5}, upright, 1, front));
  // Looking down the axis (TOP), the half nearer the eye is the upper half.
  hw::GridCamera top;
  top.direction = -Eigen::Vector3d::UnitZ();
  EXPECT_TRUE(hw::onFrontHalf({0.1, 0, 0.8}, upright, 1, top));
  EXPECT_FALSE(hw::onFrontHalf({0.1, 0, 0.2}, upright, 1, top));
  // In perspective the eye's position decides: from +x, the +x side is near.
  hw::GridCamera eye;
  eye.parallel = false;
  eye.eye = {5, 0, 0.5};
  EXPECT_TRUE(hw::onFrontHalf({0.1, 0, 0.5}, upright, 1, eye));
  EXPECT_FALSE(hw::onFrontHalf({-0.1, 0, 0.5}, upright, 1, eye));
}
