#include "human/document.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "human/io.h"
#include "human/read_file.h"

namespace {

const std::string kDefault = std::string(HUMAN_DATA_DIR) + "/default.json";

std::string scratch(const std::string& name) {
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("human_document_test_" + name)).string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

human::Document openDefault(const std::string& path) {
  const human::Body body = human::loadBody(kDefault);
  return human::Document(body, path, kDefault, human::loadBodyJointShapes(body, kDefault));
}

}  // namespace

TEST(Document, SavingElsewhereRelocatesTheStandardShapeReferences) {
  const std::string dir = scratch("relocate");
  human::Document doc = openDefault(dir + "/sub/edited.json");
  std::filesystem::create_directories(dir + "/sub");
  EXPECT_FALSE(doc.unsavedChanges());
  const int shank = doc.body().find("right_shank");
  doc.editor().rotateJoint(shank, Eigen::Vector3d(0.3, 0, 0));
  EXPECT_TRUE(doc.unsavedChanges());
  doc.save();
  EXPECT_FALSE(doc.unsavedChanges());
  const human::Body saved = human::loadBody(doc.path());
  EXPECT_EQ(saved.segment(shank).pose, doc.body().segment(shank).pose);
  EXPECT_EQ(human::loadBodyJointShapes(saved, doc.path()).size(), doc.jointShapes().size())
      << "the copy in another folder still finds every joint's standard shapes";
}

TEST(Document, ACopyLeavesThePathAndTheUnsavedFlagAlone) {
  const std::string dir = scratch("copy");
  human::Document doc = openDefault(dir + "/model.json");
  doc.editor().rotateJoint(doc.body().find("right_forearm"), Eigen::Vector3d(-0.2, 0, 0));
  doc.saveCopy(dir + "/copy.json");
  EXPECT_TRUE(doc.unsavedChanges());
  EXPECT_EQ(doc.path(), dir + "/model.json");
  EXPECT_FALSE(std::filesystem::exists(dir + "/model.json"));
  EXPECT_EQ(
      human::loadBodyJointShapes(human::loadBody(dir + "/copy.json"), dir + "/copy.json").size(),
      doc.jointShapes().size());
}

TEST(Document, WithoutAPathSaveRefuses) {
  human::Document doc(human::loadBody(kDefault));
  EXPECT_EQ(doc.sourcePath(), "");
  EXPECT_THROW(doc.save(), std::runtime_error);
}

TEST(Document, TheJointShapesReshapeAJointThatTurns) {
  const human::Body body = human::loadBody(kDefault);
  human::Document shaped = openDefault("");
  human::Document plain(body);
  const int shank = body.find("right_shank");
  shaped.editor().rotateJoint(shank, Eigen::Vector3d(0.8, 0, 0));
  plain.editor().rotateJoint(shank, Eigen::Vector3d(0.8, 0, 0));
  ASSERT_FALSE(shaped.jointShapes().empty());
  int reshaped = 0;
  for (int i = 0; i < body.size(); ++i) {
    reshaped += !human::Editor::sameSegment(shaped.body().segment(i), plain.body().segment(i));
  }
  EXPECT_GT(reshaped, 0) << "the knee's standard shapes change the rings at the knee as it bends";
}

TEST(Document, APostureSlotComesBackAsItWasSaved) {
  const std::string dir = scratch("posture_slot");
  human::Document doc = openDefault("");
  const int thigh = doc.body().find("right_thigh");
  doc.editor().rotateJoint(thigh, Eigen::Vector3d(0.4, 0.1, 0));
  const Eigen::Vector3d pose = doc.body().segment(thigh).pose;
  const human::SlotResult saved = doc.saveSlot(dir, human::SlotKind::Posture, 2, -1);
  EXPECT_TRUE(saved.ok) << saved.message;
  EXPECT_EQ(saved.message, "saved posture-2.json");
  const std::vector<bool> readable =
      human::Document::readableSlots(dir, human::SlotKind::Posture, 4);
  EXPECT_EQ(readable, (std::vector<bool>{false, false, true, false}));
  doc.editor().setPose(thigh, Eigen::Vector3d::Zero());
  const human::SlotResult loaded = doc.loadSlot(dir, human::SlotKind::Posture, 2);
  EXPECT_TRUE(loaded.ok) << loaded.message;
  EXPECT_NEAR((doc.body().segment(thigh).pose - pose).norm(), 0, 1e-9);
}

