// The standards commands of thesis 6.2 driven by recorded sessions (logs/standards_*.log): the
// right shank picked, then keys or a drag; each test checks the knee's standards, the posture,
// the message line and, for some, the window against a baseline image.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "human/shapes.h"
#include "scenarios.h"
#include "standards_strip.h"

namespace {

namespace hw = human::widgets;
namespace ht = human::testing;
using hw::Button;
using hw::Mode;
using hw::View;
using Edit = human::Editor::StandardsEdit;

constexpr double kDeg = M_PI / 180;

class Standards : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    slots_ = ht::scratchDirectory(std::string(info->test_suite_name()) + "." + info->name());
    w_ = ht::openModeller(ht::defaultFigure(), ht::kWidth, ht::kHeight, slots_);
    shank_ = body().find("right_shank");
    thigh_ = body().find("right_thigh");
    knee_ = m().document().standardsJoint(shank_);
    ASSERT_GE(knee_, 0);
    before_ = knee().standards;
  }
  hw::Modeller& m() { return w_->modeller(); }
  const human::Body& body() { return m().editor().body(); }
  const human::JointShapes& knee() { return m().editor().jointShapes()[knee_]; }
  void play(const std::string& log) {
    ASSERT_TRUE(std::filesystem::exists(ht::logPath(log))) << ht::logPath(log);
    w_->play(ht::logPath(log), true);
  }
  double kneeDegrees() { return body().segment(shank_).pose.x() / kDeg; }
  static Eigen::VectorXd key(double degrees) {
    return Eigen::VectorXd::Constant(1, degrees * kDeg);
  }
  // The thigh's and shank's rings are `state` (in the standards' terms).
  void expectKneeState(const std::vector<double>& state, const char* what) {
    const std::vector<double> now = knee().stateOf(body());
    ASSERT_EQ(now.size(), state.size()) << what;
    double worst = 0;
    for (size_t i = 0; i < now.size(); ++i) worst = std::max(worst, std::abs(now[i] - state[i]));
    EXPECT_LT(worst, 1e-9) << what;
  }
  void undoAll() {
    while (m().editor().undo()) {
    }
  }

  std::string slots_;
  std::unique_ptr<hw::ModellerWindow> w_;
  int shank_ = -1, thigh_ = -1, knee_ = -1;
  std::vector<human::StandardShape> before_;
};

TEST_F(Standards, ADragOnTheThighBetweenStandardsAddsOneThere) {
  play("standards_drag_point");
  EXPECT_NEAR(kneeDegrees(), 60, 1e-9);
  EXPECT_EQ(m().message(), "right knee rx 60: new standard added (6 standards)");
  ASSERT_EQ(knee().standards.size(), 6u);
  const int k = knee().standardAt(key(60));
  ASSERT_GE(k, 0) << "a standard at rx 60";
  expectKneeState(knee().standards[k].state, "the new standard holds the rings as dragged");
  for (size_t i = 0; i < before_.size(); ++i) {
    EXPECT_EQ(knee().standards[i].state, before_[i].state) << "standard " << i << " untouched";
  }
  EXPECT_EQ(m().selection().segment, thigh_);
  EXPECT_TRUE(ht::matchesBaseline(*w_, "standards_drag_point"));
  m().editor().undo();
  EXPECT_EQ(knee().standards.size(), 5u) << "the drag is one undo step, the standard with it";
  EXPECT_NEAR(kneeDegrees(), 60, 1e-9);
}

TEST_F(Standards, XSendsADragIntoEveryStandard) {
  play("standards_every");
  EXPECT_EQ(m().editor().standardsEdit(), Edit::Every);
  EXPECT_EQ(m().message(), "right knee: every standard edited (5 standards)");
  ASSERT_EQ(knee().standards.size(), 5u) << "no standard added";
  for (size_t i = 0; i < before_.size(); ++i) {
    EXPECT_NE(knee().standards[i].state, before_[i].state) << "standard " << i << " edited";
    EXPECT_EQ(knee().standards[i].key, before_[i].key);
  }
  expectKneeState(knee().standards[0].state, "straight: the knee is at the first standard");
  m().editor().undo();
  for (size_t i = 0; i < before_.size(); ++i) {
    EXPECT_EQ(knee().standards[i].state, before_[i].state)
        << "undo takes standard " << i << " back";
  }
  // x again: back to this posture's standard.
  ht::EventScript e(w_->parts().interactor);
  e.key("x");
  EXPECT_EQ(m().editor().standardsEdit(), Edit::Here);
  EXPECT_EQ(m().message(),
            "edits of shaped segments go into this posture's standard (or a new one)");
}

