#include "modeller_scene.h"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTypeInt32Array.h>

#include <algorithm>
#include <chrono>

#include "human/widgets/grid_colour.h"
#include "surface.h"

namespace human::widgets {
namespace {

constexpr double kHighlight[3] = {1.0, 0.85, 0.1};
constexpr int kGridSamples = 8, kDragGridSamples = 4;  // samples a span of the grid curves

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

vtkSmartPointer<vtkPoints> floatPoints() {
  auto p = vtkSmartPointer<vtkPoints>::New();
  p->SetDataTypeToFloat();
  return p;
}

vtkSmartPointer<vtkActor> lineActor(vtkPolyData* data, const double colour[3], double width,
                                    double pointSize) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  vtkProperty* p = actor->GetProperty();
  p->SetColor(colour[0], colour[1], colour[2]);
  p->LightingOff();
  p->SetLineWidth(width);
  p->SetPointSize(pointSize);
  p->RenderPointsAsSpheresOn();
  return actor;
}

void addLine(vtkPoints* pts, vtkCellArray* cells, const Eigen::Vector3d& a,
             const Eigen::Vector3d& b) {
  const vtkIdType ids[2] = {pts->InsertNextPoint(a.data()), pts->InsertNextPoint(b.data())};
  cells->InsertNextCell(2, ids);
}

}  // namespace

ModellerScene::ModellerScene(ViewLayout& layout, int samples, int dragSamples)
    : layout_(layout), tess_(samples), coarse_(dragSamples) {
  // The grid and the dots lie exactly on the surface: push the polygons back a little.
  vtkMapper::SetResolveCoincidentTopologyToPolygonOffset();

  surface_ = vtkSmartPointer<vtkPolyData>::New();
  surface_->SetPoints(floatPoints());
  vtkSmartPointer<vtkActor> first = makeSurfaceActor(surface_);
  first->GetMapper()->SetRelativeCoincidentTopologyPolygonOffsetParameters(2, 2);
  for (int v = 0; v < 4; ++v) {
    surfaceActors_[v] = v == 0 ? first : vtkSmartPointer<vtkActor>::New();
    surfaceActors_[v]->SetMapper(first->GetMapper());
    surfaceActors_[v]->SetProperty(first->GetProperty());
    surfaceActors_[v]->PickableOff();
    layout_.renderer(static_cast<View>(v))->AddActor(surfaceActors_[v]);
  }

  gridData_ = vtkSmartPointer<vtkPolyData>::New();
  gridData_->SetPoints(floatPoints());
  for (int v = 0; v < 4; ++v) {
    gridColours_[v] = vtkSmartPointer<vtkUnsignedCharArray>::New();
    gridColours_[v]->SetNumberOfComponents(3);
    gridColours_[v]->SetName(("colour" + std::to_string(v)).c_str());
    gridData_->GetCellData()->AddArray(gridColours_[v]);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(gridData_);
    mapper->SetScalarModeToUseCellFieldData();
    mapper->SelectColorArray(gridColours_[v]->GetName());
    mapper->SetColorModeToDirectScalars();
    mapper->ScalarVisibilityOn();
    gridActors_[v] = vtkSmartPointer<vtkActor>::New();
    gridActors_[v]->SetMapper(mapper);
    gridActors_[v]->GetProperty()->LightingOff();
    gridActors_[v]->GetProperty()->SetLineWidth(1.5);
    layout_.renderer(static_cast<View>(v))->AddActor(gridActors_[v]);
  }

  const double white[3] = {1, 1, 1};
  pointsData_ = vtkSmartPointer<vtkPolyData>::New();
  pointsData_->SetPoints(floatPoints());
  points_ = lineActor(pointsData_, white, 1, 4.5);
  layout_.addProp(points_);

  skeletonData_ = vtkSmartPointer<vtkPolyData>::New();
  skeletonData_->SetPoints(floatPoints());
  skeleton_ = lineActor(skeletonData_, white, 2, 6);
  layout_.addOverlayProp(skeleton_);
  // The joints are dots of their own so that a pick near a joint finds a segment's line.
  jointsData_ = vtkSmartPointer<vtkPolyData>::New();
  jointsData_->SetPoints(floatPoints());
  joints_ = lineActor(jointsData_, white, 2, 6);
  joints_->PickableOff();
  layout_.addOverlayProp(joints_);

  highlightData_ = vtkSmartPointer<vtkPolyData>::New();
  highlightData_->SetPoints(floatPoints());
  highlight_ = lineActor(highlightData_, kHighlight, 3, 11);
  highlight_->PickableOff();
  layout_.addOverlayProp(highlight_);

  axesData_ = vtkSmartPointer<vtkPolyData>::New();
  axesData_->SetPoints(floatPoints());
  axes_ = lineActor(axesData_, white, 2.5, 1);
  axes_->GetMapper()->ScalarVisibilityOn();
  axes_->GetMapper()->SetColorModeToDirectScalars();
  axes_->GetMapper()->SetScalarModeToUseCellData();
  axes_->PickableOff();
  axes_->VisibilityOff();
  layout_.addOverlayProp(axes_);
}