TEST(Document, SlotsSayWhatIsMissing) {
  const std::string dir = scratch("empty_slots");
  human::Document doc = openDefault("");
  const human::SlotResult empty = doc.loadSlot(dir, human::SlotKind::Shape, 5);
  EXPECT_FALSE(empty.ok);
  EXPECT_EQ(empty.message, "slot 5 is empty (X): nothing to load");
  const human::SlotResult noJoint = doc.saveSlot(dir, human::SlotKind::Shape, 1, -1);
  EXPECT_FALSE(noJoint.ok);
  EXPECT_EQ(noJoint.message, "SHAPE I/O: pick the joint's child segment first");
}

TEST(Document, AShapeSlotPutsTheJointsRingsBack) {
  const std::string dir = scratch("shape_slot");
  human::Document doc(human::loadBody(kDefault));
  const int shank = doc.body().find("right_shank");
  const human::Segment before = doc.body().segment(shank);
  ASSERT_TRUE(doc.saveSlot(dir, human::SlotKind::Shape, 0, shank).ok);
  doc.editor().changeSegment(shank, 1, 1.2, 1);
  ASSERT_FALSE(human::Editor::sameSegment(doc.body().segment(shank), before));
  const human::SlotResult loaded = doc.loadSlot(dir, human::SlotKind::Shape, 0);
  EXPECT_TRUE(loaded.ok) << loaded.message;
  EXPECT_EQ(loaded.message, "loaded shape-0.json");
  for (size_t r = 0; r < before.rings.size(); ++r) {
    EXPECT_NEAR(doc.body().segment(shank).rings[r].sx, before.rings[r].sx, 1e-9) << "ring " << r;
  }
}

// --- SHAPE I/O at a joint with standard shapes: the slots are the joint's standards ----------

namespace {

constexpr double kDeg = M_PI / 180;

// The default figure's files copied into a scratch folder, opened as `human edit` opens them.
struct Copied {
  std::string dir, model, knee;
  human::Document doc;
};

Copied openCopy(const std::string& name) {
  const std::string dir = scratch(name);
  for (const char* f : {"default.json", "right_knee.shapes.json", "right_elbow.shapes.json"}) {
    std::filesystem::copy_file(std::string(HUMAN_DATA_DIR) + "/" + f, dir + "/" + f);
  }
  const std::string model = dir + "/default.json";
  human::Body body = human::loadBody(model);
  std::vector<human::JointShapes> shapes = human::loadBodyJointShapes(body, model);
  human::applyJointShapes(body, shapes);
  return {dir, model, dir + "/right_knee.shapes.json",
          human::Document(body, model, model, std::move(shapes))};
}

int jointOf(const human::Document& doc, const std::string& child) {
  for (size_t j = 0; j < doc.jointShapes().size(); ++j) {
    if (doc.jointShapes()[j].child == child) return static_cast<int>(j);
  }
  return -1;
}

void expectNear(const std::vector<double>& a, const std::vector<double>& b, double tol) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], tol) << "number " << i;
}

void expectSameBody(const human::Body& a, const human::Body& b) {
  ASSERT_EQ(a.size(), b.size());
  for (int i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(human::Editor::sameSegment(a.segment(i), b.segment(i))) << a.segment(i).name;
  }
  EXPECT_TRUE(a.root.matrix() == b.root.matrix());
}

}  // namespace