TEST_F(Standards, AAddsAStandardAtTheKneesPosture) {
  const std::vector<double> at60 = [&] {
    human::JointShapes js = knee();
    return js.shape(key(60));
  }();
  play("standards_add");
  EXPECT_NEAR(kneeDegrees(), 60, 1e-9);
  EXPECT_EQ(m().message(), "right knee rx 60: new standard added (6 standards)");
  ASSERT_EQ(knee().standards.size(), 6u);
  const int k = knee().standardAt(key(60));
  ASSERT_GE(k, 0);
  ASSERT_EQ(knee().standards[k].state.size(), at60.size());
  for (size_t i = 0; i < at60.size(); ++i) {
    EXPECT_NEAR(knee().standards[k].state[i], at60[i], 1e-12) << "SHAPE's rings at rx 60, " << i;
  }
  EXPECT_EQ(knee().method, human::Interpolator::Multilinear) << "one parameter: still a grid";
  EXPECT_TRUE(m().unsavedChanges());
  m().editor().undo();
  EXPECT_EQ(knee().standards.size(), 5u);
}

TEST_F(Standards, ShiftADeletesTheStandardAtThePosture) {
  play("standards_delete");
  EXPECT_NEAR(kneeDegrees(), 40, 1e-9);
  EXPECT_EQ(m().message(), "right knee: standard 2 deleted (4 standards left)");
  ASSERT_EQ(knee().standards.size(), 4u);
  EXPECT_LT(knee().standardAt(key(40)), 0);
  for (double d : {0.0, 80.0, 120.0, 160.0}) EXPECT_GE(knee().standardAt(key(d)), 0) << d;
  // The rings at rx 40 are now interpolated between rx 0 and rx 80.
  human::JointShapes js = knee();
  expectKneeState(js.shape(key(40)), "SHAPE without the deleted standard");
  ht::EventScript e(w_->parts().interactor);
  e.key("A", false, true);
  EXPECT_EQ(m().message(), "no standard at this posture (rx 40): [ and ] go to one");
  EXPECT_EQ(knee().standards.size(), 4u);
  m().editor().undo();
  EXPECT_EQ(knee().standards.size(), 5u);
  expectKneeState(before_[1].state, "undo: the standard at rx 40 again");
}

TEST_F(Standards, BracketRightPosesTheKneeAtTheNextStandard) {
  play("standards_next");
  EXPECT_NEAR(kneeDegrees(), 80, 1e-9);
  EXPECT_EQ(m().message(), "right knee: standard 3 of 5, rx 80");
  expectKneeState(before_[2].state, "the knee's rings are the standard's");
  EXPECT_NE(m().infoText().find("rx 80.0"), std::string::npos) << m().infoText();
  EXPECT_TRUE(ht::matchesBaseline(*w_, "standards_next"));
  EXPECT_EQ(m().editor().undoSteps(), 2) << "each ] is one undo step";
  m().editor().undo();
  EXPECT_NEAR(kneeDegrees(), 40, 1e-9);
}

TEST_F(Standards, BracketLeftPosesTheKneeAtThePreviousStandard) {
  play("standards_previous");
  EXPECT_NEAR(kneeDegrees(), 40, 1e-9);
  EXPECT_EQ(m().message(), "right knee: standard 2 of 5, rx 40");
  expectKneeState(before_[1].state, "the knee's rings are the standard's");
  ht::EventScript e(w_->parts().interactor);
  e.key("bracketleft");
  EXPECT_NEAR(kneeDegrees(), 0, 1e-9);
  e.key("bracketleft");
  EXPECT_EQ(m().message(), "no standard before this posture");
  EXPECT_NEAR(kneeDegrees(), 0, 1e-9);
}

