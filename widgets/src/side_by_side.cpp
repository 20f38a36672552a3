#include "human/widgets/side_by_side.h"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkLightKit.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "human/units.h"
#include "png_output.h"
#include "polydata.h"
#include "surface.h"

namespace human::widgets {
namespace {

// The modeller's light green views (view_layout.cpp) and its skin tone (surface.cpp).
constexpr double kViewTop[3] = {0.87, 0.95, 0.86};
constexpr double kViewBottom[3] = {0.74, 0.86, 0.73};
constexpr double kGap[3] = {0.42, 0.56, 0.43};
constexpr double kText[3] = {0.14, 0.32, 0.18};
constexpr double kSkin[3] = {0.86, 0.63, 0.50};
constexpr double kFar[3] = {0.10, 0.22, 0.75};  // the colour of distanceMax and beyond
constexpr double kMargin = 0.06;

vtkSmartPointer<vtkLookupTable> distanceColours(double max) {
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  const int n = 256;
  lut->SetNumberOfTableValues(n);
  for (int i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / (n - 1);
    lut->SetTableValue(i, kSkin[0] + t * (kFar[0] - kSkin[0]), kSkin[1] + t * (kFar[1] - kSkin[1]),
                       kSkin[2] + t * (kFar[2] - kSkin[2]), 1);
  }
  lut->SetTableRange(0, max);
  lut->Build();
  return lut;
}

vtkSmartPointer<vtkActor> controlPointActor(const human::Body& body) {
  const auto world = body.worldTransforms();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts;
  for (int s = 0; s < body.size(); ++s) {
    for (const human::Ring& r : body.segment(s).rings) {
      for (int j = 0; j < static_cast<int>(r.points.size()); ++j) {
        const Eigen::Vector3d p = world[s] * r.point(j);
        const vtkIdType id = points->InsertNextPoint(p.data());
        verts->InsertNextCell(1, &id);
      }
    }
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetVerts(verts);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(1, 1, 1);
  actor->GetProperty()->SetPointSize(5);
  actor->GetProperty()->RenderPointsAsSpheresOn();
  return actor;
}

// Looks along `dir` with `up`, fitting the box in a viewport of the given aspect.
void fit(vtkCamera* camera, const double b[6], const Eigen::Vector3d& dir,
         const Eigen::Vector3d& up, double aspect) {
  const Eigen::Vector3d centre((b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2);
  const Eigen::Vector3d right = dir.cross(up);
  double hw = 0, hh = 0, radius = 1e-3;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d q =
        Eigen::Vector3d(b[k & 1 ? 1 : 0], b[k & 2 ? 3 : 2], b[k & 4 ? 5 : 4]) - centre;
    hw = std::max(hw, std::abs(q.dot(right)));
    hh = std::max(hh, std::abs(q.dot(up)));
    radius = std::max(radius, q.norm());
  }
  const double scale = std::max({hh, hw / aspect, 1e-3}) * (1 + kMargin);
  double distance = 3 * radius;
  if (!camera->GetParallelProjection()) {
    distance = scale / std::tan(camera->GetViewAngle() * M_PI / 360) + radius;
  }
  const Eigen::Vector3d eye = centre - distance * dir;
  camera->SetFocalPoint(centre.data());
  camera->SetPosition(eye.data());
  camera->SetViewUp(up.data());
  camera->SetParallelScale(scale);
  camera->SetClippingRange(std::max(distance - 1.1 * radius, 1e-3), distance + 1.1 * radius);
}

// A camera that frames `bounds` in one of the views, for panels of the given aspect.
void fitView(vtkCamera* camera, const double bounds[6], View view, double aspect) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                        z = Eigen::Vector3d::UnitZ();
  switch (view) {
    case View::Front:
      fit(camera, bounds, -y, z, aspect);
      break;
    case View::Side:
      fit(camera, bounds, -x, z, aspect);
      break;
    case View::Top:
      fit(camera, bounds, -z, y, aspect);
      break;
    case View::Global: {
      const double az = radians(35.0), el = radians(20.0);
      const Eigen::Vector3d dir =
          -Eigen::Vector3d(std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el));
      fit(camera, bounds, dir, (z - z.dot(dir) * dir).normalized(), aspect);
      break;
    }
  }
}

vtkSmartPointer<vtkTextActor> captionText(const std::string& s, int size) {
  vtkNew<vtkTextActor> t;
  t->SetInput(s.c_str());
  t->SetTextScaleModeToNone();
  vtkTextProperty* tp = t->GetTextProperty();
  tp->SetFontFamilyToArial();
  tp->SetFontSize(size);
  tp->SetColor(kText[0], kText[1], kText[2]);
  tp->SetVerticalJustificationToCentered();
  return vtkSmartPointer<vtkTextActor>(t);
}

// The strip under the panels: the colour bar of the distances and its title.
vtkSmartPointer<vtkRenderer> distanceLegend(vtkLookupTable* lut, double maxDistance,
                                            const std::string& title, int W, int H, int legendH) {
  auto legend = vtkSmartPointer<vtkRenderer>::New();
  legend->SetViewport(0, 0, 1, static_cast<double>(legendH) / H);
  legend->SetBackground(kViewBottom[0], kViewBottom[1], kViewBottom[2]);
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(lut);
  bar->SetOrientationToHorizontal();
  // Labels on round numbers where the range allows: every 5 or every 1.
  int labels = 6;
  if (std::fmod(maxDistance, 5) == 0 && maxDistance / 5 <= 12) labels = maxDistance / 5 + 1;
  if (std::fmod(maxDistance, 1) == 0 && maxDistance <= 12) labels = maxDistance + 1;
  bar->SetNumberOfLabels(labels);
  bar->SetLabelFormat("%.0f");
  bar->SetPosition(0.30, 0.38);
  bar->SetPosition2(0.64, 0.58);
  bar->UnconstrainedFontSizeOn();
  bar->SetTextPositionToPrecedeScalarBar();
  vtkTextProperty* t = bar->GetLabelTextProperty();
  t->SetFontFamilyToArial();
  t->SetFontSize(13);
  t->SetColor(kText[0], kText[1], kText[2]);
  t->ShadowOff();
  t->BoldOff();
  t->ItalicOff();
  legend->AddActor2D(bar);
  vtkSmartPointer<vtkTextActor> caption = captionText(title, 14);
  caption->GetTextProperty()->SetJustificationToRight();
  caption->SetPosition(0.29 * W, 0.62 * legendH);
  legend->AddActor2D(caption);
  return legend;
}

}  // namespace