TEST(Document, TheSlotsOfAShapedJointAreItsStandards) {
  Copied c = openCopy("standard_slots");
  const human::Body& body = c.doc.body();
  const int shank = body.find("right_shank"), thigh = body.find("right_thigh");
  EXPECT_EQ(c.doc.standardsJoint(shank), jointOf(c.doc, "right_shank"));
  EXPECT_EQ(c.doc.standardsJoint(thigh), jointOf(c.doc, "right_shank")) << "the knee's parent";
  EXPECT_EQ(c.doc.standardsJoint(body.find("right_hand")), -1);
  EXPECT_EQ(c.doc.jointShapesFile(c.doc.standardsJoint(shank)), c.knee);
  EXPECT_EQ(c.doc.readableSlots(c.dir, human::SlotKind::Shape, 7, shank),
            (std::vector<bool>{true, true, true, true, true, false, false}));
  EXPECT_EQ(c.doc.slotLabel(c.dir, human::SlotKind::Shape, 2, shank),
            "right knee: standard 3 of 5, key rx 80");
  EXPECT_EQ(c.doc.slotLabel(c.dir, human::SlotKind::Shape, 3, body.find("left_shank")),
            "left knee: standard 4 of 5, key rx 120");
  EXPECT_EQ(c.doc.slotLabel(c.dir, human::SlotKind::Shape, 5, shank),
            "right knee: free: a save replaces standard 1 (same key rx 0)");
  c.doc.editor().setPose(shank, Eigen::Vector3d(90 * kDeg, 0, 0));
  EXPECT_EQ(c.doc.slotLabel(c.dir, human::SlotKind::Shape, 5, shank),
            "right knee: free: a save adds a standard at rx 90");
  EXPECT_EQ(c.doc.slotLabel(c.dir, human::SlotKind::Shape, 2, body.find("right_hand")),
            "shape-2.json");
}

TEST(Document, SavingIntoASlotReplacesThatStandardAndSaveWritesItsFile) {
  Copied c = openCopy("save_standard");
  const int shank = c.doc.body().find("right_shank");
  const int thigh = c.doc.body().find("right_thigh");
  const int j = c.doc.standardsJoint(shank);
  const std::vector<human::StandardShape> before = c.doc.jointShapes()[j].standards;
  const std::string onDisk = human::readFile(c.knee, 1u << 24, "a standard-shape file");
  c.doc.editor().rotateJoint(shank, Eigen::Vector3d(30 * kDeg, 0, 0));
  ASSERT_TRUE(c.doc.editor().changeRing(thigh, 4, 1.1, 5 * kDeg, 0.9));
  EXPECT_EQ(c.doc.editor().standardsNote(), "right knee rx 30: new standard added (6 standards)");
  const std::vector<double> state = human::shapeStateOf(c.doc.body(), {thigh, shank});
  const human::SlotResult saved = c.doc.saveSlot(c.dir, human::SlotKind::Shape, 2, shank);
  ASSERT_TRUE(saved.ok) << saved.message;
  EXPECT_EQ(saved.message, "right knee: standard 3 replaced (not saved yet)");
  EXPECT_FALSE(std::filesystem::exists(human::slotPath(c.dir, human::SlotKind::Shape, 2)));
  EXPECT_EQ(human::readFile(c.knee, 1u << 24, "a standard-shape file"), onDisk)
      << "the file is written with the model, not before";

  const std::vector<human::StandardShape>& now = c.doc.jointShapes()[j].standards;
  ASSERT_EQ(now.size(), before.size() + 1);
  for (size_t k = 0; k < before.size(); ++k) {
    EXPECT_EQ(now[k].key, before[k].key) << "standard " << k << " keeps its key";
    if (k == 2) {
      EXPECT_EQ(now[k].state, state);
    } else {
      EXPECT_EQ(now[k].state, before[k].state) << "standard " << k << " is untouched";
    }
  }
  EXPECT_TRUE(c.doc.standardsChanged(j));
  c.doc.save();
  EXPECT_FALSE(c.doc.standardsChanged(j));
  EXPECT_FALSE(c.doc.unsavedChanges());
  const human::JointShapes reread = human::loadJointShapes(c.knee);
  EXPECT_EQ(reread.child, "right_shank");
  ASSERT_EQ(reread.standards.size(), now.size());
  for (size_t k = 0; k < now.size(); ++k) {
    EXPECT_EQ(reread.standards[k].key, now[k].key);
    expectNear(reread.standards[k].state, now[k].state, 1e-12);
  }
  const int left = jointOf(c.doc, "left_shank");
  EXPECT_EQ(c.doc.jointShapes()[left].standards[2].state, state) << "the left knee shares them";
  EXPECT_EQ(human::loadBodyJointShapes(human::loadBody(c.model), c.model).size(), 4u)
      << "the model still loads with the new standards";
}

