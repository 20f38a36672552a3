#include "human/document.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "human/io.h"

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
