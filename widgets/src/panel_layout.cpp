#include "panel_layout.h"

#include <vtkLightKit.h>
#include <vtkNew.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "human/units.h"

namespace human::widgets {
namespace {

// The modeller's light green views (view_layout.cpp) and its skin tone (surface.cpp).
constexpr double kViewTop[3] = {0.87, 0.95, 0.86};
constexpr double kViewBottom[3] = {0.74, 0.86, 0.73};
constexpr double kGap[3] = {0.42, 0.56, 0.43};
constexpr double kText[3] = {0.14, 0.32, 0.18};
constexpr double kSkin[3] = {0.86, 0.63, 0.50};
constexpr double kFar[3] = {0.10, 0.22, 0.75};  // the colour of the scale's maximum and beyond
constexpr double kMargin = 0.06;
constexpr int kGapPixels = 2;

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

}  // namespace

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

PanelLayout::PanelLayout(vtkRenderWindow* window, int count, bool colourBar) : window_(window) {
  if (count < 1) throw std::invalid_argument("PanelLayout: no panels");
  // Renderers are added in drawing order: the backdrop (the colour of the gaps) first.
  vtkNew<vtkRenderer> backdrop;
  backdrop->SetBackground(kGap[0], kGap[1], kGap[2]);
  window_->AddRenderer(backdrop);

  // A caption strip over each panel and, with a colour bar, a strip for it below them all.
  const int* size = window_->GetSize();
  const int W = std::max(size[0], 1), H = std::max(size[1], 1);
  const int captionH = std::clamp(H / 14, 40, 64);
  const int barH = colourBar ? std::clamp(H / 11, 52, 80) : 0;
  barHeight_ = barH;
  const int sceneTop = H - captionH, sceneBottom = barH;
  const int cell = (W - (count - 1) * kGapPixels) / count;
  aspect_ = static_cast<double>(cell) / std::max(sceneTop - sceneBottom, 1);

  camera_ = vtkSmartPointer<vtkCamera>::New();
  camera_->SetViewAngle(30);
  for (int k = 0; k < count; ++k) {
    const int x0 = k * (cell + kGapPixels), x1 = k == count - 1 ? W : x0 + cell;
    const double fx0 = static_cast<double>(x0) / W, fx1 = static_cast<double>(x1) / W;
    vtkNew<vtkRenderer> strip;
    strip->SetViewport(fx0, static_cast<double>(sceneTop) / H, fx1, 1);
    strip->SetBackground(kViewTop[0], kViewTop[1], kViewTop[2]);
    captions_.push_back(captionText("", 15));
    captions_.back()->SetPosition(10, captionH / 2.0);
    strip->AddActor2D(captions_.back());
    window_->AddRenderer(strip);

    auto r = vtkSmartPointer<vtkRenderer>::New();
    r->SetViewport(fx0, static_cast<double>(sceneBottom) / H, fx1,
                   static_cast<double>(sceneTop) / H);
    r->GradientBackgroundOn();
    r->SetBackground(kViewBottom[0], kViewBottom[1], kViewBottom[2]);
    r->SetBackground2(kViewTop[0], kViewTop[1], kViewTop[2]);
    r->SetActiveCamera(camera_);
    vtkNew<vtkLightKit> lights;
    lights->AddLightsToRenderer(r);
    window_->AddRenderer(r);
    scenes_.push_back(r);
  }
  if (colourBar) {
    colourBar_ = vtkSmartPointer<vtkRenderer>::New();
    colourBar_->SetViewport(0, 0, 1, static_cast<double>(barH) / H);
    colourBar_->SetBackground(kViewBottom[0], kViewBottom[1], kViewBottom[2]);
    window_->AddRenderer(colourBar_);
  }
}

void PanelLayout::setCaption(int k, const std::string& text) {
  captions_.at(k)->SetInput(text.c_str());
}

void PanelLayout::setBackground(const std::array<double, 3>& c) {
  for (vtkRenderer* r : scenes_) {
    r->GradientBackgroundOff();
    r->SetBackground(c[0], c[1], c[2]);
  }
}

void PanelLayout::fitCamera(const double bounds[6], View view) {
  camera_->SetParallelProjection(view != View::Global);
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                        z = Eigen::Vector3d::UnitZ();
  switch (view) {
    case View::Front:
      fit(camera_, bounds, -y, z, aspect_);
      break;
    case View::Side:
      fit(camera_, bounds, -x, z, aspect_);
      break;
    case View::Top:
      fit(camera_, bounds, -z, y, aspect_);
      break;
    case View::Global: {
      const double az = radians(35.0), el = radians(20.0);
      const Eigen::Vector3d dir =
          -Eigen::Vector3d(std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el));
      fit(camera_, bounds, dir, (z - z.dot(dir) * dir).normalized(), aspect_);
      break;
    }
  }
}

void PanelLayout::showColourBar(vtkLookupTable* colours, double max, const std::string& title) {
  if (!colourBar_) throw std::logic_error("PanelLayout: laid out without a colour bar strip");
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(colours);
  bar->SetOrientationToHorizontal();
  // Labels on round numbers where the range allows: every 5 or every 1.
  int labels = 6;
  if (std::fmod(max, 5) == 0 && max / 5 <= 12) labels = max / 5 + 1;
  if (std::fmod(max, 1) == 0 && max <= 12) labels = max + 1;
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
  colourBar_->AddActor2D(bar);
  vtkSmartPointer<vtkTextActor> caption = captionText(title, 14);
  caption->GetTextProperty()->SetJustificationToRight();
  caption->SetPosition(0.29 * window_->GetSize()[0], 0.62 * barHeight_);
  colourBar_->AddActor2D(caption);
}

}  // namespace human::widgets