void renderSideBySide(const human::Body& body, const std::vector<SideBySidePanel>& panels,
                      const SideBySideOptions& options, const std::string& path) {
  if (panels.empty()) throw std::invalid_argument("renderSideBySide: no panels");
  vtkSmartPointer<vtkRenderWindow> window = offscreenWindow(options.width, options.height);

  vtkNew<vtkRenderer> backdrop;
  backdrop->SetBackground(kGap[0], kGap[1], kGap[2]);
  window->AddRenderer(backdrop);

  double bounds[6] = {1e300, -1e300, 1e300, -1e300, 1e300, -1e300};
  std::vector<vtkSmartPointer<vtkPolyData>> surfaces;
  for (const SideBySidePanel& p : panels) {
    surfaces.push_back(toPolyData(*p.mesh));
    if (surfaces.back()->GetNumberOfPoints() == 0) continue;
    const double* b = surfaces.back()->GetBounds();
    for (int k = 0; k < 6; k += 2) {
      bounds[k] = std::min(bounds[k], b[k]);
      bounds[k + 1] = std::max(bounds[k + 1], b[k + 1]);
    }
  }
  if (bounds[0] > bounds[1]) std::fill(bounds, bounds + 6, 0.0);

  bool anyDistances = false;
  for (const SideBySidePanel& p : panels) anyDistances |= !p.distances.empty();
  // A caption strip over each panel and, with distances, a strip for the colour bar below all.
  const int W = options.width, H = options.height;
  const int captionH = std::clamp(H / 14, 40, 64);
  const int legendH = anyDistances ? std::clamp(H / 11, 52, 80) : 0;
  const int sceneTop = H - captionH, sceneBottom = legendH;

  vtkNew<vtkCamera> camera;
  camera->SetParallelProjection(options.view != View::Global);
  camera->SetViewAngle(30);
  const int n = static_cast<int>(panels.size());
  const int gap = 2, cell = (W - (n - 1) * gap) / n;
  const double aspect = static_cast<double>(cell) / std::max(sceneTop - sceneBottom, 1);
  fitView(camera, bounds, options.view, aspect);

  const double maxDistance = std::max(options.distanceMax, 1e-9);
  vtkSmartPointer<vtkLookupTable> lut = distanceColours(maxDistance);
  vtkSmartPointer<vtkActor> dots = controlPointActor(body);
  for (int k = 0; k < n; ++k) {
    const SideBySidePanel& p = panels[k];
    const int x0 = k * (cell + gap), x1 = k == n - 1 ? W : x0 + cell;
    const double fx0 = static_cast<double>(x0) / W, fx1 = static_cast<double>(x1) / W;
    vtkNew<vtkRenderer> strip;
    strip->SetViewport(fx0, static_cast<double>(sceneTop) / H, fx1, 1);
    strip->SetBackground(kViewTop[0], kViewTop[1], kViewTop[2]);
    vtkSmartPointer<vtkTextActor> caption = captionText(p.caption, 15);
    caption->SetPosition(10, captionH / 2.0);
    strip->AddActor2D(caption);
    window->AddRenderer(strip);

    vtkNew<vtkRenderer> r;
    r->SetViewport(fx0, static_cast<double>(sceneBottom) / H, fx1,
                   static_cast<double>(sceneTop) / H);
    r->GradientBackgroundOn();
    r->SetBackground(kViewBottom[0], kViewBottom[1], kViewBottom[2]);
    r->SetBackground2(kViewTop[0], kViewTop[1], kViewTop[2]);
    r->SetActiveCamera(camera);
    vtkNew<vtkLightKit> lights;
    lights->AddLightsToRenderer(r);

    vtkSmartPointer<vtkActor> surface = makeSurfaceActor(surfaces[k]);
    if (!p.distances.empty()) {
      if (p.distances.size() != p.mesh->positions.size()) {
        throw std::invalid_argument("renderSideBySide: one distance per vertex");
      }
      vtkNew<vtkDoubleArray> d;
      d->SetName("distance");
      d->SetNumberOfTuples(static_cast<vtkIdType>(p.distances.size()));
      for (size_t v = 0; v < p.distances.size(); ++v) d->SetValue(v, p.distances[v]);
      surfaces[k]->GetPointData()->SetScalars(d);
      auto* mapper = vtkPolyDataMapper::SafeDownCast(surface->GetMapper());
      mapper->ScalarVisibilityOn();
      mapper->SetScalarModeToUsePointData();
      mapper->SetLookupTable(lut);
      mapper->UseLookupTableScalarRangeOn();
      surface->GetProperty()->SetColor(1, 1, 1);
      anyDistances = true;
    }
    r->AddActor(surface);
    if (options.controlPoints) r->AddActor(dots);

    window->AddRenderer(r);
  }
  if (anyDistances)
    window->AddRenderer(distanceLegend(lut, maxDistance, options.legend, W, H, legendH));
  window->Render();
  writePng(window, path);
}

}  // namespace human::widgets
