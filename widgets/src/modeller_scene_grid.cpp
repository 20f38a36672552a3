// The grid half of the modeller's scene: the ring and vertical curves as VTK lines, their
// front/back colours in each view, and hidden curves.
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPoints.h>

#include <algorithm>
#include <chrono>
#include <optional>

#include "human/widgets/grid_colour.h"
#include "modeller_scene.h"
#include "scene_data.h"

namespace human::widgets {
namespace {

constexpr int kGridSamples = 8, kDragGridSamples = 4;  // samples a span of the grid curves
using Clock = std::chrono::steady_clock;

}  // namespace

void ModellerScene::rebuildGrid() {
  const auto t = Clock::now();
  grid_ = human::gridCurves(*body_, world_, dragging_ ? kDragGridSamples : kGridSamples, shown_);
  updateGrid();
  gridSeconds_ = secondsSince(t);
}

void ModellerScene::updateGridPoints() {
  // The layout is the same: only the curves of the chains evaluated again whose samples or
  // segment moved are copied, and coloured again.
  vtkPoints* pts = gridData_->GetPoints();
  float* p = static_cast<float*>(pts->GetVoidPointer(0));
  bool any = false;
  for (human::GridCurves::ChainSpan& span : grid_.chains) {
    if (!span.dirty) continue;
    span.dirty = false;
    const int end = span.firstCurve + span.curveCount;
    for (int c = span.firstCurve; c < end;) {
      if (!grid_.curves[c].changed) {
        ++c;
        continue;
      }
      // A run of changed curves: their samples are consecutive.
      int last = c;
      while (last < end && grid_.curves[last].changed) ++last;
      const int first = grid_.curves[c].first;
      const int stop = grid_.curves[last - 1].first + grid_.curves[last - 1].count;
      for (int i = first; i < stop; ++i) {
        for (int k = 0; k < 3; ++k) p[3 * i + k] = static_cast<float>(grid_.points[i][k]);
      }
      recolour(c, last);
      any = true;
      c = last;
    }
  }
  if (any) pts->Modified();
}

void ModellerScene::updateGrid() {
  vtkSmartPointer<vtkPoints> pts = floatPoints();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(grid_.points.size()));
  for (size_t i = 0; i < grid_.points.size(); ++i) {
    pts->SetPoint(static_cast<vtkIdType>(i), grid_.points[i].data());
  }
  vtkNew<vtkCellArray> lines;
  gridCellCurve_.clear();
  curveFirstCell_.assign(grid_.curves.size() + 1, 0);
  for (size_t c = 0; c < grid_.curves.size(); ++c) {
    const human::GridCurves::Curve& curve = grid_.curves[c];
    curveFirstCell_[c] = static_cast<int>(gridCellCurve_.size());
    if (hidden_.count({curve.segment, curve.ring, curve.point})) continue;
    const int segments = curve.closed ? curve.count : curve.count - 1;
    for (int k = 0; k < segments; ++k) {
      const vtkIdType ids[2] = {curve.first + k, curve.first + (k + 1) % curve.count};
      lines->InsertNextCell(2, ids);
      gridCellCurve_.push_back(static_cast<int>(c));
    }
  }
  curveFirstCell_.back() = static_cast<int>(gridCellCurve_.size());
  gridData_->SetPoints(pts);
  gridData_->SetLines(lines);
  for (auto& colours : gridColours_) {
    colours->SetNumberOfTuples(lines->GetNumberOfCells());
    colours->Modified();  // recolourView marks it again only where a colour changed
  }
  for (human::GridCurves::ChainSpan& span : grid_.chains) span.dirty = false;
  recolour();
}

void ModellerScene::recolour() { recolour(0, static_cast<int>(grid_.curves.size())); }

void ModellerScene::recolour(int firstCurve, int endCurve) {
  for (int v = 0; v < 4; ++v) {
    // A view whose grid is hidden (GLOBAL while dragging) is coloured when it is shown again.
    if (!gridActors_[v]->GetVisibility()) {
      colourStale_[v] = true;
      continue;
    }
    recolourView(v, firstCurve, endCurve);
  }
}

void ModellerScene::recolourView(int v, int firstCurve, int endCurve) {
  if (firstCurve >= endCurve || curveFirstCell_.empty()) return;
  const human::Body& body = *body_;
  // Every line cell is two points first + k, first + k + 1 (mod the curve) of its curve.
  // The points are in the data's frame (written_): so is the camera, seen through motion_.
  const float* p = static_cast<const float*>(gridData_->GetPoints()->GetVoidPointer(0));
  vtkCamera* camera = layout_.camera(static_cast<View>(v));
  GridCamera eye;
  camera->GetPosition(eye.eye.data());
  camera->GetDirectionOfProjection(eye.direction.data());
  eye.parallel = camera->GetParallelProjection();
  if (!unwritten_.empty()) {
    const Eigen::Isometry3d back = motion_.inverse();
    eye.eye = back * eye.eye;
    eye.direction = back.linear() * eye.direction;
  }
  unsigned char* out = gridColours_[v]->GetPointer(0);
  bool changed = false;
  std::optional<GridHalves> halves;  // of the segment of the curve before (they come in runs)
  int halvesOf = -1;
  for (int curve = firstCurve; curve < endCurve; ++curve) {
    const human::GridCurves::Curve& cu = grid_.curves[curve];
    if (cu.segment != halvesOf) {
      halves.emplace(written_[cu.segment], body.segment(cu.segment).length, eye);
      halvesOf = cu.segment;
    }
    const int cellBegin = curveFirstCell_[curve], cellEnd = curveFirstCell_[curve + 1];
    for (int c = cellBegin; c < cellEnd; ++c) {
      const int k = c - cellBegin, k1 = k + 1 == cu.count ? 0 : k + 1;
      const float* fa = p + 3 * (cu.first + k);
      const float* fb = p + 3 * (cu.first + k1);
      const Eigen::Vector3d mid =
          (Eigen::Vector3d(fa[0], fa[1], fa[2]) + Eigen::Vector3d(fb[0], fb[1], fb[2])) / 2;
      const unsigned char* colour = halves->front(mid) ? kGridFront : kGridBack;
      if (std::equal(colour, colour + 3, out + 3 * c)) continue;
      std::copy(colour, colour + 3, out + 3 * c);
      changed = true;
    }
  }
  // An unchanged array is not sent to the graphics card again.
  if (changed) gridColours_[v]->Modified();
}

void ModellerScene::hideCurve(const Selection& curve) {
  if (curve.kind == Selection::Kind::VerticalCurve) {
    hidden_.insert({curve.segment, -1, curve.point});
  } else if (curve.kind == Selection::Kind::Ring || curve.kind == Selection::Kind::Point) {
    hidden_.insert({curve.segment, curve.ring, -1});
  } else {
    return;
  }
  updateGrid();
  updateHighlight();
}

void ModellerScene::showAllCurves() {
  hidden_.clear();
  updateGrid();
  updateHighlight();
}

Selection ModellerScene::curveOfCell(vtkIdType cell) const {
  Selection s;
  if (cell < 0 || cell >= static_cast<vtkIdType>(gridCellCurve_.size())) return s;
  const human::GridCurves::Curve& c = grid_.curves[gridCellCurve_[cell]];
  s.segment = c.segment;
  if (c.ring >= 0) {
    s.kind = Selection::Kind::Ring;
    s.ring = c.ring;
  } else {
    s.kind = Selection::Kind::VerticalCurve;
    s.point = c.point;
  }
  return s;
}

}  // namespace human::widgets