const human::Body& ModellerScene::noBody() {
  static const human::Body empty;
  return empty;
}

bool ModellerScene::shown(int segment) const {
  return shown_.empty() ||
         (segment >= 0 && segment < static_cast<int>(shown_.size()) && shown_[segment]);
}

void ModellerScene::update(const human::Body& body) {
  human::BodyChange all;
  all.everything();
  update(body, all);
}

void ModellerScene::update(const human::Body& body, const human::BodyChange& change) {
  const bool fresh = body_ != &body || body.size() != static_cast<int>(world_.size());
  human::BodyChange c = change;
  if (fresh) c.everything();
  body_ = &body;
  world_ = body.worldTransforms();  // the one pass of this event
  if (static_cast<int>(shown_.size()) != body.size()) shown_.clear();
  updateSurface(c);
  if (c.rebuild()) {
    rebuildGrid();
  } else {
    const auto t = Clock::now();
    if (human::updateGridCurves(body, world_, c, grid_)) {
      updateGrid();
    } else {
      updateGridPoints();
    }
    gridSeconds_ = since(t);
  }
  updateSkeletonAndPoints(c.rebuild());
  updateHighlight();
  applyVisibility();
}

void ModellerScene::updateSurface(const human::BodyChange& change) {
  const auto t = Clock::now();
  human::Tessellator& tess = dragging_ ? coarse_ : tess_;
  // The tessellator not shown keeps what it missed, for when it is shown again.
  human::BodyChange& missed = dragging_ ? coarseMissed_ : fineMissed_;
  (dragging_ ? fineMissed_ : coarseMissed_).merge(change);
  missed.merge(change);
  const human::Mesh& mesh = tess.update(*body_, missed);
  missed.clear();
  if (active_ != &tess) {
    active_ = &tess;
    trianglesStale_ = true;
  }
  const vtkIdType n = static_cast<vtkIdType>(mesh.positions.size());
  vtkPoints* pts = surface_->GetPoints();
  auto* normals = vtkFloatArray::SafeDownCast(surface_->GetPointData()->GetNormals());
  if (!normals || pts->GetNumberOfPoints() != n) {
    pts->SetNumberOfPoints(n);
    auto fresh = vtkSmartPointer<vtkFloatArray>::New();
    fresh->SetName("Normals");
    fresh->SetNumberOfComponents(3);
    fresh->SetNumberOfTuples(n);
    surface_->GetPointData()->SetNormals(fresh);
    normals = fresh;
    trianglesStale_ = true;
  }
  float* p = static_cast<float*>(pts->GetVoidPointer(0));
  float* q = normals->GetPointer(0);
  auto copy = [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      for (int k = 0; k < 3; ++k) {
        p[3 * i + k] = static_cast<float>(mesh.positions[i][k]);
        q[3 * i + k] = static_cast<float>(mesh.normals[i][k]);
      }
    }
  };
  // Only what the tessellator wrote, unless the arrays were made afresh or showed the other one.
  const bool all = trianglesStale_ || tess.stats().full;
  if (all) {
    copy(0, static_cast<int>(n));
  } else {
    for (const auto& [begin, end] : tess.written()) copy(begin, end);
  }
  if (all || !tess.written().empty()) {
    pts->Modified();
    normals->Modified();
  }
  if (all) updateTriangles();
  surfaceSeconds_ = since(t);
}

void ModellerScene::updateTriangles() {
  const human::Mesh& mesh = active_->mesh();
  vtkNew<vtkTypeInt32Array> offsets, connectivity;
  offsets->Allocate(static_cast<vtkIdType>(mesh.triangles.size()) + 1);
  connectivity->Allocate(3 * static_cast<vtkIdType>(mesh.triangles.size()));
  int32_t count = 0;
  for (const auto& tri : mesh.triangles) {
    if (!shown(mesh.segment[tri[0]])) continue;
    offsets->InsertNextValue(count);
    for (int k = 0; k < 3; ++k) connectivity->InsertNextValue(tri[k]);
    count += 3;
  }
  offsets->InsertNextValue(count);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  surface_->SetPolys(cells);
  trianglesStale_ = false;
}

