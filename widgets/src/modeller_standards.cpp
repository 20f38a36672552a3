// The standards commands (thesis 6.2): add, delete, go to the previous or next standard, SHAPE
// off and on, the interpolator, and where an edit of a shaped segment goes.
#include <algorithm>

#include "modeller.h"

namespace human::widgets {

void Modeller::noteStandards() {
  if (editor().standardsRevision() == standardsSeen_) return;
  standardsSeen_ = editor().standardsRevision();
  // What the edit met (a ring stopped at its neighbour) says more than where it went.
  if (!editor().standardsNote().empty() && editor().notice().empty()) {
    message_ = editor().standardsNote();
  }
}

void Modeller::updateStandardsStrip() {
  const int j = doc_.standardsJoint(selection_.segment);
  if (j < 0 || modeInfo(mode_).cursor == ModeCursor::Slot || help_->visible()) {
    strip_->hide();
    return;
  }
  const human::JointShapes& js = editor().jointShapes()[j];
  const int* size = window_->GetSize();
  strip_->show(editor().body(), js, j, editor().standardsRevision(),
               js.standardAt(js.orientationOf(editor().body())), size[0], size[1]);
}

void Modeller::poseAtStandard(int k) {
  const int j = doc_.standardsJoint(selection_.segment);
  if (j < 0) return;
  bool ok = false;
  busy([&] { ok = editor().poseAtStandard(j, k); });
  if (ok) {
    standardsSeen_ = editor().standardsRevision();
    message_ = editor().standardsNote();
  } else {
    message_ = "refused: " + editor().message();
  }
  afterEdit();
  updateStatus();
}

void Modeller::standards(StandardsAction action) {
  using A = StandardsAction;
  human::Editor& e = editor();
  if (action == A::EditWhere) {
    const bool every = e.standardsEdit() == human::Editor::StandardsEdit::Here;
    e.setStandardsEdit(every ? human::Editor::StandardsEdit::Every
                             : human::Editor::StandardsEdit::Here);
    message_ = every ? "edits of shaped segments go into every standard of the joint"
                     : "edits of shaped segments go into this posture's standard (or a new one)";
    return;
  }
  if (mode_ != Mode::Pick) finishMode(true);
  const int j = doc_.standardsJoint(selection_.segment);
  if (j < 0) {
    message_ = "standards: pick a segment at a joint with standard shapes first";
    return;
  }
  const human::JointShapes& js = e.jointShapes()[j];
  const Eigen::VectorXd key = js.orientationOf(e.body());
  // The standards in the order of their keys, and where the joint is among them.
  std::vector<int> order(js.standards.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  auto keyOf = [&](int k) {
    return std::vector<double>(js.standards[k].key.data(), js.standards[k].key.data() + key.size());
  };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return keyOf(a) < keyOf(b); });
  const std::vector<double> here(key.data(), key.data() + key.size());
  bool ok = false;
  busy([&] {
    switch (action) {
      case A::Add:
        ok = e.addStandardHere(j);
        break;
      case A::Delete: {
        const int k = js.standardAt(key);
        if (k < 0) {
          message_ =
              "no standard at this posture (" + human::keyText(js, key) + "): [ and ] go to one";
          return;
        }
        ok = e.deleteStandard(j, k);
        break;
      }
      case A::Previous:
      case A::Next: {
        int to = -1;
        if (action == A::Next) {
          for (int k : order) {
            if (keyOf(k) > here) {
              to = k;
              break;
            }
          }
        } else {
          for (auto it = order.rbegin(); it != order.rend(); ++it) {
            if (keyOf(*it) < here) {
              to = *it;
              break;
            }
          }
        }
        if (to < 0) {
          message_ = action == A::Next ? "no standard after this posture"
                                       : "no standard before this posture";
          return;
        }
        ok = e.poseAtStandard(j, to);
        break;
      }
      case A::ShapeOnOff:
        ok = e.setInterpolationEnabled(j, !js.enabled);
        break;
      case A::Interpolator: {
        // The next interpolator that can take these standards.
        const int now = static_cast<int>(js.method);
        for (int step = 1; step <= 4 && !ok; ++step) {
          ok = e.setInterpolator(j, static_cast<human::Interpolator>((now + step) % 4));
        }
        break;
      }
      case A::EditWhere:
        break;
    }
    if (ok) {
      standardsSeen_ = e.standardsRevision();
      message_ = e.standardsNote();
    } else if (message_.empty() || !e.message().empty()) {
      message_ = "refused: " + e.message();
    }
  });
  afterEdit();
}

void Modeller::stepReferenceOpacity() {
  if (!reference_) {
    message_ = "no reference photographs (human edit --reference-front IMG --reference-side IMG)";
    return;
  }
  const double a = reference_->nextOpacity();
  message_ = a > 0 ? "reference photographs at " + std::to_string(static_cast<int>(a * 100 + 0.5)) +
                         " % opacity"
                   : "reference photographs hidden";
  render();
}

}  // namespace human::widgets
