#include "standards_strip.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <numeric>

#include "human/basis.h"
#include "hud.h"

namespace human::widgets {
namespace {

constexpr int kWidth = 128;      // a small view's width, pixels
constexpr int kMaxHeight = 104;  // and its greatest height
constexpr int kCaption = 16;     // the caption's line under the drawing
constexpr int kEdge = 6;         // from the window's right edge and between the views
constexpr int kSamples = 4;      // curve pieces between two control points of a ring

const unsigned char kFrame[3] = {25, 60, 35}, kFill[3] = {232, 243, 226},
                    kCurrent[3] = {245, 190, 30}, kRing[3] = {55, 95, 200},
                    kAlong[3] = {200, 75, 65}, kAxis[3] = {40, 40, 40};

// A polyline of a small view, in metres, and its colour.
struct Line {
  std::vector<Eigen::Vector2d> points;
  const unsigned char* colour;
};

vtkSmartPointer<vtkTextActor> makeText(int size, bool bold) {
  auto t = vtkSmartPointer<vtkTextActor>::New();
  vtkTextProperty* p = t->GetTextProperty();
  p->SetFontFamilyToArial();
  p->SetFontSize(size);
  p->SetBold(bold);
  p->SetColor(0.1, 0.22, 0.12);
  p->SetJustificationToCentered();
  p->SetVerticalJustificationToCentered();
  t->VisibilityOff();
  return t;
}

// One standard's drawing in the parent segment's frame, seen along its x axis (the knee's and
// the elbow's bending axis): the segments' axes, rings and lengthwise lines.
std::vector<Line> drawing(human::Body b, const human::JointShapes& js,
                          const human::StandardShape& st) {
  js.setStateOf(b, st.state);
  const std::vector<int> segs = js.segmentsIn(b);
  Eigen::Vector3d parentPose, childPose;
  js.posesAt(b, st.key, &parentPose, &childPose);
  b.setPose(segs[0], parentPose);
  b.setPose(segs[1], childPose);
  const std::vector<Eigen::Isometry3d> world = b.worldTransforms();
  const Eigen::Isometry3d toParent = world[segs[0]].inverse();
  auto flat = [](const Eigen::Vector3d& p) { return Eigen::Vector2d(p.y(), -p.z()); };
  std::vector<Line> out;
  for (int s : segs) {
    const Eigen::Isometry3d t = toParent * world[s];
    const human::Segment& seg = b.segment(s);
    out.push_back(
        {{flat(t * Eigen::Vector3d::Zero()), flat(t * Eigen::Vector3d(0, 0, seg.length))}, kAxis});
    for (const human::Ring& r : seg.rings) {
      const int n = static_cast<int>(r.points.size());
      if (n < 3) continue;
      auto p = [&](int k) { return t * r.point(((k % n) + n) % n); };
      std::vector<Eigen::Vector2d> curve;
      for (int j = 0; j < n; ++j) {
        for (int q = 0; q < kSamples; ++q) {
          curve.push_back(flat(human::cardinalCurve(p(j - 1), p(j), p(j + 1), p(j + 2),
                                                    q * 1.0 / kSamples, b.tension)));
        }
      }
      curve.push_back(curve.front());
      out.push_back({std::move(curve), kRing});
    }
    // The lengthwise lines through each ring's point j give the outline.
    const size_t n = seg.rings.empty() ? 0 : seg.rings[0].points.size();
    for (size_t j = 0; j < n && seg.rings.size() > 1; ++j) {
      std::vector<Eigen::Vector2d> along;
      for (const human::Ring& r : seg.rings) {
        if (r.points.size() == n) along.push_back(flat(t * r.point(static_cast<int>(j))));
      }
      if (along.size() > 1) out.push_back({std::move(along), kAlong});
    }
  }
  return out;
}

}  // namespace

StandardsStrip::StandardsStrip(vtkRenderer* overlay) : overlay_(overlay) {
  boxes_ = vtkSmartPointer<vtkPolyData>::New();
  lines_ = vtkSmartPointer<vtkPolyData>::New();
  boxActor_ = polyActor(boxes_);
  lineActor_ = polyActor(lines_);
  for (vtkActor2D* a : {boxActor_.Get(), lineActor_.Get()}) {
    a->VisibilityOff();
    overlay->AddActor2D(a);
  }
  title_ = makeText(13, true);
  overlay->AddActor2D(title_);
}

void StandardsStrip::show(const human::Body& body, const human::JointShapes& js, int joint,
                          uint64_t revision, int current, int windowWidth, int windowHeight) {
  Key key;
  key.joint = joint;
  key.revision = revision;
  key.width = windowWidth;
  key.height = windowHeight;
  try {
    const std::vector<int> segs = js.segmentsIn(body);
    key.lengths[0] = body.segment(segs[0]).length;
    key.lengths[1] = body.segment(segs[1]).length;
    if (!(key == built_)) {
      build(body, js, windowWidth, windowHeight);
      built_ = key;
    }
  } catch (const human::ModelError&) {
    hide();
    return;
  }
  const std::string title = (js.label.empty() ? js.child : js.label) +
                            (js.enabled ? std::string() : std::string(": SHAPE off"));
  title_->SetInput(title.c_str());
  if (current != current_ || !visible_) {
    current_ = current;
    frame();
  }
  visible_ = true;
  boxActor_->VisibilityOn();
  lineActor_->VisibilityOn();
  title_->VisibilityOn();
  for (int c = 0; c < size(); ++c) captions_[c]->VisibilityOn();
}

void StandardsStrip::hide() {
  visible_ = false;
  boxActor_->VisibilityOff();
  lineActor_->VisibilityOff();
  title_->VisibilityOff();
  for (auto& t : captions_) t->VisibilityOff();
}

void StandardsStrip::build(const human::Body& body, const human::JointShapes& js, int windowWidth,
                           int windowHeight) {
  ++builds_;
  const int n = static_cast<int>(js.standards.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto keyOf = [&](int k) {
    const Eigen::VectorXd& q = js.standards[k].key;
    return std::vector<double>(q.data(), q.data() + q.size());
  };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return keyOf(a) < keyOf(b); });