TEST_F(Standards, NSwitchesShapeOffAndTheRingsStayAsTheyAre) {
  play("standards_shape_off");
  EXPECT_EQ(m().message(), "right knee: SHAPE off (no interpolation)");
  EXPECT_FALSE(knee().enabled);
  human::JointShapes js = knee();
  const std::vector<double> at60 = js.shape(key(60));
  expectKneeState(at60, "switching SHAPE off leaves the rings");
  // Bent on to rx 120 with SHAPE off, the rings are still those of rx 60.
  ht::EventScript e(w_->parts().interactor);
  e.key("j");
  e.glide(e.x(), e.y() + 120, 12);
  e.key("Return");
  EXPECT_NEAR(kneeDegrees(), 120, 1e-9);
  expectKneeState(at60, "no interpolation as the knee bends");
  EXPECT_NE(js.shape(key(120)), at60);
  EXPECT_TRUE(ht::matchesBaseline(*w_, "standards_shape_off"));
  e.key("n");
  EXPECT_EQ(m().message(), "right knee: SHAPE on");
  EXPECT_TRUE(knee().enabled);
  expectKneeState(js.shape(key(120)), "SHAPE on again: the rings of rx 120");
}

TEST_F(Standards, ShiftNChoosesTheNextInterpolator) {
  play("standards_interpolator");
  EXPECT_EQ(knee().method, human::Interpolator::InverseSquare);
  EXPECT_EQ(m().message(), "right knee: SHAPE is inverse-square");
  ht::EventScript e(w_->parts().interactor);
  e.key("N", false, true);
  EXPECT_EQ(knee().method, human::Interpolator::Cubic);
  e.key("N", false, true);
  EXPECT_EQ(knee().method, human::Interpolator::RadialBasis);
  e.key("N", false, true);
  EXPECT_EQ(knee().method, human::Interpolator::Multilinear) << "round to the first again";
  m().editor().undo();
  EXPECT_EQ(knee().method, human::Interpolator::RadialBasis);
}

// --- the standards strip (thesis figure 6-5) ------------------------------------------------

TEST_F(Standards, TheStripShowsTheKneesStandardsAndAClickPosesTheKneeAtOne) {
  EXPECT_FALSE(m().standardsStrip().visible()) << "nothing picked: no strip";
  play("standards_strip");
  const hw::StandardsStrip& strip = m().standardsStrip();
  ASSERT_TRUE(strip.visible());
  EXPECT_EQ(strip.title(), "right knee");
  ASSERT_EQ(strip.size(), 5);
  const char* captions[] = {"rx 0", "rx 40", "rx 80", "rx 120", "rx 160"};
  for (int c = 0; c < 5; ++c) {
    EXPECT_EQ(strip.caption(c), captions[c]);
    EXPECT_EQ(strip.standardOf(c), c) << "the file's standards are in key order";
  }
  EXPECT_NEAR(kneeDegrees(), 120, 1e-9);
  EXPECT_EQ(m().message(), "right knee: standard 4 of 5, rx 120");
  expectKneeState(before_[3].state, "the knee's rings are the standard's");
  EXPECT_EQ(strip.current(), 3) << "the standard at the posture is framed";
  EXPECT_EQ(m().editor().undoSteps(), 1);
  EXPECT_FALSE(m().menu().isOpen()) << "a click on the strip opens no menu";
  EXPECT_TRUE(ht::matchesBaseline(*w_, "standards_strip"));

  // Posing and bending the knee frames another standard (or none) without drawing again.
  const int builds = strip.builds();
  ht::EventScript e(w_->parts().interactor);
  e.key("bracketleft");
  EXPECT_EQ(strip.current(), 2);
  e.key("j");
  e.glide(e.x(), e.y() + 10, 10);  // rx 85
  e.key("Return");
  EXPECT_EQ(strip.current(), -1) << "between standards nothing is framed";
  EXPECT_EQ(strip.builds(), builds) << "no drawing on posture changes";
  // A new standard is drawn in its place among the keys, framed.
  e.key("a");
  EXPECT_EQ(strip.builds(), builds + 1);
  ASSERT_EQ(strip.size(), 6);
  EXPECT_EQ(strip.caption(3), "rx 85");
  EXPECT_EQ(strip.standardOf(3), 5);
  EXPECT_EQ(strip.current(), 5);
  e.key("n");
  EXPECT_EQ(strip.title(), "right knee: SHAPE off");
  // The slots of SHAPE I/O take the strip's place; unpicking hides it.
  e.key("k");
  EXPECT_EQ(m().mode(), Mode::ShapeIO);
  EXPECT_FALSE(strip.visible());
  e.key("Escape");
  EXPECT_EQ(m().mode(), Mode::Pick);
  EXPECT_TRUE(strip.visible());
  e.key("Escape");
  EXPECT_TRUE(m().selection().empty());
  EXPECT_FALSE(strip.visible());
  EXPECT_EQ(strip.standardAt(e.x(), e.y()), -1);
}

