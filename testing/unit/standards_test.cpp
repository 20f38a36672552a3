// Edits of segments that standard shapes shape are never lost (thesis 6.2): they go into the
// standards, survive posture changes, undo, save and load, and a save never writes files that
// do not load.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include "human/document.h"
#include "human/io.h"
#include "human/model_load.h"
#include "human/model_save.h"
#include "human/read_file.h"

namespace {

using Eigen::Vector3d;
constexpr double kDeg = M_PI / 180;

std::string scratch(const std::string& name) {
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("human_standards_test_" + name)).string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The default figure's files copied into a scratch folder and opened as `human edit` does.
struct Opened {
  std::string dir, model;
  std::unique_ptr<human::Document> doc;
};

Opened open(const std::string& name) {
  Opened o;
  o.dir = scratch(name);
  for (const char* f : {"default.json", "right_knee.shapes.json", "right_elbow.shapes.json"}) {
    std::filesystem::copy_file(std::string(HUMAN_DATA_DIR) + "/" + f, o.dir + "/" + f);
  }
  o.model = o.dir + "/default.json";
  human::LoadedModel m = human::loadModelWithShapes(o.model);
  o.doc = std::make_unique<human::Document>(m.body, o.model, o.model, m.shapes);
  return o;
}

std::string slurp(const std::string& path) { return human::readFile(path, 1u << 24, "a file"); }

// A point of a ring in its segment's frame: where the user sees it relative to the segment.
Vector3d pointOf(const human::Body& b, int segment, int ring, int point) {
  const human::Ring& g = b.segment(segment).rings.at(ring);
  const Eigen::Vector2d& p = g.points.at(point);
  return g.transform() * Vector3d(p.x(), p.y(), 0);
}

int joint(const human::Document& d, const std::string& child) {
  for (size_t j = 0; j < d.jointShapes().size(); ++j) {
    if (d.jointShapes()[j].child == child) return static_cast<int>(j);
  }
  return -1;
}

}  // namespace

TEST(Standards, AnEditBetweenStandardsAddsOneAndComesBackAfterThePostureChanges) {
  Opened o = open("between");
  human::Editor& e = o.doc->editor();
  const int thigh = e.body().find("right_thigh"), shank = e.body().find("right_shank");
  e.setPose(shank, Vector3d(87 * kDeg, 0, 0));
  ASSERT_TRUE(e.movePoint(thigh, 4, 3, Vector3d(0.012, -0.006, 0)));
  EXPECT_EQ(e.standardsNote(), "right knee rx 87: new standard added (6 standards)");
  const Vector3d put = pointOf(e.body(), thigh, 4, 3);
  e.setPose(shank, Vector3d(30 * kDeg, 0, 0));
  EXPECT_GT((pointOf(e.body(), thigh, 4, 3) - put).norm(), 1e-4) << "another posture's shape";
  e.setPose(shank, Vector3d(87 * kDeg, 0, 0));
  EXPECT_LT((pointOf(e.body(), thigh, 4, 3) - put).norm(), 1e-12);
  // The left knee reads the same file: bent the same way it shows the edit, mirrored.
  const int lthigh = e.body().find("left_thigh"), lshank = e.body().find("left_shank");
  e.setPose(lshank, Vector3d(87 * kDeg, 0, 0));
  const Vector3d left = pointOf(e.body(), lthigh, 4,
                                (e.body().segment(lthigh).rings[4].points.size() - 3) %
                                    e.body().segment(lthigh).rings[4].points.size());
  EXPECT_LT((left - Vector3d(-put.x(), put.y(), put.z())).norm(), 1e-12);
}