  // The column runs from below the information strip down to the button strip.
  const int strip = std::clamp(static_cast<int>(0.045 * windowHeight + 0.5), 22, 44);
  const int top = windowHeight - strip - 2 * kEdge - 14;  // under the title
  const int bottom = strip + kEdge;
  // In a small window (or with many standards) the views get small, but keep room to draw.
  const int height =
      std::max(kCaption + 16, std::min(kMaxHeight, (top - bottom) / std::max(n, 1) - kEdge));
  const int left = windowWidth - kEdge - kWidth;
  cells_.clear();
  std::vector<std::vector<Line>> drawings;
  Eigen::AlignedBox2d extent;
  for (int c = 0; c < n; ++c) {
    Cell cell;
    cell.standard = order[c];
    cell.caption = human::keyText(js, js.standards[order[c]].key);
    const int y1 = top - c * (height + kEdge);
    cell.box[0] = left;
    cell.box[1] = y1 - height;
    cell.box[2] = left + kWidth;
    cell.box[3] = y1;
    cells_.push_back(cell);
    drawings.push_back(drawing(body, js, js.standards[order[c]]));
    for (const Line& line : drawings.back()) {
      for (const Eigen::Vector2d& p : line.points) extent.extend(p);
    }
  }
  title_->SetPosition(left + kWidth / 2.0, top + kEdge + 6);

  // One scale for every small view, so that they compare; the joint at the same place in each.
  const double drawW = kWidth - 8, drawH = height - kCaption - 6;
  const Eigen::Vector2d span = extent.sizes().cwiseMax(1e-6);
  const double scale = std::min(drawW / span.x(), drawH / span.y());
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> polylines;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  for (int c = 0; c < n; ++c) {
    const Cell& cell = cells_[c];
    const Eigen::Vector2d centre((cell.box[0] + cell.box[2]) / 2.0,
                                 cell.box[1] + kCaption + 3 + drawH / 2);
    for (const Line& line : drawings[c]) {
      polylines->InsertNextCell(static_cast<vtkIdType>(line.points.size()));
      for (const Eigen::Vector2d& p : line.points) {
        const Eigen::Vector2d q = centre + scale * (p - extent.center());
        polylines->InsertCellPoint(pts->InsertNextPoint(q.x(), q.y(), 0));
      }
      colours->InsertNextTypedTuple(line.colour);
    }
    if (static_cast<int>(captions_.size()) <= c) {
      captions_.push_back(makeText(12, false));
      overlay_->AddActor2D(captions_.back());
    }
    captions_[c]->SetInput(cell.caption.c_str());
    captions_[c]->SetPosition(centre.x(), cell.box[1] + kCaption / 2.0 + 2);
  }
  for (size_t c = n; c < captions_.size(); ++c) captions_[c]->VisibilityOff();
  lines_->SetPoints(pts);
  lines_->SetLines(polylines);
  lines_->GetCellData()->SetScalars(colours);
  frame();
}

void StandardsStrip::frame() {
  ColouredQuads quads;
  auto quad = [&](double l, double b, double r, double t, const unsigned char c[3]) {
    quads.add(l, b, r, t, c);
  };
  for (const Cell& cell : cells_) {
    const int* b = cell.box;
    const bool here = cell.standard == current_;
    const int w = here ? 3 : 1;
    quad(b[0] - w, b[1] - w, b[2] + w, b[3] + w, here ? kCurrent : kFrame);
    quad(b[0], b[1], b[2], b[3], kFill);
  }
  quads.writeInto(boxes_);
  for (size_t c = 0; c < cells_.size() && c < captions_.size(); ++c) {
    captions_[c]->GetTextProperty()->SetBold(cells_[c].standard == current_);
  }
}

int StandardsStrip::standardAt(int x, int y) const {
  if (!visible_) return -1;
  for (const Cell& c : cells_) {
    if (x >= c.box[0] && x <= c.box[2] && y >= c.box[1] && y <= c.box[3]) return c.standard;
  }
  return -1;
}

void StandardsStrip::cellBox(int cell, int box[4]) const {
  std::copy(cells_.at(cell).box, cells_.at(cell).box + 4, box);
}

std::string StandardsStrip::title() const {
  const char* t = title_->GetInput();
  return t ? t : "";
}

}  // namespace human::widgets
