#include "mode_handlers.h"

#include <cmath>

#include "human/units.h"
#include "modeller.h"

namespace human::widgets {
namespace {

constexpr double kAnglePerPixel = radians(0.5);  // MOVE JOINT, tilt, twist, MOVE OBJECT
constexpr double kAngleStep = radians(5.0);      // the buttons' step for an angle
constexpr double kScalePerPixel = 0.003;         // factor exp(k * pixels) for sizes
constexpr double kScaleStep = 1.05;              // the buttons' step for a size
constexpr double kZoomStep = 1.1;
constexpr int kDepthStepPixels = 5;  // DRAG POINT's buttons

double zoomFactor(int sign) { return sign > 0 ? kZoomStep : 1 / kZoomStep; }

// Moves the picked control point by a world displacement.
// `free`: in 3-D, off the ring's plane, whose tilt is then fitted again (shift held).
void movePickedPoint(Modeller& m, const Eigen::Vector3d& world, bool free = false) {
  const Selection& s = m.selection();
  const Eigen::Isometry3d& w = m.scene().world()[s.segment];
  const Eigen::Vector3d d = w.linear().transpose() * world;
  human::Editor& e = m.editor();
  if (!free) {
    e.movePoint(s.segment, s.ring, s.point, d);
  } else if (!e.movePointFree(s.segment, s.ring, s.point, d)) {
    m.say("DRAG POINT in 3-D: " + e.message());
  }
}

}  // namespace

// --- entry ---------------------------------------------------------------------------------

void enterMoveObject(Modeller& m, int, int) {
  double b[6];
  m.scene().bounds(b);
  m.pivot() = Eigen::Vector3d((b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2);
}

void enterHelp(Modeller& m, int, int) { m.showHelp(); }

void enterSlots(Modeller& m, int x, int) { m.openSlots(x); }

// --- motion: two parameters ----------------------------------------------------------------

void dragChangeView(Modeller& m, int dx, int dy, bool) {
  m.navigation().drag(m.activeView(), dx, dy);
  m.afterCamera();
}

void dragMoveObject(Modeller& m, int dx, int dy, bool shift) {
  const ViewBasis b = m.navigation().basis(m.activeView());
  const Eigen::Vector3d& pivot = m.pivot();
  Eigen::Isometry3d root = m.editor().body().root;
  if (shift) {
    root.pretranslate((b.right * dx + b.up * dy) * m.navigation().pixelSize(m.activeView(), pivot));
  } else {
    const Eigen::Matrix3d turn = (Eigen::AngleAxisd(dx * kAnglePerPixel, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(-dy * kAnglePerPixel, b.right))
                                     .toRotationMatrix();
    Eigen::Isometry3d about = Eigen::Isometry3d::Identity();
    about.translate(pivot).rotate(turn).translate(-pivot);
    root = about * root;
  }
  m.editor().setRoot(root);
}

void dragMoveJoint(Modeller& m, int dx, int dy, bool) {
  m.editor().rotateJoint(m.selection().segment, Eigen::Vector3d(dy, dx, 0) * kAnglePerPixel);
}

void dragPoint(Modeller& m, int dx, int dy, bool shift) {
  const ViewBasis b = m.navigation().basis(m.activeView());
  const Eigen::Vector3d at = m.scene().anchor(m.selection());
  movePickedPoint(m, (b.right * dx + b.up * dy) * m.navigation().pixelSize(m.activeView(), at),
                  shift);
}

void dragChangeSegment(Modeller& m, int dx, int dy, bool) {
  m.editor().changeSegment(m.selection().segment, std::exp(kScalePerPixel * dy),
                           std::exp(kScalePerPixel * dx), 1);
}

void dragMoveRing(Modeller& m, int dx, int dy, bool) {
  const Selection& s = m.selection();
  const double size = m.navigation().pixelSize(m.activeView(), m.scene().anchor(s));
  m.editor().moveRing(s.segment, s.ring, dy * size, dx * kAnglePerPixel, 1);
  if (!m.editor().notice().empty()) m.say("MOVE RING: " + m.editor().notice());
}

void dragChangeRing(Modeller& m, int dx, int dy, bool) {
  const Selection& s = m.selection();
  m.editor().changeRing(s.segment, s.ring, std::exp(kScalePerPixel * dy), dx * kAnglePerPixel, 1);
}

void dragSlot(Modeller& m, int, int, bool) { m.chooseSlotAtPointer(); }

// --- the middle and right buttons: the third parameter -------------------------------------

void thirdZoom(Modeller& m, int sign) {
  if (const std::optional<View> v = m.viewAt(m.lastX(), m.lastY())) m.zoom(*v, zoomFactor(sign));
}

void thirdChangeView(Modeller& m, int sign) { m.zoom(m.activeView(), zoomFactor(sign)); }

void thirdMoveObject(Modeller& m, int sign) {
  for (View v : {View::Front, View::Side, View::Top, View::Global}) m.zoom(v, zoomFactor(sign));
}

void thirdMoveJoint(Modeller& m, int sign) {
  m.editor().rotateJoint(m.selection().segment, Eigen::Vector3d(0, 0, sign * kAngleStep));
}

void thirdDragPoint(Modeller& m, int sign) {
  const ViewBasis b = m.navigation().basis(m.activeView());
  const Eigen::Vector3d at = m.scene().anchor(m.selection());
  movePickedPoint(
      m, b.towardEye * (sign * kDepthStepPixels * m.navigation().pixelSize(m.activeView(), at)));
}

void thirdChangeSegment(Modeller& m, int sign) {
  m.editor().changeSegment(m.selection().segment, 1, 1, std::pow(kScaleStep, sign));
}

void thirdMoveRing(Modeller& m, int sign) {
  m.editor().moveRing(m.selection().segment, m.selection().ring, 0, 0, std::pow(kScaleStep, sign));
}

void thirdChangeRing(Modeller& m, int sign) {
  m.editor().changeRing(m.selection().segment, m.selection().ring, 1, 0,
                        std::pow(kScaleStep, sign));
}

void thirdSlot(Modeller& m, int sign) {
  if (sign > 0) {
    m.loadSlot();
  } else {
    m.saveSlot();
  }
}

}  // namespace human::widgets