TEST(Standards, AnEditAtAStandardsKeyEditsThatStandard) {
  Opened o = open("at_key");
  human::Editor& e = o.doc->editor();
  const int j = joint(*o.doc, "right_shank");
  const int shank = e.body().find("right_shank");
  ASSERT_TRUE(e.poseAtStandard(j, 2));
  EXPECT_EQ(e.standardsNote(), "right knee: standard 3 of 5, rx 80");
  const std::vector<human::StandardShape> before = e.jointShapes()[j].standards;
  ASSERT_TRUE(e.changeRing(shank, 1, 1.1, 0, 1));
  EXPECT_EQ(e.standardsNote(), "right knee rx 80: standard 3 of 5 edited");
  ASSERT_EQ(e.jointShapes()[j].standards.size(), 5u);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(e.jointShapes()[j].standards[k].state == before[k].state, k != 2) << k;
  }
}

TEST(Standards, ADragThatAddsAStandardSaysSoToItsEnd) {
  // The drag's first motion adds the standard and the later ones edit it; the note is about
  // the whole drag. A later drag at the same key edits the standard.
  Opened o = open("drag_adds");
  human::Editor& e = o.doc->editor();
  const int j = joint(*o.doc, "right_shank");
  const int thigh = e.body().find("right_thigh"), shank = e.body().find("right_shank");
  e.setPose(shank, Vector3d(60 * kDeg, 0, 0));
  e.begin("drag point");
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(e.movePoint(thigh, 3, 0, Vector3d(0.002, 0, 0)));
  ASSERT_TRUE(e.end());
  EXPECT_EQ(e.standardsNote(), "right knee rx 60: new standard added (6 standards)");
  EXPECT_EQ(e.jointShapes()[j].standards.size(), 6u);
  e.begin("drag point");
  ASSERT_TRUE(e.movePoint(thigh, 3, 0, Vector3d(0.002, 0, 0)));
  ASSERT_TRUE(e.end());
  EXPECT_EQ(e.standardsNote(), "right knee rx 60: standard 6 of 6 edited");
}

TEST(Standards, EveryStandardTakesTheEditWhenAsked) {
  Opened o = open("every");
  human::Editor& e = o.doc->editor();
  const int j = joint(*o.doc, "right_shank");
  const int thigh = e.body().find("right_thigh"), shank = e.body().find("right_shank");
  e.setPose(shank, Vector3d(45 * kDeg, 0, 0));
  const double atRest = e.jointShapes()[j].standards[0].state[5 * 0 + 3];  // thigh ring 0 sx
  e.setStandardsEdit(human::Editor::StandardsEdit::Every);
  ASSERT_TRUE(e.changeSegment(thigh, 1, 1.2, 1));
  EXPECT_EQ(e.standardsNote(), "right knee: every standard edited (5 standards)");
  EXPECT_EQ(e.jointShapes()[j].standards.size(), 5u) << "none added";
  EXPECT_NEAR(e.jointShapes()[j].standards[0].state[3], 1.2 * atRest, 1e-12);
  const Vector3d at45 = pointOf(e.body(), thigh, 2, 1);
  e.setPose(shank, Vector3d(10 * kDeg, 0, 0));
  e.setPose(shank, Vector3d(45 * kDeg, 0, 0));
  EXPECT_LT((pointOf(e.body(), thigh, 2, 1) - at45).norm(), 1e-12);
  // A point moved with Every moves by the same step in every standard.
  const Vector3d before = pointOf(e.body(), thigh, 3, 0);
  ASSERT_TRUE(e.movePoint(thigh, 3, 0, Vector3d(0.01, 0, 0)));
  EXPECT_NEAR((pointOf(e.body(), thigh, 3, 0) - before).norm(), 0.01, 1e-3);
  e.setPose(shank, Vector3d(100 * kDeg, 0, 0));
  e.setPose(shank, Vector3d(45 * kDeg, 0, 0));
  EXPECT_NEAR((pointOf(e.body(), thigh, 3, 0) - before).norm(), 0.01, 1e-3);
}