void ModellerScene::rebuildGrid() {
  const auto t = Clock::now();
  grid_ = human::gridCurves(*body_, world_, dragging_ ? kDragGridSamples : kGridSamples, shown_);
  updateGrid();
  gridSeconds_ = since(t);
}

void ModellerScene::updateGridPoints() {
  // The layout is the same: only the points of the chains evaluated again, and their colours.
  vtkPoints* pts = gridData_->GetPoints();
  float* p = static_cast<float*>(pts->GetVoidPointer(0));
  for (human::GridCurves::ChainSpan& span : grid_.chains) {
    if (!span.dirty) continue;
    for (int i = span.firstPoint; i < span.firstPoint + span.pointCount; ++i) {
      for (int k = 0; k < 3; ++k) p[3 * i + k] = static_cast<float>(grid_.points[i][k]);
    }
    recolour(span.firstCurve, span.firstCurve + span.curveCount);
    span.dirty = false;
  }
  pts->Modified();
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
  for (auto& colours : gridColours_) colours->SetNumberOfTuples(lines->GetNumberOfCells());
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
  const float* p = static_cast<const float*>(gridData_->GetPoints()->GetVoidPointer(0));
  vtkCamera* camera = layout_.camera(static_cast<View>(v));
  GridCamera eye;
  camera->GetPosition(eye.eye.data());
  camera->GetDirectionOfProjection(eye.direction.data());
  eye.parallel = camera->GetParallelProjection();
  unsigned char* out = gridColours_[v]->GetPointer(0);
  for (int curve = firstCurve; curve < endCurve; ++curve) {
    const human::GridCurves::Curve& cu = grid_.curves[curve];
    const GridHalves halves(world_[cu.segment], body.segment(cu.segment).length, eye);
    for (int c = curveFirstCell_[curve]; c < curveFirstCell_[curve + 1]; ++c) {
      const int k = c - curveFirstCell_[curve];
      const float* fa = p + 3 * (cu.first + k);
      const float* fb = p + 3 * (cu.first + (k + 1) % cu.count);
      const Eigen::Vector3d mid =
          (Eigen::Vector3d(fa[0], fa[1], fa[2]) + Eigen::Vector3d(fb[0], fb[1], fb[2])) / 2;
      const unsigned char* colour = halves.front(mid) ? kGridFront : kGridBack;
      std::copy(colour, colour + 3, out + 3 * c);
    }
  }
  gridColours_[v]->Modified();
}

