// The one load of a model file that every program uses: the model as in its file, the posed
// and shaped body, the standard shapes, the notes, and errors that name the file.
#include "human/model_load.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "human/io.h"

namespace {

const std::string kDefault = std::string(HUMAN_DATA_DIR) + "/default.json";

}  // namespace

TEST(LoadModelWithShapes, KeepsTheFilesModelAndShapesTheBodysJoints) {
  const human::LoadedModel m = human::loadModelWithShapes(kDefault);
  const human::Body raw = human::loadBody(kDefault);
  ASSERT_EQ(m.shapes.size(), human::loadBodyJointShapes(raw, kDefault).size());
  ASSERT_FALSE(m.shapes.empty()) << "the default figure has standard shapes at its joints";
  ASSERT_EQ(m.model.size(), raw.size());
  for (int s = 0; s < raw.size(); ++s) {
    ASSERT_EQ(m.model.segment(s).rings.size(), raw.segment(s).rings.size());
    for (size_t r = 0; r < raw.segment(s).rings.size(); ++r) {
      EXPECT_EQ(m.model.segment(s).rings[r].tz, raw.segment(s).rings[r].tz)
          << "the model must be the file's, unshaped: " << raw.segment(s).name << " ring " << r;
    }
  }
  human::Body shaped = raw;
  human::applyJointShapes(shaped, m.shapes);
  for (int s = 0; s < raw.size(); ++s) {
    for (size_t r = 0; r < raw.segment(s).rings.size(); ++r) {
      EXPECT_EQ(m.body.segment(s).rings[r].tz, shaped.segment(s).rings[r].tz)
          << raw.segment(s).name << " ring " << r;
    }
  }
}

TEST(LoadModelWithShapes, PosesBeforeShapingAndKeepsThePoseStepsNotes) {
  bool posed = false;
  const human::LoadedModel m =
      human::loadModelWithShapes(kDefault, [&](human::Body& b, std::vector<std::string>& notes) {
        posed = true;
        b.setPose(b.find("right_shank"), Eigen::Vector3d(1.2, 0, 0));
        notes.push_back("posed");
      });
  EXPECT_TRUE(posed);
  ASSERT_FALSE(m.notes.empty());
  EXPECT_EQ(m.notes[0], "posed");
  EXPECT_NEAR(m.body.segment(m.body.find("right_shank")).pose.x(), 1.2, 1e-12);
  EXPECT_NEAR(m.model.segment(m.model.find("right_shank")).pose.x(),
              human::loadBody(kDefault).segment(m.model.find("right_shank")).pose.x(), 0)
      << "the pose step changes the body, not the file's model";
  // The knee bent to 1.2 rad is shaped by its standards: the shank's rings are not the file's.
  const int shank = m.body.find("right_shank");
  double moved = 0;
  for (size_t r = 0; r < m.body.segment(shank).rings.size(); ++r) {
    const human::Ring &a = m.body.segment(shank).rings[r], &b = m.model.segment(shank).rings[r];
    for (size_t j = 0; j < a.points.size(); ++j)
      moved = std::max(moved, (a.points[j] - b.points[j]).norm());
    moved = std::max(moved, std::abs(a.tz - b.tz));
  }
  EXPECT_GT(moved, 1e-6) << "the joint was not shaped at the posture the pose step set";
}

TEST(LoadModelWithShapes, NamesTheFileInFrontOfAModelError) {
  try {
    human::loadModelWithShapes(kDefault, [](human::Body&, std::vector<std::string>&) {
      throw human::ModelError("no segment named \"x\"");
    });
    FAIL() << "the pose step's error was swallowed";
  } catch (const human::ModelError& e) {
    EXPECT_EQ(std::string(e.what()), kDefault + ": no segment named \"x\"");
  }
}

TEST(LoadModelWithShapes, ABadFileNamesItsLineAndColumn) {
  const std::string path = std::string(HUMAN_REGRESSION_DIR) + "/data/truncated.json";
  try {
    human::loadModelWithShapes(path);
    FAIL() << "a truncated file was accepted";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ":", 0), 0u) << what;
    EXPECT_NE(what.find_first_of("0123456789", path.size()), std::string::npos) << what;
  }
}