TEST_F(Standards, TheStripShowsTheElbowsStandardsForTheUpperArm) {
  ht::Places at(m());
  ht::EventScript e(w_->parts().interactor);
  const Eigen::Vector2i p = at.findSegment(View::Front, "right_upper_arm");
  e.move(p.x(), p.y());
  e.click(Button::Left);
  const hw::StandardsStrip& strip = m().standardsStrip();
  ASSERT_TRUE(strip.visible());
  EXPECT_EQ(strip.title(), "right elbow");
  ASSERT_EQ(strip.size(), 5);
  EXPECT_EQ(strip.caption(0), "rx -150") << "in key order";
  EXPECT_EQ(strip.caption(4), "rx 0");
  EXPECT_EQ(strip.current(), strip.standardOf(4));
  int box[4];
  strip.cellBox(1, box);
  EXPECT_GT(box[0], ht::kWidth / 2) << "beside the model, at the window's right";
  e.move((box[0] + box[2]) / 2, (box[1] + box[3]) / 2);
  e.click(Button::Left);
  EXPECT_NEAR(body().segment(body().find("right_forearm")).pose.x() / kDeg, -120, 1e-9);
  EXPECT_EQ(strip.current(), strip.standardOf(1));
}

TEST_F(Standards, TheStripShowsTheLeftKneeForTheLeftThigh) {
  // The left knee reads the right knee's file as its mirror image.
  ht::Places at(m());
  ht::EventScript e(w_->parts().interactor);
  const Eigen::Vector2i p = at.findSegment(View::Front, "left_thigh");
  e.move(p.x(), p.y());
  e.click(Button::Left);
  const hw::StandardsStrip& strip = m().standardsStrip();
  ASSERT_TRUE(strip.visible());
  EXPECT_EQ(strip.title(), "left knee");
  ASSERT_EQ(strip.size(), 5);
  EXPECT_EQ(strip.caption(2), "rx 80");
  int box[4];
  strip.cellBox(2, box);
  e.move((box[0] + box[2]) / 2, (box[1] + box[3]) / 2);
  e.click(Button::Left);
  EXPECT_NEAR(body().segment(body().find("left_shank")).pose.x() / kDeg, 80, 1e-9);
  EXPECT_NEAR(kneeDegrees(), 0, 1e-9) << "the right knee stays";
}

TEST_F(Standards, TheMenuOfAShapedSegmentSendsItsEditsIntoEveryStandardOrThisOne) {
  ht::Places at(m());
  ht::EventScript e(w_->parts().interactor);
  auto choose = [&](const Eigen::Vector2i& p, int item, const std::string& label) {
    e.move(p.x(), p.y());
    e.press(Button::Left);
    ASSERT_TRUE(m().menu().isOpen());
    ASSERT_GT(m().menu().size(), item);
    EXPECT_EQ(m().menu().item(item).label, label);
    const Eigen::Vector2i q = at.menuItem(item);
    e.glide(q.x(), q.y(), 4);
    e.release(Button::Left);
    EXPECT_FALSE(m().menu().isOpen());
  };
  choose(at.findSegment(View::Side, "right_shank"), 2, "edit every standard");
  EXPECT_EQ(m().editor().standardsEdit(), Edit::Every);
  EXPECT_EQ(m().message(), "edits of shaped segments go into every standard of the joint");
  const int j = at.frontPoint(View::Front, "right_thigh", 3);
  choose(at.findPoint(View::Front, "right_thigh", 3, j), 6, "edit this standard");
  EXPECT_EQ(m().editor().standardsEdit(), Edit::Here);
  EXPECT_EQ(m().mode(), Mode::Pick) << "an action, not a mode";
  EXPECT_EQ(m().editor().undoSteps(), 0);
  // A segment without standards has no such item.
  e.key("Escape");  // unpicked: the whole figure is drawn again
  const Eigen::Vector2i head = at.findSegment(View::Front, "head");
  e.move(head.x(), head.y());
  e.press(Button::Left);
  ASSERT_TRUE(m().menu().isOpen());
  EXPECT_EQ(m().menu().size(), 2);
  e.release(Button::Left);
}

TEST_F(Standards, CommandsWithoutAShapedSegmentSayWhatTheyNeed) {
  ht::EventScript e(w_->parts().interactor);
  e.key("a");
  EXPECT_EQ(m().message(), "standards: pick a segment at a joint with standard shapes first");
  EXPECT_EQ(knee().standards.size(), 5u);
  EXPECT_EQ(m().editor().undoSteps(), 0);
}

}  // namespace