void ModellerScene::updateSkeletonAndPoints(bool rebuild) {
  // Segments: a line from the proximal to the distal joint; cell data "segment".
  vtkSmartPointer<vtkPoints> sp = floatPoints();
  vtkNew<vtkCellArray> lines, dots;
  std::vector<Eigen::Vector3d> joints;
  auto addDot = [&](const Eigen::Vector3d& p, vtkIdType id) {
    for (const Eigen::Vector3d& q : joints) {
      if ((p - q).norm() < 1e-9) return;
    }
    joints.push_back(p);
    dots->InsertNextCell(1, &id);
  };
  std::vector<int> lineSegment;
  for (int i = 0; i < body_->size(); ++i) {
    if (!shown(i)) continue;
    const Eigen::Vector3d a = world_[i].translation();
    const Eigen::Vector3d b = world_[i] * Eigen::Vector3d(0, 0, body_->segment(i).length);
    const vtkIdType ia = sp->InsertNextPoint(a.data()), ib = sp->InsertNextPoint(b.data());
    const vtkIdType ids[2] = {ia, ib};
    lines->InsertNextCell(2, ids);
    lineSegment.push_back(i);
    addDot(a, ia);
    addDot(b, ib);
  }
  vtkNew<vtkIntArray> segmentIds;
  segmentIds->SetName("segment");
  for (int s : lineSegment) segmentIds->InsertNextValue(s);
  skeletonData_->SetPoints(sp);
  skeletonData_->SetLines(lines);
  jointsData_->SetPoints(sp);
  jointsData_->SetVerts(dots);
  skeletonData_->GetCellData()->Initialize();
  skeletonData_->GetCellData()->AddArray(segmentIds);

  // Control points; a pole ring (all its points at one place) is one dot.
  std::vector<std::tuple<int, int, int>> ids;
  std::vector<Eigen::Vector3d> at;
  ids.reserve(pointIds_.size());
  at.reserve(pointIds_.size());
  for (int i = 0; i < body_->size(); ++i) {
    if (!shown(i)) continue;
    const human::Segment& s = body_->segment(i);
    for (int r = 0; r < static_cast<int>(s.rings.size()); ++r) {
      const human::Ring& ring = s.rings[r];
      const bool pole = ring.sx == 0 && ring.sy == 0;
      const int n = pole ? std::min<int>(1, ring.points.size()) : ring.points.size();
      for (int j = 0; j < n; ++j) {
        at.push_back(world_[i] * ring.point(j));
        ids.emplace_back(i, r, j);
      }
    }
  }
  vtkPoints* old = pointsData_->GetPoints();
  if (!rebuild && ids == pointIds_ && old && old->GetNumberOfPoints() == vtkIdType(at.size())) {
    // The same dots: move them in place.
    float* p = static_cast<float*>(old->GetVoidPointer(0));
    for (size_t k = 0; k < at.size(); ++k) {
      for (int c = 0; c < 3; ++c) p[3 * k + c] = static_cast<float>(at[k][c]);
    }
    old->Modified();
    return;
  }
  vtkSmartPointer<vtkPoints> pp = floatPoints();
  vtkNew<vtkCellArray> verts;
  for (const Eigen::Vector3d& w : at) {
    const vtkIdType id = pp->InsertNextPoint(w.data());
    verts->InsertNextCell(1, &id);
  }
  pointIds_ = std::move(ids);
  pointsData_->SetPoints(pp);
  pointsData_->SetVerts(verts);
}

void ModellerScene::setHighlight(const Selection& s) {
  highlighted_ = s;
  updateHighlight();
}

void ModellerScene::updateHighlight() {
  vtkSmartPointer<vtkPoints> pts = floatPoints();
  vtkNew<vtkCellArray> lines, verts;
  const Selection& s = highlighted_;
  const bool valid = s.segment >= 0 && s.segment < body_->size();
  if (valid && (s.kind == Selection::Kind::Segment || s.kind == Selection::Kind::VerticalCurve)) {
    addLine(pts, lines, world_[s.segment].translation(),
            world_[s.segment] * Eigen::Vector3d(0, 0, body_->segment(s.segment).length));
  }
  if (valid && s.kind != Selection::Kind::Segment) {
    // The ring curve (for a ring or a point) or the vertical curve.
    for (const human::GridCurves::Curve& c : grid_.curves) {
      if (c.segment != s.segment || hidden_.count({c.segment, c.ring, c.point})) continue;
      const bool match = s.kind == Selection::Kind::VerticalCurve
                             ? (c.ring < 0 && c.point == s.point)
                             : (c.ring == s.ring && c.point < 0);
      if (!match) continue;
      const int segments = c.closed ? c.count : c.count - 1;
      for (int k = 0; k < segments; ++k) {
        addLine(pts, lines, grid_.points[c.first + k], grid_.points[c.first + (k + 1) % c.count]);
      }
    }
  }
  if (valid && s.kind == Selection::Kind::Point) {
    const Eigen::Vector3d p = anchor(s);
    const vtkIdType id = pts->InsertNextPoint(p.data());
    verts->InsertNextCell(1, &id);
  }
  highlightData_->SetPoints(pts);
  highlightData_->SetLines(lines);
  highlightData_->SetVerts(verts);
}

void ModellerScene::setJointAxes(bool show, const Eigen::Isometry3d& fixed,
                                 const Eigen::Isometry3d& turning, double size) {
  axes_->SetVisibility(show);
  if (!show) return;
  vtkSmartPointer<vtkPoints> pts = floatPoints();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  // The fixed axes in pale colours and longer, the turning ones in full colour.
  const unsigned char pale[3][3] = {{255, 170, 170}, {170, 235, 170}, {170, 190, 255}};
  const unsigned char full[3][3] = {{220, 30, 30}, {20, 150, 20}, {30, 60, 230}};
  for (int frame = 0; frame < 2; ++frame) {
    const Eigen::Isometry3d& f = frame == 0 ? fixed : turning;
    const double len = frame == 0 ? 1.25 * size : size;
    for (int a = 0; a < 3; ++a) {
      addLine(pts, lines, f.translation(), f * Eigen::Vector3d(Eigen::Vector3d::Unit(a) * len));
      colours->InsertNextTypedTuple(frame == 0 ? pale[a] : full[a]);
    }
  }
  axesData_->SetPoints(pts);
  axesData_->SetLines(lines);
  axesData_->GetCellData()->SetScalars(colours);
}