TEST(Document, SavingIntoTheFirstFreeSlotAddsAStandardAtTheJointsOrientation) {
  Copied c = openCopy("add_standard");
  const int shank = c.doc.body().find("left_shank");
  const int thigh = c.doc.body().find("left_thigh");
  const int j = c.doc.standardsJoint(shank);
  c.doc.editor().setPose(shank, Eigen::Vector3d(100 * kDeg, 0, 0));
  const human::SlotResult refused = c.doc.saveSlot(c.dir, human::SlotKind::Shape, 7, shank);
  EXPECT_FALSE(refused.ok);
  EXPECT_EQ(refused.message, "not saved: left knee has 5 standards; slot 5 adds one");
  const human::SlotResult added = c.doc.saveSlot(c.dir, human::SlotKind::Shape, 5, shank);
  ASSERT_TRUE(added.ok) << added.message;
  EXPECT_EQ(added.message, "left knee rx 100: new standard added (6 standards) (not saved yet)");
  EXPECT_EQ(c.doc.slotLabel(c.dir, human::SlotKind::Shape, 5, shank),
            "left knee: standard 6 of 6, key rx 100");
  ASSERT_TRUE(c.doc.editor().changeSegment(shank, 1, 1.15, 1));
  EXPECT_EQ(c.doc.editor().standardsNote(), "left knee rx 100: standard 6 of 6 edited");
  const std::vector<double> left = human::shapeStateOf(c.doc.body(), {thigh, shank});
  const human::StandardShape& s = c.doc.jointShapes()[j].standards.back();
  EXPECT_EQ(s.key, c.doc.jointShapes()[j].orientationOf(c.doc.body()));
  c.doc.save();
  EXPECT_EQ(human::loadJointShapes(c.knee).standards.size(), 6u);
  EXPECT_EQ(human::loadJointShapes(c.knee).child, "right_shank") << "the file keeps its joint";

  // The file holds the right knee's standards: the right knee at 100 degrees is the mirror
  // image of the left one just edited.
  const int rshank = c.doc.body().find("right_shank"), rthigh = c.doc.body().find("right_thigh");
  human::Body mirrored = c.doc.body();
  human::setShapeState(mirrored, {thigh, shank}, left, true);
  c.doc.editor().setPose(rshank, Eigen::Vector3d(100 * kDeg, 0, 0));
  expectNear(human::shapeStateOf(c.doc.body(), {rthigh, rshank}),
             human::shapeStateOf(mirrored, {thigh, shank}), 1e-12);
}

TEST(Document, AFreeSlotAtAStandardsKeyReplacesThatStandard) {
  Copied c = openCopy("same_key");
  const int shank = c.doc.body().find("right_shank");
  const int j = c.doc.standardsJoint(shank);
  ASSERT_TRUE(c.doc.editor().changeSegment(shank, 1, 0.9, 1));
  EXPECT_EQ(c.doc.editor().standardsNote(), "right knee rx 0: standard 1 of 5 edited");
  const human::SlotResult r = c.doc.saveSlot(c.dir, human::SlotKind::Shape, 5, shank);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.message, "right knee rx 0: standard 1 of 5 replaced (not saved yet)");
  EXPECT_EQ(c.doc.jointShapes()[j].standards.size(), 5u);
  EXPECT_EQ(c.doc.jointShapes()[j].standards[0].state,
            human::shapeStateOf(c.doc.body(), c.doc.jointShapes()[j].segmentsIn(c.doc.body())));
}

TEST(Document, LoadingAStandardPosesTheJointAndUndoGivesTheBodyBack) {
  Copied c = openCopy("load_standard");
  const int shank = c.doc.body().find("right_shank");
  const int thigh = c.doc.body().find("right_thigh");
  const human::JointShapes& js = c.doc.jointShapes()[c.doc.standardsJoint(shank)];
  ASSERT_TRUE(c.doc.editor().moveRing(thigh, 3, 0.01, 4 * kDeg, 1.1));
  const human::Body before = c.doc.body();
  const int steps = c.doc.editor().undoSteps();
  const human::SlotResult loaded = c.doc.loadSlot(c.dir, human::SlotKind::Shape, 3, thigh);
  ASSERT_TRUE(loaded.ok) << loaded.message;
  EXPECT_EQ(loaded.message, "loaded right knee: standard 4 of 5, rx 120");
  EXPECT_EQ(c.doc.body().segment(shank).pose.x(), js.standards[3].key[0]);
  EXPECT_EQ(human::shapeStateOf(c.doc.body(), {thigh, shank}), js.standards[3].state);
  EXPECT_EQ(c.doc.editor().undoSteps(), steps + 1) << "one undo step";
  ASSERT_TRUE(c.doc.editor().undo());
  expectSameBody(c.doc.body(), before);
}