TEST(Standards, UndoAndRedoTakeTheStandardsWithTheRings) {
  Opened o = open("undo");
  human::Editor& e = o.doc->editor();
  const int j = joint(*o.doc, "right_shank");
  const int thigh = e.body().find("right_thigh"), shank = e.body().find("right_shank");
  e.setPose(shank, Vector3d(60 * kDeg, 0, 0));
  const human::Body posed = e.body();
  const size_t n = e.jointShapes()[j].standards.size();
  ASSERT_TRUE(e.moveRing(thigh, 2, 0.01, 0.05, 1.1));
  const human::Body edited = e.body();
  EXPECT_EQ(e.jointShapes()[j].standards.size(), n + 1);
  ASSERT_TRUE(e.undo());
  EXPECT_EQ(e.jointShapes()[j].standards.size(), n);
  EXPECT_EQ(e.jointShapes()[joint(*o.doc, "left_shank")].standards.size(), n) << "both sides";
  for (int i = 0; i < posed.size(); ++i) {
    EXPECT_TRUE(human::Editor::sameSegment(e.body().segment(i), posed.segment(i)));
  }
  ASSERT_TRUE(e.redo());
  EXPECT_EQ(e.jointShapes()[j].standards.size(), n + 1);
  for (int i = 0; i < edited.size(); ++i) {
    EXPECT_TRUE(human::Editor::sameSegment(e.body().segment(i), edited.segment(i)));
  }
  // Undone back to the file, nothing is unsaved.
  ASSERT_TRUE(e.undo());
  ASSERT_TRUE(e.undo());
  EXPECT_FALSE(o.doc->unsavedChanges());
}

TEST(Standards, TheCommandsAddReplaceDeleteAndSwitchShapeOff) {
  Opened o = open("commands");
  human::Editor& e = o.doc->editor();
  const int j = joint(*o.doc, "right_shank");
  const int shank = e.body().find("right_shank");
  e.setPose(shank, Vector3d(100 * kDeg, 0, 0));
  ASSERT_TRUE(e.addStandardHere(j));
  EXPECT_EQ(e.standardsNote(), "right knee rx 100: new standard added (6 standards)");
  ASSERT_TRUE(e.addStandardHere(j));
  EXPECT_EQ(e.standardsNote(), "right knee rx 100: standard 6 of 6 replaced");
  ASSERT_TRUE(e.deleteStandard(j, 5));
  EXPECT_EQ(e.jointShapes()[j].standards.size(), 5u);
  EXPECT_EQ(e.standardsNote(), "right knee: standard 6 deleted (5 standards left)");
  // A two-parameter grid would lose a node; a 1-D grid stays a grid.
  EXPECT_EQ(e.jointShapes()[j].method, human::Interpolator::Multilinear);
  ASSERT_TRUE(e.setInterpolator(j, human::Interpolator::Cubic));
  EXPECT_EQ(e.jointShapes()[joint(*o.doc, "left_shank")].method, human::Interpolator::Cubic);
  // SHAPE off: posture changes keep the rings as they are.
  ASSERT_TRUE(e.setInterpolationEnabled(j, false));
  const human::Segment before = e.body().segment(shank);
  e.setPose(shank, Vector3d(20 * kDeg, 0, 0));
  EXPECT_EQ(e.body().segment(shank).rings[0].sx, before.rings[0].sx);
  EXPECT_TRUE(e.body().segment(shank).rings[2].points == before.rings[2].points);
  ASSERT_TRUE(e.setInterpolationEnabled(j, true));
  EXPECT_FALSE(e.body().segment(shank).rings[2].points == before.rings[2].points);
  EXPECT_FALSE(e.deleteStandard(j, 9));
  while (e.jointShapes()[j].standards.size() > 1) ASSERT_TRUE(e.deleteStandard(j, 0));
  EXPECT_FALSE(e.deleteStandard(j, 0));
  EXPECT_NE(e.message().find("last standard"), std::string::npos) << e.message();
}