void ModellerScene::setShownSegments(std::vector<char> shown) {
  if (shown == shown_) return;
  shown_ = std::move(shown);
  trianglesStale_ = true;
  if (body_->size() == 0) return;
  updateTriangles();
  rebuildGrid();
  updateSkeletonAndPoints(true);
  updateHighlight();
}

void ModellerScene::setSurfaceVisible(bool on) {
  surfaceOn_ = on;
  applyVisibility();
}

void ModellerScene::setGridVisible(bool on) {
  gridOn_ = on;
  applyVisibility();
}

void ModellerScene::setDragDetail(bool dragging) {
  if (dragging == dragging_) return;
  dragging_ = dragging;
  if (body_->size() > 0) {
    updateSurface(human::BodyChange());  // what the other tessellator missed
    rebuildGrid();
    updateHighlight();
  }
  applyVisibility();
}

void ModellerScene::applyVisibility() {
  for (int v = 0; v < 4; ++v) {
    const bool dragView =
        std::find(dragViews_.begin(), dragViews_.end(), static_cast<View>(v)) != dragViews_.end();
    const bool surface = surfaceOn_ && (!dragging_ || dragView);
    surfaceActors_[v]->SetVisibility(surface);
    // While dragging, a view without its surface shows the grid, as the thesis did (6.1), and
    // a view with its surface shows the surface alone.
    gridActors_[v]->SetVisibility(dragging_ ? !surface : gridOn_);
    if (gridActors_[v]->GetVisibility() && colourStale_[v]) {
      colourStale_[v] = false;
      recolourView(v, 0, static_cast<int>(grid_.curves.size()));
    }
  }
  points_->SetVisibility(gridOn_ || dragging_);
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

Selection ModellerScene::pointOfCell(vtkIdType cell) const {
  Selection s;
  if (cell < 0 || cell >= static_cast<vtkIdType>(pointIds_.size())) return s;
  s.kind = Selection::Kind::Point;
  std::tie(s.segment, s.ring, s.point) = pointIds_[cell];
  return s;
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

Selection ModellerScene::segmentOfCell(vtkIdType cell) const {
  Selection s;
  vtkDataArray* ids = skeletonData_->GetCellData()->GetArray("segment");
  if (!ids || cell < 0 || cell >= ids->GetNumberOfTuples()) return s;
  const int segment = static_cast<int>(ids->GetTuple1(cell));
  if (segment < 0) return s;
  s.kind = Selection::Kind::Segment;
  s.segment = segment;
  return s;
}

Eigen::Vector3d ModellerScene::anchor(const Selection& s) const {
  if (s.segment < 0 || s.segment >= body_->size()) return Eigen::Vector3d::Zero();
  const human::Segment& seg = body_->segment(s.segment);
  const bool ring = s.ring >= 0 && s.ring < static_cast<int>(seg.rings.size());
  if (s.kind == Selection::Kind::Point && ring && s.point >= 0 &&
      s.point < static_cast<int>(seg.rings[s.ring].points.size())) {
    return world_[s.segment] * seg.rings[s.ring].point(s.point);
  }
  if (s.kind == Selection::Kind::Ring && ring) {
    return world_[s.segment] * seg.rings[s.ring].transform().translation();
  }
  return world_[s.segment] * Eigen::Vector3d(0, 0, seg.length / 2);
}

void ModellerScene::bounds(double out[6]) const {
  double b[6];
  bool any = false;
  auto merge = [&](vtkPolyData* d) {
    if (d->GetNumberOfPoints() == 0) return;
    d->GetBounds(b);
    for (int k = 0; k < 3; ++k) {
      out[2 * k] = any ? std::min(out[2 * k], b[2 * k]) : b[2 * k];
      out[2 * k + 1] = any ? std::max(out[2 * k + 1], b[2 * k + 1]) : b[2 * k + 1];
    }
    any = true;
  };
  merge(surface_);
  merge(gridData_);
  merge(skeletonData_);
  if (!any) {
    const double unit[6] = {-0.5, 0.5, -0.5, 0.5, 0, 1};
    std::copy(unit, unit + 6, out);
  }
}

}  // namespace human::widgets