TEST(Document, WithoutAModelFileChangedStandardsAreNotSaved) {
  const human::Body body = human::loadBody(kDefault);
  human::Document doc(body, "", "", human::loadBodyJointShapes(body, kDefault));
  const std::string dir = scratch("no_model_file");
  const human::SlotResult r =
      doc.saveSlot(dir, human::SlotKind::Shape, 1, body.find("right_shank"));
  EXPECT_TRUE(r.ok) << "the standard is replaced in the document";
  try {
    doc.saveCopy(dir + "/copy.json");
    ADD_FAILURE() << "saved";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "the standards of right_shank changed, but the model names no file for them");
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(Document, AJointWithoutStandardsKeepsTheNumberedShapeFiles) {
  Copied c = openCopy("plain_joint");
  const int hand = c.doc.body().find("right_hand");
  const human::Segment before = c.doc.body().segment(hand);
  const human::SlotResult saved = c.doc.saveSlot(c.dir, human::SlotKind::Shape, 1, hand);
  ASSERT_TRUE(saved.ok) << saved.message;
  EXPECT_EQ(saved.message, "saved shape-1.json");
  const std::string path = human::slotPath(c.dir, human::SlotKind::Shape, 1);
  EXPECT_EQ(human::parseShapeSlot(human::readSlotFile(path), path).child, "right_hand");
  c.doc.editor().changeSegment(hand, 1, 1.3, 1);
  EXPECT_EQ(c.doc.loadSlot(c.dir, human::SlotKind::Shape, 1, hand).message, "loaded shape-1.json");
  EXPECT_TRUE(human::Editor::sameSegment(c.doc.body().segment(hand), before));
}

TEST(Document, AnOldPostureSlotSaysSoOnceAndAPostureWithoutRootKeepsThePlacement) {
  const std::string dir = scratch("old_posture");
  human::Document doc = openDefault("");
  const int forearm = doc.body().find("right_forearm");
  const std::string old = human::slotPath(dir, human::SlotKind::Posture, 4);
  std::ofstream(old) << "{\"format\": \"human-posture-slot\", \"version\": 1,\n"
                        " \"root\": {\"position\": [0, 0, 1], \"rotation_matrix\": "
                        "[1, 0, 0, 0, 1, 0, 0, 0, 1]},\n"
                        " \"pose_deg\": {\"right_forearm\": [-30, 0, 0]}}\n";
  const human::SlotResult first = doc.loadSlot(dir, human::SlotKind::Posture, 4);
  ASSERT_TRUE(first.ok) << first.message;
  EXPECT_NE(first.message.find("an old posture slot file"), std::string::npos) << first.message;
  EXPECT_NEAR(doc.body().segment(forearm).pose.x(), -30 * kDeg, 1e-12);
  EXPECT_EQ(doc.loadSlot(dir, human::SlotKind::Posture, 4).message, "loaded posture-4.json")
      << "said once";

  Eigen::Isometry3d root = doc.body().root;
  root.pretranslate(Eigen::Vector3d(0.3, -0.2, 0));
  doc.editor().setRoot(root);
  std::ofstream(human::slotPath(dir, human::SlotKind::Posture, 5))
      << "{\"format\": \"human-posture\", \"version\": 1,\n"
         " \"joints\": {\"right_forearm\": [-50, 0, 0]}}\n";
  ASSERT_TRUE(doc.loadSlot(dir, human::SlotKind::Posture, 5).ok);
  EXPECT_NEAR(doc.body().segment(forearm).pose.x(), -50 * kDeg, 1e-12);
  EXPECT_TRUE(doc.body().root.matrix() == root.matrix()) << "no root: the figure stays put";
}