TEST(Standards, RingsInsertedAndDeletedOnEverySegmentSaveAndLoad) {
  for (const bool insert : {true, false}) {
    Opened o = open(insert ? "insert_all" : "delete_all");
    human::Editor& e = o.doc->editor();
    e.setPose(e.body().find("right_shank"), Vector3d(70 * kDeg, 0, 0));
    e.setPose(e.body().find("left_forearm"), Vector3d(-50 * kDeg, 0, 0));
    for (int s = 0; s < e.body().size(); ++s) {
      const std::string name = e.body().segment(s).name;
      const bool done = insert ? e.insertRing(s, 1) : e.deleteRing(s, 1);
      // A chain of four rings keeps them (the Editor says so); every other edit must save.
      if (!done) {
        EXPECT_NE(e.message().find("at least 4 rings"), std::string::npos) << name;
        continue;
      }
      ASSERT_NO_THROW(o.doc->save()) << name;
      human::LoadedModel back;
      ASSERT_NO_THROW(back = human::loadModelWithShapes(o.model)) << name;
      EXPECT_EQ(back.body.segment(s).rings.size(), e.body().segment(s).rings.size()) << name;
    }
  }
}

// Thousands of random edits at random postures on random segments; then save, load and pose
// the loaded model at each edit's posture: every edited point is where the user put it.
TEST(Standards, EveryEditedPointIsWhereItWasPutAfterSaveAndLoad) {
  Opened o = open("property");
  human::Editor& e = o.doc->editor();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = e.body().size();
  // Per posture (as the postures of every segment), the last position of each point of each
  // edited segment, ring by ring.
  using Points = std::vector<std::vector<Vector3d>>;
  std::vector<std::vector<Vector3d>> postures;
  std::vector<std::map<int, Points>> expected;
  auto record = [&](int segment) {
    std::vector<Vector3d> pose;
    for (const human::Segment& s : e.body().segments()) pose.push_back(s.pose);
    size_t at = postures.size();
    for (size_t k = 0; k < postures.size(); ++k) {
      if (postures[k] == pose) at = k;
    }
    if (at == postures.size()) {
      postures.push_back(pose);
      expected.emplace_back();
    }
    // A segment that standards shape looks the same at every posture with the same keys of
    // its joints; an unshaped one at every posture.
    std::vector<int> children;
    for (int j : e.jointsShaping(segment)) {
      children.push_back(e.body().find(e.jointShapes()[j].child));
    }
    for (size_t k = 0; k < postures.size(); ++k) {
      bool same = true;
      for (int c : children) same = same && postures[k][c].x() == pose[c].x();
      if (!same) continue;
      const human::Segment& s = e.body().segment(segment);
      Points& points = expected[k][segment];
      points.assign(s.rings.size(), {});
      for (int r = 0; r < static_cast<int>(s.rings.size()); ++r) {
        for (int j = 0; j < static_cast<int>(s.rings[r].points.size()); ++j) {
          points[r].push_back(pointOf(e.body(), segment, r, j));
        }
      }
    }
  };
  int edits = 0;
  for (int step = 0; step < 2500; ++step) {
    const int s = std::uniform_int_distribution<int>(0, n - 1)(rng);
    if (step % 5 == 0) {
      // Pose a shaped joint at one of a few angles (postures repeat, as a user's do).
      const char* joints[] = {"right_shank", "left_shank", "right_forearm", "left_forearm"};
      const int k = std::uniform_int_distribution<int>(0, 3)(rng);
      const double a = (k < 2 ? 30 : -30) * std::uniform_int_distribution<int>(0, 3)(rng) * kDeg;
      e.setPose(e.body().find(joints[k]), Vector3d(a, 0, 0));
      continue;
    }
    const int rings = static_cast<int>(e.body().segment(s).rings.size());
    const int r = std::uniform_int_distribution<int>(0, rings - 1)(rng);
    bool ok = false;
    switch (step % 5) {
      case 1:
        ok = e.movePoint(s, r, 0, Vector3d(0.004 * u(rng), 0.004 * u(rng), 0));
        break;
      case 2:
        ok = e.moveRing(s, r, 0.002 * u(rng), 0.02 * u(rng), 1 + 0.02 * u(rng));
        break;
      case 3:
        ok = e.changeRing(s, r, 1 + 0.02 * u(rng), 0.02 * u(rng), 1);
        break;
      case 4:
        ok = step % 50 == 4 ? e.insertRing(s, r)
                            : (step % 50 == 9 ? e.deleteRing(s, r)
                                              : e.movePoint(s, r, 1, Vector3d(0, 0.003, 0)));
        break;
    }
    if (!ok) continue;
    ++edits;
    if (step % 50 == 4 || step % 50 == 9) {
      // The ring count changed: what was recorded for this segment (and its mirror image,
      // whose rings follow) at other postures no longer names the same rings.
      for (auto& m : expected) {
        m.erase(s);
        m.erase(e.mirrorPartner(s));
      }
    }
    // A shaped segment's edit changed the standard at its joint's key, which the other side
    // reads too: wherever the other side's joint had that key, its copy of the segment moved.
    for (int j : e.jointsShaping(s)) {
      const int child = e.body().find(e.jointShapes()[j].child);
      const int otherChild = e.mirrorPartner(child), other = e.mirrorPartner(s);
      if (otherChild < 0 || other < 0) continue;
      const double key = e.body().segment(child).pose.x();
      for (size_t k = 0; k < postures.size(); ++k) {
        if (postures[k][otherChild].x() == key) expected[k].erase(other);
      }
    }
    record(s);
    // A mirrored, unshaped segment's edit moves its partner too.
    const int partner = e.mirrorPartner(s);
    if (partner >= 0 && e.jointsShaping(s).empty()) record(partner);
  }
  ASSERT_GT(edits, 1500);
  o.doc->save();
  human::LoadedModel back = human::loadModelWithShapes(o.model);
  human::Document reopened(back.body, o.model, o.model, back.shapes);
  human::Editor& f = reopened.editor();
  int checked = 0;
  for (size_t k = 0; k < postures.size(); ++k) {
    for (int s = 0; s < n; ++s) f.setPose(s, postures[k][s]);
    for (const auto& [s, points] : expected[k]) {
      for (size_t r = 0; r < points.size(); ++r) {
        for (size_t j = 0; j < points[r].size(); ++j) {
          ASSERT_LT((pointOf(f.body(), s, r, j) - points[r][j]).norm(), 1e-9)
              << f.body().segment(s).name << " ring " << r << " point " << j << " posture " << k;
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 10000);
}

TEST(Standards, ASaveThatCannotBeWrittenReplacesNothing) {
  Opened o = open("unwritable");
  human::Editor& e = o.doc->editor();
  e.setPose(e.body().find("right_shank"), Vector3d(50 * kDeg, 0, 0));
  ASSERT_TRUE(e.insertRing(e.body().find("right_thigh"), 2));
  const std::string model = slurp(o.model), knee = slurp(o.dir + "/right_knee.shapes.json");
  // A folder where the shape file's new version would be written: the write fails.
  std::filesystem::create_directories(o.dir + "/right_knee.shapes.json.saving");
  try {
    o.doc->save();
    ADD_FAILURE() << "saved";
  } catch (const std::runtime_error& err) {
    EXPECT_NE(std::string(err.what()).find("right_knee.shapes.json.saving"), std::string::npos)
        << err.what();
  }
  EXPECT_EQ(slurp(o.model), model);
  EXPECT_EQ(slurp(o.dir + "/right_knee.shapes.json"), knee);
  EXPECT_FALSE(std::filesystem::exists(o.model + ".saving")) << "the model's new file is gone";
  EXPECT_FALSE(std::filesystem::exists(human::saveJournalPath(o.model)));
  EXPECT_TRUE(o.doc->unsavedChanges());
  std::filesystem::remove_all(o.dir + "/right_knee.shapes.json.saving");
  o.doc->save();
  EXPECT_NO_THROW(human::loadModelWithShapes(o.model));
  EXPECT_EQ(slurp(o.model + ".bak"), model) << "the old file is kept";
}

TEST(Standards, ASaveThatWouldNotLoadIsRefused) {
  Opened o = open("check");
  human::Editor& e = o.doc->editor();
  ASSERT_TRUE(e.movePoint(e.body().find("head"), 2, 1, Vector3d(0.01, 0, 0)));
  const std::string model = slurp(o.model);
  // The save writes the model with its references; one of them is made to lead nowhere.
  std::filesystem::remove(o.dir + "/right_elbow.shapes.json");
  EXPECT_THROW(o.doc->save(), std::runtime_error);
  EXPECT_EQ(slurp(o.model), model);
  EXPECT_FALSE(std::filesystem::exists(o.model + ".saving"));
}

TEST(Standards, AnInterruptedSaveIsFinishedByTheNextLoad) {
  Opened o = open("journal");
  human::Editor& e = o.doc->editor();
  e.setPose(e.body().find("right_shank"), Vector3d(50 * kDeg, 0, 0));
  ASSERT_TRUE(e.insertRing(e.body().find("right_thigh"), 2));
  // What a save leaves when it is killed just after writing its journal.
  const std::string knee = o.dir + "/right_knee.shapes.json";
  o.doc->saveCopy(o.dir + "/done.json");
  std::filesystem::copy_file(o.dir + "/done.json", o.model + ".saving");
  std::filesystem::copy_file(o.dir + "/done.right_knee.shapes.json", knee + ".saving");
  std::ofstream(human::saveJournalPath(o.model))
      << "human-save-journal 1\n"
      << std::filesystem::absolute(o.model).string() << "\n"
      << std::filesystem::absolute(knee).string() << "\n";
  // The model as it was would not fit the new shapes, nor the old model the new ones; the
  // load finishes the save first.
  const human::LoadedModel back = human::loadModelWithShapes(o.model);
  ASSERT_FALSE(back.notes.empty());
  EXPECT_NE(back.notes[0].find("finished a save that was interrupted (2 files)"), std::string::npos)
      << back.notes[0];
  EXPECT_EQ(back.body.segment(back.body.find("right_thigh")).rings.size(),
            e.body().segment(e.body().find("right_thigh")).rings.size());
  EXPECT_FALSE(std::filesystem::exists(human::saveJournalPath(o.model)));
  EXPECT_TRUE(std::filesystem::exists(knee + ".bak"));
}

TEST(Standards, SavedElsewhereChangedStandardsGoToNewFilesBesideTheCopy) {
  Opened o = open("elsewhere");
  human::Editor& e = o.doc->editor();
  const std::string knee = slurp(o.dir + "/right_knee.shapes.json");
  e.setPose(e.body().find("right_shank"), Vector3d(50 * kDeg, 0, 0));
  ASSERT_TRUE(e.changeRing(e.body().find("right_thigh"), 3, 1.2, 0, 1));
  std::filesystem::create_directories(o.dir + "/sub");
  o.doc->saveCopy(o.dir + "/sub/mine.json");
  EXPECT_EQ(slurp(o.dir + "/right_knee.shapes.json"), knee) << "the original stays";
  EXPECT_TRUE(std::filesystem::exists(o.dir + "/sub/mine.right_knee.shapes.json"));
  EXPECT_FALSE(std::filesystem::exists(o.dir + "/sub/mine.right_elbow.shapes.json"))
      << "unchanged standards are referred to where they are";
  const human::LoadedModel back = human::loadModelWithShapes(o.dir + "/sub/mine.json");
  EXPECT_EQ(back.shapes[0].standards.size(), 6u);
}
