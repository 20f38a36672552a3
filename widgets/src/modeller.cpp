#include "human/widgets/modeller.h"

#include <vtkCamera.h>
#include <vtkCoordinate.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "human/io.h"
#include "human/slots.h"
#include "x_pointer.h"

namespace human::widgets {
namespace {

constexpr double kDeg = M_PI / 180;
constexpr double kAnglePerPixel = 0.5 * kDeg;  // MOVE JOINT, tilt, twist, MOVE OBJECT
constexpr double kAngleStep = 5 * kDeg;        // the buttons' step for an angle
constexpr double kScalePerPixel = 0.003;       // factor exp(k * pixels) for sizes
constexpr double kScaleStep = 1.05;            // the buttons' step for a size
constexpr double kZoomStep = 1.1;
constexpr double kOrbitPerPixel = 0.4;  // degrees, CHANGE VIEW in GLOBAL
constexpr int kDepthStepPixels = 5;     // DRAG POINT's buttons
constexpr int kBoundaryPixels = 10;     // "at any boundary" of table 3-1

std::string fmt(const char* f, double a) {
  char b[64];
  std::snprintf(b, sizeof b, f, a);
  return b;
}

std::string describe(const human::Body& body, const Selection& s) {
  if (s.empty() || s.segment < 0 || s.segment >= body.size()) return "";
  std::string d = body.segment(s.segment).name;
  if (s.kind == Selection::Kind::Ring || s.kind == Selection::Kind::Point) {
    d += " ring " + std::to_string(s.ring);
  }
  if (s.kind == Selection::Kind::Point) d += " point " + std::to_string(s.point);
  if (s.kind == Selection::Kind::VerticalCurve) d += " vertical curve " + std::to_string(s.point);
  return d;
}

bool validSelection(const human::Body& body, const Selection& s) {
  if (s.empty()) return true;
  if (s.segment < 0 || s.segment >= body.size()) return false;
  const human::Segment& seg = body.segment(s.segment);
  if (s.kind == Selection::Kind::Ring || s.kind == Selection::Kind::Point) {
    if (s.ring < 0 || s.ring >= static_cast<int>(seg.rings.size())) return false;
  }
  if (s.kind == Selection::Kind::Point) {
    return s.point >= 0 && s.point < static_cast<int>(seg.rings[s.ring].points.size());
  }
  return true;
}

bool editsBody(Mode m) {
  return m == Mode::MoveJoint || m == Mode::DragPoint || m == Mode::ChangeSegment ||
         m == Mode::MoveRing || m == Mode::ChangeRing || m == Mode::MoveObject;
}

// Where each mode's menu item appears (table 3-1), for the HELP screen.
const char* menuPlace(Mode m) {
  switch (m) {
    case Mode::MoveJoint:
    case Mode::ChangeSegment:
      return "segment";
    case Mode::DragPoint:
      return "point";
    case Mode::MoveRing:
    case Mode::ChangeRing:
      return "point, ring";
    case Mode::ChangeView:
    case Mode::MoveObject:
      return "in a view";
    case Mode::PostureIO:
    case Mode::ShapeIO:
    case Mode::Help:
      return "border";
    case Mode::Pick:
      return "release the button";
  }
  return "";
}

}  // namespace

Modeller::Modeller(vtkRenderWindow* window, human::Body body, ModellerOptions options,
                   KeyBindings keys)
    : window_(window),
      options_(std::move(options)),
      keys_(std::move(keys)),
      editor_(std::move(body)) {
  editor_.setShapeHook(options_.shapeHook);
  layout_ = std::make_unique<ViewLayout>(window_);
  // Layer 2: the menus, the HELP screen, the slots and the cursor glyphs, over every view.
  window_->SetNumberOfLayers(3);
  hud_ = vtkSmartPointer<vtkRenderer>::New();
  hud_->SetLayer(2);
  hud_->InteractiveOff();
  hud_->SetViewport(0, 0, 1, 1);
  window_->AddRenderer(hud_);

  scene_ = std::make_unique<ModellerScene>(*layout_, options_.samples);
  scene_->setDragSurfaceViews(options_.dragSurfaceViews);
  picker_ = std::make_unique<ScenePicker>(*layout_, *scene_);
  // In drawing order: the glyph last, over the menu and the slots.
  help_ = std::make_unique<HelpPanel>(hud_);
  slots_ = std::make_unique<SlotBar>(hud_);
  menu_ = std::make_unique<PopupMenu>(hud_);
  glyph_ = std::make_unique<CursorGlyph>(hud_);

  scene_->update(editor_.body(), true);
  sceneRevision_ = editor_.revision();
  sceneTopology_ = editor_.topologyRevision();
  savedRevision_ = editor_.revision();
  fitViews();
  updateStatus();
}

Modeller::~Modeller() { stopDwell(); }

void Modeller::setInteractor(vtkRenderWindowInteractor* interactor, bool live) {
  interactor_ = interactor;
  live_ = live;
  updateCursor();
}

// --- geometry of the views ---------------------------------------------------------------------

std::optional<View> Modeller::viewAt(int x, int y) const {
  for (View v : layout_->views()) {
    if (layout_->renderer(v)->IsInViewport(x, y)) return v;
  }
  return std::nullopt;
}

bool Modeller::atBoundary(int x, int y) const {
  const std::optional<View> v = viewAt(x, y);
  if (!v) return true;  // the strips and the gaps between the views
  const int* size = window_->GetSize();
  const double* vp = layout_->renderer(*v)->GetViewport();
  const double x0 = vp[0] * size[0], x1 = vp[2] * size[0], y0 = vp[1] * size[1],
               y1 = vp[3] * size[1];
  return x - x0 < kBoundaryPixels || x1 - x < kBoundaryPixels || y - y0 < kBoundaryPixels ||
         y1 - y < kBoundaryPixels;
}

Eigen::Vector2d Modeller::toDisplay(View view, const Eigen::Vector3d& p) const {
  vtkNew<vtkCoordinate> c;
  c->SetCoordinateSystemToWorld();
  c->SetValue(p.x(), p.y(), p.z());
  const double* d = c->GetComputedDoubleDisplayValue(layout_->renderer(view));
  return Eigen::Vector2d(d[0], d[1]);
}

void Modeller::viewBasis(View view, Eigen::Vector3d& right, Eigen::Vector3d& up,
                         Eigen::Vector3d& towardEye) const {
  vtkCamera* cam = layout_->camera(view);
  Eigen::Vector3d dop, vup;
  cam->GetDirectionOfProjection(dop.data());
  cam->GetViewUp(vup.data());
  right = dop.cross(vup).normalized();
  up = right.cross(dop).normalized();
  towardEye = -dop.normalized();
}

double Modeller::pixelSize(View view, const Eigen::Vector3d& at) const {
  vtkRenderer* r = layout_->renderer(view);
  const double* vp = r->GetViewport();
  const double heightPx = std::max(1.0, (vp[3] - vp[1]) * window_->GetSize()[1]);
  vtkCamera* cam = layout_->camera(view);
  if (cam->GetParallelProjection()) return 2 * cam->GetParallelScale() / heightPx;
  Eigen::Vector3d eye, dop;
  cam->GetPosition(eye.data());
  cam->GetDirectionOfProjection(dop.data());
  const double depth = std::max((at - eye).dot(dop), 1e-3);
  return 2 * depth * std::tan(cam->GetViewAngle() * kDeg / 2) / heightPx;
}

void Modeller::fitViews() {
  double b[6];
  scene_->bounds(b);
  layout_->fitCameras(b);
  afterCamera();
}

void Modeller::afterCamera() {
  for (View v : {View::Front, View::Side, View::Top, View::Global}) {
    layout_->renderer(v)->ResetCameraClippingRange();
  }
  scene_->recolour();
}

void Modeller::zoom(View view, double factor) {
  vtkCamera* cam = layout_->camera(view);
  if (cam->GetParallelProjection()) {
    cam->SetParallelScale(cam->GetParallelScale() / factor);
  } else {
    cam->Dolly(factor);
  }
  afterCamera();
}

// --- input ---------------------------------------------------------------------------------

void Modeller::press(Button button, int x, int y, bool shift, bool ctrl) {
  (void)shift;
  (void)ctrl;
  lastX_ = x;
  lastY_ = y;
  if (busy_) return;
  if (button == Button::Left) {
    if (fromKey_ && mode_ != Mode::Pick) {
      finishMode(true);  // a click ends a mode entered from the keyboard
      render();
      return;
    }
    if (mode_ != Mode::Pick || menu_->isOpen()) return;
    leftHeld_ = true;
    openMenu(x, y);
    render();
    return;
  }
  if (menu_->isOpen()) return;
  const int sign = button == Button::Middle ? 1 : -1;
  if (mode_ != Mode::Pick) {
    third(sign);
  } else if (const std::optional<View> v = viewAt(x, y)) {
    zoom(*v, sign > 0 ? kZoomStep : 1 / kZoomStep);
  }
  updateStatus();
  render();
}

void Modeller::release(Button button, int x, int y) {
  lastX_ = x;
  lastY_ = y;
  if (button != Button::Left) return;
  const bool wasHeld = leftHeld_;
  leftHeld_ = false;
  if (menu_->isOpen()) {
    // Releasing over an action item that the pointer was moved to does it; over a mode item
    // (before the dwell), nothing.
    const int h = menu_->highlighted();
    const int id = h >= 0 ? menu_->item(h).id : 0;
    menu_->close();
    stopDwell();
    if (id > 0 && id < kModeBase && menuMoved_) perform(id);
    updateStatus();
    updateCursor();
    render();
    return;
  }
  if (wasHeld && mode_ != Mode::Pick && !fromKey_) {
    finishMode(true);
    render();
  }
}

void Modeller::move(int x, int y, bool shift, bool ctrl) {
  (void)ctrl;
  const int dx = x - lastX_, dy = y - lastY_;
  lastX_ = x;
  lastY_ = y;
  if (busy_) return;
  if (menu_->isOpen()) {
    const int before = menu_->highlighted();
    if (menu_->hover(x, y) != before) {
      menuMoved_ = true;
      startDwell();
      render();
    }
    return;
  }
  if (mode_ == Mode::Pick) return;
  if (!leftHeld_ && !fromKey_) return;
  if (dx != 0 || dy != 0 || mode_ == Mode::PostureIO || mode_ == Mode::ShapeIO) {
    drive(dx, dy, shift);
    updateStatus();
  }
  updateCursor();
  render();
}

void Modeller::wheel(int steps, int x, int y) {
  if (busy_ || menu_->isOpen() || steps == 0) return;
  if (mode_ != Mode::Pick) {
    for (int k = 0; k < std::abs(steps); ++k) third(steps > 0 ? 1 : -1);
  } else if (const std::optional<View> v = viewAt(x, y)) {
    zoom(*v, std::pow(kZoomStep, steps));
  }
  updateStatus();
  render();
}

void Modeller::key(const std::string& keysym, bool ctrl, bool shift, bool alt, int x, int y) {
  if (busy_ || keysym.empty()) return;
  const std::string command = keys_.command(KeyBindings::chord(keysym, ctrl, shift, alt));
  if (command.empty()) return;
  execute(command, x, y);
  render();
}

void Modeller::timer() {
  dwellTimer_ = -1;
  if (!menu_->isOpen()) return;
  const int h = menu_->highlighted();
  if (h < 0) return;
  choose(menu_->item(h).id);
  render();
}

void Modeller::resized() {
  layout_->updateGeometry();
  if (menu_->isOpen()) menu_->close();
  afterCamera();
  updateStatus();
  render();
}

// --- the menu ------------------------------------------------------------------------------

void Modeller::openMenu(int x, int y) {
  using K = Selection::Kind;
  std::vector<PopupMenu::Item> items;
  auto mode = [](Mode m) { return kModeBase + static_cast<int>(m); };
  std::string title;
  const std::optional<View> v = viewAt(x, y);
  if (!v || atBoundary(x, y)) {
    title = "FILES AND HELP";
    items = {{"posture I/O", mode(Mode::PostureIO)},
             {"shape I/O", mode(Mode::ShapeIO)},
             {"help", mode(Mode::Help)}};
  } else {
    const Selection hit = picker_->pick(*v, x, y);
    if (!hit.empty()) {
      select(hit, *v);
      title = describe(editor_.body(), hit);
      switch (hit.kind) {
        case K::Segment:
          items = {{"move joint", mode(Mode::MoveJoint)},
                   {"edit shape", mode(Mode::ChangeSegment)}};
          break;
        case K::VerticalCurve:
          items = {{"move joint", mode(Mode::MoveJoint)},
                   {"edit shape", mode(Mode::ChangeSegment)},
                   {"hide curve", kHideCurve}};
          break;
        case K::Point:
          items = {{"drag point", mode(Mode::DragPoint)}, {"edit shape", mode(Mode::ChangeRing)},
                   {"move ring", mode(Mode::MoveRing)},   {"insert ring", kInsertRing},
                   {"delete ring", kDeleteRing},          {"hide ring", kHideCurve}};
          break;
        case K::Ring:
          items = {{"move ring", mode(Mode::MoveRing)},
                   {"edit shape", mode(Mode::ChangeRing)},
                   {"insert ring", kInsertRing},
                   {"delete ring", kDeleteRing},
                   {"hide ring", kHideCurve}};
          break;
        case K::None:
          break;
      }
    } else {
      title = std::string(viewLabel(*v));
      items = {{"change view", mode(Mode::ChangeView)}, {"move object", mode(Mode::MoveObject)}};
      if (!selection_.empty()) items.push_back({"unpick", kUnpick});
    }
    activeView_ = *v;
  }
  const int* size = window_->GetSize();
  menu_->open(title, std::move(items), x, y, size[0], size[1]);
  menuMoved_ = false;
  startDwell();
  updateStatus();
  updateCursor();
}

void Modeller::choose(int item) {
  menu_->close();
  stopDwell();
  if (item >= kModeBase) {
    if (!enterMode(static_cast<Mode>(item - kModeBase), false, lastX_, lastY_)) leftHeld_ = false;
  } else {
    perform(item);
  }
  updateStatus();
  updateCursor();
}

void Modeller::startDwell() {
  stopDwell();
  if (interactor_ && menu_->isOpen()) {
    dwellTimer_ = interactor_->CreateOneShotTimer(
        static_cast<unsigned long>(std::max(1.0, 1000 * options_.menuDwellSeconds)));
  }
}

void Modeller::stopDwell() {
  if (interactor_ && dwellTimer_ >= 0) interactor_->DestroyTimer(dwellTimer_);
  dwellTimer_ = -1;
}

// --- modes ---------------------------------------------------------------------------------

bool Modeller::enterMode(Mode m, bool fromKey, int x, int y) {
  using K = Selection::Kind;
  const Selection& s = selection_;
  auto need = [&](bool ok, const char* what) {
    if (!ok) message_ = std::string(modeInfo(m).name) + ": pick " + what + " first";
    return ok;
  };
  switch (m) {
    case Mode::MoveJoint:
    case Mode::ChangeSegment:
      if (!need(s.segment >= 0, "a segment")) return false;
      break;
    case Mode::DragPoint:
      if (!need(s.kind == K::Point, "a control point")) return false;
      break;
    case Mode::MoveRing:
    case Mode::ChangeRing:
      if (!need(s.kind == K::Point || s.kind == K::Ring, "a ring or a control point")) return false;
      break;
    default:
      break;
  }
  if (mode_ != Mode::Pick) finishMode(true);
  message_.clear();
  if (fromKey) {
    const std::optional<View> v = viewAt(x, y);
    activeView_ = v ? *v : (s.empty() ? activeView_ : pickView_);
  }
  mode_ = m;
  fromKey_ = fromKey;
  if (editsBody(m)) editor_.begin(modeInfo(m).name);
  if (m == Mode::MoveObject) {
    double b[6];
    scene_->bounds(b);
    pivot_ = Eigen::Vector3d((b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2);
  }
  if (editsBody(m) && m != Mode::MoveObject) scene_->setDragDetail(true);
  if (m == Mode::Help) {
    const int* size = window_->GetSize();
    help_->show(helpScreenText(), size[0], size[1]);
  }
  if (m == Mode::PostureIO || m == Mode::ShapeIO) {
    refreshSlots();
    slot_ = SlotBar::slotAt(x, window_->GetSize()[0]);
  }
  afterEdit();
  updateStatus();
  updateCursor();
  return true;
}

void Modeller::finishMode(bool commit) {
  const Mode was = mode_;
  if (editsBody(was)) {
    if (commit) {
      editor_.end();
    } else {
      editor_.cancel();
    }
  }
  mode_ = Mode::Pick;
  fromKey_ = false;
  scene_->setDragDetail(false);
  scene_->setJointAxes(false);
  slots_->hide();
  help_->hide();
  afterEdit();
  // Thesis 6.1: after viewing, the pointer goes back to the picked point to be picked again.
  if (was == Mode::ChangeView || was == Mode::MoveObject || was == Mode::Help) {
    warpPointerToSelection();
  }
  updateStatus();
  updateCursor();
}

void Modeller::drive(int dx, int dy, bool shift) {
  const human::Body& body = editor_.body();
  const Selection& s = selection_;
  Eigen::Vector3d right, up, toward;
  viewBasis(activeView_, right, up, toward);
  switch (mode_) {
    case Mode::MoveJoint:
      editor_.rotateJoint(s.segment, Eigen::Vector3d(dy, dx, 0) * kAnglePerPixel);
      break;
    case Mode::DragPoint: {
      const Eigen::Vector3d at = scene_->anchor(s);
      const Eigen::Vector3d world = (right * dx + up * dy) * pixelSize(activeView_, at);
      const Eigen::Isometry3d w = body.worldTransforms()[s.segment];
      editor_.movePoint(s.segment, s.ring, s.point, w.linear().transpose() * world);
      break;
    }
    case Mode::ChangeSegment:
      editor_.changeSegment(s.segment, std::exp(kScalePerPixel * dy), std::exp(kScalePerPixel * dx),
                            1);
      break;
    case Mode::MoveRing: {
      const double size = pixelSize(activeView_, scene_->anchor(s));
      editor_.moveRing(s.segment, s.ring, dy * size, dx * kAnglePerPixel, 1);
      break;
    }
    case Mode::ChangeRing:
      editor_.changeRing(s.segment, s.ring, std::exp(kScalePerPixel * dy), dx * kAnglePerPixel, 1);
      break;
    case Mode::ChangeView: {
      vtkCamera* cam = layout_->camera(activeView_);
      if (cam->GetParallelProjection()) {
        Eigen::Vector3d focal, eye;
        cam->GetFocalPoint(focal.data());
        cam->GetPosition(eye.data());
        const Eigen::Vector3d shiftBy = -(right * dx + up * dy) * pixelSize(activeView_, focal);
        const Eigen::Vector3d f = focal + shiftBy, e = eye + shiftBy;
        cam->SetFocalPoint(f.data());
        cam->SetPosition(e.data());
      } else {
        cam->Azimuth(-dx * kOrbitPerPixel);
        cam->Elevation(-dy * kOrbitPerPixel);
        cam->OrthogonalizeViewUp();
      }
      afterCamera();
      break;
    }
    case Mode::MoveObject: {
      Eigen::Isometry3d root = body.root;
      if (shift) {
        root.pretranslate((right * dx + up * dy) * pixelSize(activeView_, pivot_));
      } else {
        const Eigen::Matrix3d turn =
            (Eigen::AngleAxisd(dx * kAnglePerPixel, Eigen::Vector3d::UnitZ()) *
             Eigen::AngleAxisd(-dy * kAnglePerPixel, right))
                .toRotationMatrix();
        Eigen::Isometry3d about = Eigen::Isometry3d::Identity();
        about.translate(pivot_).rotate(turn).translate(-pivot_);
        root = about * root;
      }
      editor_.setRoot(root);
      break;
    }
    case Mode::PostureIO:
    case Mode::ShapeIO:
      slot_ = SlotBar::slotAt(lastX_, window_->GetSize()[0]);
      break;
    case Mode::Pick:
    case Mode::Help:
      break;
  }
  afterEdit();
}

void Modeller::third(int sign) {
  const Selection& s = selection_;
  const double factor = std::pow(kScaleStep, sign);
  switch (mode_) {
    case Mode::MoveJoint:
      editor_.rotateJoint(s.segment, Eigen::Vector3d(0, 0, sign * kAngleStep));
      break;
    case Mode::DragPoint: {
      Eigen::Vector3d right, up, toward;
      viewBasis(activeView_, right, up, toward);
      const Eigen::Vector3d at = scene_->anchor(s);
      const Eigen::Vector3d world = toward * (sign * kDepthStepPixels * pixelSize(activeView_, at));
      const Eigen::Isometry3d w = editor_.body().worldTransforms()[s.segment];
      editor_.movePoint(s.segment, s.ring, s.point, w.linear().transpose() * world);
      break;
    }
    case Mode::ChangeSegment:
      editor_.changeSegment(s.segment, 1, 1, factor);
      break;
    case Mode::MoveRing:
      editor_.moveRing(s.segment, s.ring, 0, 0, factor);
      break;
    case Mode::ChangeRing:
      editor_.changeRing(s.segment, s.ring, 1, 0, factor);
      break;
    case Mode::ChangeView:
      zoom(activeView_, sign > 0 ? kZoomStep : 1 / kZoomStep);
      break;
    case Mode::MoveObject:
      for (View v : {View::Front, View::Side, View::Top, View::Global}) {
        zoom(v, sign > 0 ? kZoomStep : 1 / kZoomStep);
      }
      break;
    case Mode::PostureIO:
    case Mode::ShapeIO:
      if (sign > 0) {
        loadSlot();
      } else {
        saveSlot();
      }
      break;
    case Mode::Pick:
    case Mode::Help:
      break;
  }
  afterEdit();
}

bool Modeller::perform(int action) {
  using K = Selection::Kind;
  const Selection s = selection_;
  const bool ring = s.kind == K::Ring || s.kind == K::Point;
  switch (action) {
    case kInsertRing:
      if (!ring) {
        message_ = "insert ring: pick a ring or a control point first";
        return false;
      }
      busy([&] {
        if (editor_.insertRing(s.segment, s.ring)) {
          message_ = "inserted a ring after ring " + std::to_string(s.ring);
        } else {
          message_ = "insert ring refused: " + editor_.message();
        }
      });
      break;
    case kDeleteRing:
      if (!ring) {
        message_ = "delete ring: pick a ring or a control point first";
        return false;
      }
      busy([&] {
        if (editor_.deleteRing(s.segment, s.ring)) {
          message_ = "deleted ring " + std::to_string(s.ring);
          Selection seg;
          seg.kind = K::Segment;
          seg.segment = s.segment;
          select(seg, pickView_);
        } else {
          message_ = "delete ring refused: " + editor_.message();
        }
      });
      break;
    case kHideCurve:
      if (s.kind != K::Ring && s.kind != K::Point && s.kind != K::VerticalCurve) {
        message_ = "hide curve: pick a ring or a vertical curve first";
        return false;
      }
      scene_->hideCurve(s);
      message_ = "hid a curve (" + std::to_string(scene_->hiddenCurves()) +
                 " hidden; shift+b shows them again)";
      break;
    case kUnpick:
      unpick();
      break;
    default:
      return false;
  }
  afterEdit();
  return true;
}

void Modeller::select(const Selection& s, View view) {
  selection_ = s;
  pickView_ = view;
  const human::Body& body = editor_.body();
  std::vector<char> shown;
  if (!s.empty() && s.segment >= 0 && s.segment < body.size()) {
    // Thesis 5.2: only the picked segment, its parent and its descendants.
    shown.assign(body.size(), 0);
    for (int i = 0; i < body.size(); ++i) shown[i] = body.inSubtree(i, s.segment);
    if (body.segment(s.segment).parent >= 0) shown[body.segment(s.segment).parent] = 1;
  }
  scene_->setShownSegments(shown);
  scene_->setHighlight(s);
}

void Modeller::unpick() {
  selection_ = Selection();
  scene_->setShownSegments({});
  scene_->setHighlight(selection_);
}

void Modeller::afterEdit() {
  const human::Body& body = editor_.body();
  if (editor_.revision() != sceneRevision_) {
    const bool topology = editor_.topologyRevision() != sceneTopology_;
    if (!validSelection(body, selection_)) unpick();
    scene_->update(body, topology);
    sceneRevision_ = editor_.revision();
    sceneTopology_ = editor_.topologyRevision();
    if (!selection_.empty()) select(selection_, pickView_);
  }
  if (mode_ == Mode::MoveJoint && selection_.segment >= 0) {
    const Eigen::Isometry3d turning = body.worldTransforms()[selection_.segment];
    Eigen::Isometry3d fixed = turning;
    fixed.linear() =
        turning.linear() * jointRotation(body.segment(selection_.segment).pose).transpose();
    scene_->setJointAxes(true, fixed, turning,
                         std::max(0.08, 0.6 * body.segment(selection_.segment).length));
  }
}

template <class F>
void Modeller::busy(F&& work) {
  busy_ = true;
  updateCursor();
  render();
  work();
  busy_ = false;
  updateCursor();
}

// --- status, cursor ------------------------------------------------------------------------

void Modeller::updateStatus() {
  const human::Body& body = editor_.body();
  const Selection& s = selection_;
  std::ostringstream o;
  o << modeInfo(mode_).name;
  if (menu_->isOpen()) o << " (menu)";
  const std::string what = describe(body, s);
  if (!what.empty()) o << "   " << what;
  if (mode_ == Mode::PostureIO || mode_ == Mode::ShapeIO) {
    const bool readable = slot_ < static_cast<int>(slotReadable_.size()) && slotReadable_[slot_];
    o << "   slot " << slot_ << "  "
      << std::filesystem::path(human::slotPath(options_.slotDirectory,
                                               mode_ == Mode::PostureIO ? human::SlotKind::Posture
                                                                        : human::SlotKind::Shape,
                                               slot_))
             .filename()
             .string()
      << (readable ? "  (readable)" : "  (empty)");
  } else if (mode_ == Mode::ChangeView || mode_ == Mode::MoveObject) {
    vtkCamera* cam = layout_->camera(activeView_);
    o << "   " << viewLabel(activeView_);
    if (cam->GetParallelProjection()) {
      o << fmt("  height %.3f m", 2 * cam->GetParallelScale());
    } else {
      o << fmt("  eye distance %.2f m", cam->GetDistance());
    }
  } else if (s.segment >= 0 && s.segment < body.size()) {
    const human::Segment& seg = body.segment(s.segment);
    if (s.kind == Selection::Kind::Segment || s.kind == Selection::Kind::VerticalCurve ||
        mode_ == Mode::MoveJoint) {
      o << fmt("   rx %.1f", seg.pose.x() / kDeg) << fmt("  ry %.1f", seg.pose.y() / kDeg)
        << fmt("  rz %.1f deg", seg.pose.z() / kDeg)
        << fmt("  (joint angle %.1f)", 180 - std::abs(seg.pose.x()) / kDeg)
        << fmt("   length %.3f m", seg.length);
      if (seg.limits[0]) {
        o << fmt("   rx limits %.0f", seg.limits[0]->first / kDeg)
          << fmt("..%.0f", seg.limits[0]->second / kDeg);
      }
    } else if (s.ring >= 0 && s.ring < static_cast<int>(seg.rings.size())) {
      const human::Ring& r = seg.rings[s.ring];
      if (s.kind == Selection::Kind::Point && s.point < static_cast<int>(r.points.size())) {
        o << fmt("   x %.4f", r.points[s.point].x()) << fmt("  y %.4f m", r.points[s.point].y());
      }
      o << fmt("   tz %.4f m", r.tz) << fmt("  tilt %.1f", r.tilt / kDeg)
        << fmt("  twist %.1f deg", r.twist / kDeg) << fmt("  sx %.3f", r.sx)
        << fmt("  sy %.3f", r.sy);
    }
    if (seg.mirrorOf >= 0) o << "   (mirror of " << body.segment(seg.mirrorOf).name << ")";
  }
  if (editor_.mirrorPosture()) o << "   [mirror posture]";
  if (!message_.empty()) o << "   -- " << message_;
  info_ = o.str();
  layout_->setInfoText(info_);
  buttons_ = menu_->isOpen() ? "MENU   move to an item and hold the button to choose it   "
                               "release: back to PICK"
                             : buttonHelp(mode_);
  if (fromKey_ && mode_ != Mode::Pick) {
    buttons_ += "   (from the keyboard: no button needed; click or Return ends, Escape cancels)";
  }
  layout_->setHelpText(buttons_);
}

void Modeller::updateCursor() {
  using S = CursorGlyph::Shape;
  S shape = S::None;
  if (busy_) {
    shape = S::Hourglass;
  } else if (menu_->isOpen() || mode_ == Mode::Pick || mode_ == Mode::Help) {
    shape = S::None;
  } else if (mode_ == Mode::PostureIO || mode_ == Mode::ShapeIO) {
    const bool readable = slot_ < static_cast<int>(slotReadable_.size()) && slotReadable_[slot_];
    shape = readable ? S::R : S::X;
    const int* size = window_->GetSize();
    slots_->show(mode_ == Mode::PostureIO ? "POSTURE SLOTS" : "STANDARD SHAPE SLOTS", slotReadable_,
                 slot_, size[0], size[1]);
  } else {
    shape = S::Box;
  }
  glyph_->show(shape, lastX_, lastY_);
  if (live_) {
    // VTK has an arrow; the box, the hourglass, X and R are drawn glyphs (thesis 3.4.4).
    if (shape == S::None) {
      window_->ShowCursor();
      window_->SetCurrentCursor(VTK_CURSOR_ARROW);
    } else {
      window_->HideCursor();
    }
  }
}

void Modeller::warpPointerToSelection() {
  if (selection_.empty()) return;
  const Eigen::Vector2d p = toDisplay(pickView_, scene_->anchor(selection_));
  lastX_ = static_cast<int>(std::lround(p.x()));
  lastY_ = static_cast<int>(std::lround(p.y()));
  if (interactor_) interactor_->SetEventPosition(lastX_, lastY_);
  if (live_) warpPointer(window_, lastX_, lastY_);
}

void Modeller::render() {
  if (!renderEnabled_) return;
  const auto t = std::chrono::steady_clock::now();
  window_->Render();
  frameSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// --- commands ------------------------------------------------------------------------------

bool Modeller::execute(const std::string& command, int x, int y) {
  if (!isCommand(command)) return false;
  lastX_ = x;
  lastY_ = y;
  if (menu_->isOpen()) {
    menu_->close();
    stopDwell();
  }
  if (command.rfind("mode.", 0) == 0 && command != "mode.end" && command != "mode.cancel") {
    for (const ModeInfo& m : modeTable()) {
      if (command != m.command || m.mode == Mode::Pick) continue;
      if (mode_ == m.mode) {
        finishMode(true);  // the same key again ends the mode
      } else {
        enterMode(m.mode, true, x, y);
      }
      break;
    }
    updateStatus();
    updateCursor();
    return true;
  }
  if (command == "mode.end" || command == "mode.cancel") {
    if (mode_ != Mode::Pick) {
      finishMode(command == "mode.end");
    } else if (command == "mode.cancel") {
      unpick();
    }
  } else if (command == "edit.undo" || command == "edit.redo") {
    if (mode_ != Mode::Pick) finishMode(true);
    const bool done = command == "edit.undo" ? editor_.undo() : editor_.redo();
    message_ = done ? std::string(command == "edit.undo" ? "undone" : "redone")
                    : std::string(command == "edit.undo" ? "nothing to undo" : "nothing to redo");
    afterEdit();
  } else if (command == "edit.insert-ring") {
    perform(kInsertRing);
  } else if (command == "edit.delete-ring") {
    perform(kDeleteRing);
  } else if (command == "edit.mirror-posture") {
    editor_.setMirrorPosture(!editor_.mirrorPosture());
    message_ = editor_.mirrorPosture() ? "mirror posture on: the other side follows"
                                       : "mirror posture off";
  } else if (command == "view.surface") {
    scene_->setSurfaceVisible(!scene_->surfaceVisible());
  } else if (command == "view.grid") {
    scene_->setGridVisible(!scene_->gridVisible());
  } else if (command == "view.hide-curve") {
    perform(kHideCurve);
  } else if (command == "view.show-curves") {
    scene_->showAllCurves();
    message_ = "every curve shown";
  } else if (command == "view.reset") {
    fitViews();
  } else if (command.rfind("view.layout-", 0) == 0) {
    layout_->layout(std::stoi(command.substr(12)));
    fitViews();
  } else if (command == "file.save") {
    if (mode_ != Mode::Pick) finishMode(true);
    if (options_.modelPath.empty()) {
      message_ = "no file to save to";
    } else {
      busy([&] {
        try {
          const std::string& from =
              options_.sourcePath.empty() ? options_.modelPath : options_.sourcePath;
          human::saveBody(human::relocatedModel(editor_.body(), from, options_.modelPath),
                          options_.modelPath);
          savedRevision_ = editor_.revision();
          message_ = "saved " + options_.modelPath;
        } catch (const std::exception& e) {
          message_ = std::string("not saved: ") + e.what();
        }
      });
    }
  } else if (command == "app.quit") {
    if (unsavedChanges() && !quitAsked_) {
      quitAsked_ = true;
      message_ = "unsaved changes: ctrl+s saves them, quit again to leave without saving";
    } else {
      quit_ = true;
      if (interactor_) interactor_->TerminateApp();
    }
  }
  if (command != "app.quit") quitAsked_ = false;
  updateStatus();
  updateCursor();
  return true;
}

// --- slots ---------------------------------------------------------------------------------

void Modeller::refreshSlots() {
  const human::SlotKind kind =
      mode_ == Mode::ShapeIO ? human::SlotKind::Shape : human::SlotKind::Posture;
  slotReadable_.assign(SlotBar::kSlots, false);
  for (int k = 0; k < SlotBar::kSlots; ++k) {
    slotReadable_[k] = human::slotReadable(human::slotPath(options_.slotDirectory, kind, k));
  }
}

void Modeller::loadSlot() {
  const bool posture = mode_ == Mode::PostureIO;
  const std::string path = human::slotPath(
      options_.slotDirectory, posture ? human::SlotKind::Posture : human::SlotKind::Shape, slot_);
  if (!human::slotReadable(path)) {
    message_ = "slot " + std::to_string(slot_) + " is empty (X): nothing to load";
    return;
  }
  busy([&] {
    try {
      const std::string text = human::readSlotFile(path);
      bool ok;
      if (posture) {
        const human::PostureSlot p = human::parsePostureSlot(text, path);
        editor_.applyPosture(p.poses, p.root);
        ok = editor_.message().empty();
      } else {
        ok = editor_.applyRings(human::parseShapeSlot(text, path).rings);
      }
      message_ = ok ? "loaded " + std::filesystem::path(path).filename().string()
                    : "not loaded: " + editor_.message();
    } catch (const std::exception& e) {
      message_ = std::string("not loaded: ") + e.what();
    }
  });
}

void Modeller::saveSlot() {
  const bool posture = mode_ == Mode::PostureIO;
  if (!posture && selection_.segment < 0) {
    message_ = "SHAPE I/O: pick the joint's child segment first";
    return;
  }
  const std::string path = human::slotPath(
      options_.slotDirectory, posture ? human::SlotKind::Posture : human::SlotKind::Shape, slot_);
  busy([&] {
    try {
      if (!options_.slotDirectory.empty()) {
        std::filesystem::create_directories(options_.slotDirectory);
      }
      const std::string text =
          posture ? human::formatPostureSlot(human::postureOf(editor_.body()))
                  : human::formatShapeSlot(human::shapeOf(editor_.body(), selection_.segment));
      human::writeFileAtomically(path, text);
      message_ = "saved " + std::filesystem::path(path).filename().string();
    } catch (const std::exception& e) {
      message_ = std::string("not saved: ") + e.what();
    }
    refreshSlots();
  });
}

// --- HELP ----------------------------------------------------------------------------------

std::string Modeller::helpScreenText() const {
  std::ostringstream o;
  auto pad = [](std::string s, size_t n) {
    s.resize(std::max(s.size(), n), ' ');
    return s;
  };
  auto keysOf = [&](const char* command) {
    std::string keys;
    for (const std::string& k : keys_.keysFor(command)) keys += (keys.empty() ? "" : ",") + k;
    return keys;
  };
  o << "HUMAN EDIT (Chung 1987, ch. 3)   LEFT button on an object: a menu. Move to an item and "
       "hold "
       "the\nbutton to enter its mode; release: back to PICK. Motion changes two parameters, "
       "MIDDLE/RIGHT the third.\n\n";
  o << pad("MODE", 15) << pad("MENU ITEM (WHERE)  KEY", 34) << pad("UP/DOWN", 24)
    << pad("LEFT/RIGHT", 22) << "MIDDLE / RIGHT\n";
  for (const ModeInfo& m : modeTable()) {
    std::string enter = std::string(m.menu).empty()
                            ? std::string("(") + menuPlace(m.mode) + ")"
                            : std::string(m.menu) + " (" + menuPlace(m.mode) + ")";
    const std::string keys = m.mode == Mode::Pick ? "" : keysOf(m.command);
    o << pad(m.name, 15) << pad(pad(enter, 28) + " " + keys, 34) << pad(m.vertical, 24)
      << pad(m.horizontal, 22) << m.middle << " / " << m.right << "\n";
  }
  o << "\nKEYS   (a mode's key works on the picked object; motion then drives it without a "
       "button)\n";
  std::vector<std::string> rows;
  for (const CommandInfo& c : commandTable()) {
    if (std::string(c.name).rfind("mode.", 0) == 0 && std::string(c.name) != "mode.end" &&
        std::string(c.name) != "mode.cancel") {
      continue;  // in the table above
    }
    const std::string keys = keysOf(c.name);
    rows.push_back(pad(keys.empty() ? "-" : keys, 22) + c.description);
  }
  const size_t half = (rows.size() + 1) / 2;
  for (size_t i = 0; i < half; ++i) {
    o << pad(rows[i], 70);
    if (i + half < rows.size()) o << rows[i + half];
    o << "\n";
  }
  o << "\nCURSOR   arrow: PICK   box: attached to the object   hourglass: busy   X: empty slot   "
       "R: readable slot";
  return o.str();
}

}  // namespace human::widgets
