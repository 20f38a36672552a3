// The file-format toolkit every reader shares: encodings, size limits, exact round trips.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "human/bvh.h"
#include "human/digitized.h"
#include "human/format.h"
#include "human/io.h"
#include "human/json.h"
#include "human/posture.h"
#include "human/read_file.h"
#include "human/retarget.h"
#include "human/shapes.h"
#include "human/slots.h"
#include "human/units.h"
#include "test_models.h"

using namespace human;

namespace {

const std::string kBom = "\xEF\xBB\xBF";

std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const ParseError& e) {
    return e.what();
  }
  return "accepted";
}

const char* kPosture =
    "{\"format\": \"human-posture\", \"version\": 1, \"joints\": {\"right_shank\": [80, 0, 0]}}";
const char* kBvh =
    "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xrotation Yrotation Zrotation\n"
    "  End Site\n  {\n    OFFSET 0 1 0\n  }\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n10 20 30\n";
const char* kDigitized = "(right_shank 80 0 0 ())\n";

/// Little-endian UTF-16 of ASCII text, with a byte-order mark when asked.
std::string utf16(const std::string& ascii, bool bom) {
  std::string out = bom ? std::string("\xFF\xFE") : std::string();
  for (char c : ascii) out += std::string{c, '\0'};
  return out;
}

}  // namespace

TEST(Units, DegreesAndRadiansAreInverse) {
  EXPECT_EQ(radians(180.0), 3.14159265358979323846);
  EXPECT_NEAR(degrees(radians(30.0)), 30.0, 1e-13);
  EXPECT_LT(
      (degrees(Eigen::Vector3d(radians(10.0), 0, radians(-45.0))) - Eigen::Vector3d(10, 0, -45))
          .norm(),
      1e-13);
  EXPECT_EQ(formatDegrees(radians(30.0)), "30") << "written as read, though 30 / k * k != 30";
  EXPECT_EQ(formatNumber(0.1), "0.1");
  EXPECT_EQ(formatNumber(-0.0), "0");
}

TEST(ModelFile, DefaultFigureLoadsAndSavesToTheSameBytes) {
  const std::string path = models::defaultFigurePath();
  const std::string original = fileText(path);
  const std::string saved = formatBody(loadBody(path));
  EXPECT_EQ(saved, original) << "data/default.json is not what the writer writes; regenerate it";
  EXPECT_EQ(formatBody(parseBody(saved, "saved.json")), saved);
}

TEST(ModelFile, NotesLimitsAndRootSurviveASave) {
  Body b = models::bentChain(3, 4, 6, 20);
  b.notes = {"first note", "a \"quoted\" one"};
  b.segment(1).limits[0] = std::make_pair(radians(-30.0), radians(29.9));
  b.segment(1).pose = radians(Eigen::Vector3d(12.5, -3, 0.1));
  b.root = Eigen::Isometry3d::Identity();
  b.root.rotate(jointRotation(radians(Eigen::Vector3d(10, 20, 30))));
  const std::string text = formatBody(b);
  EXPECT_NE(text.find("\"rx\": [-30, 29.9]"), std::string::npos) << text;
  EXPECT_NE(text.find("\"pose_deg\": [12.5, -3, 0.1]"), std::string::npos) << text;
  EXPECT_NE(text.find("\"rotation_deg\": [10, 20, 30]"), std::string::npos) << text;
  const Body r = parseBody(text, "m.json");
  EXPECT_EQ(r.notes, b.notes);
  EXPECT_EQ(r.segment(1).limits[0]->second, b.segment(1).limits[0]->second);
  EXPECT_TRUE(r.root.matrix() == b.root.matrix());
  EXPECT_EQ(formatBody(r), text);
}

TEST(ModelFile, AnUnknownVersionIsNamedBeforeAnythingElse) {
  EXPECT_EQ(errorOf([] { parseBody("{\"format\": \"human-model\", \"version\": 999}", "m.json"); }),
            "m.json:1:38: version 999 is not supported (this program reads 1)");
  EXPECT_EQ(errorOf([] {
              parseBody("{\"format\": \"human-model\", \"version\": 2, \"bones\": []}", "m.json");
            }),
            "m.json:1:38: version 2 is not supported (this program reads 1)");
}

TEST(ModelFile, ALargerFileThanAnyRealModelIsRefused) {
  const std::string path = testing::TempDir() + "/huge_model.json";
  {
    std::ofstream out(path, std::ios::binary);
    const std::string block(1 << 20, ' ');
    for (int i = 0; i < 17; ++i) out << block;
  }
  EXPECT_EQ(errorOf([&] { loadBody(path); }),
            path + ":1:1: the file is larger than 16 MiB, the most a model file may be");
  std::remove(path.c_str());
}

TEST(TextFiles, AUtf8ByteOrderMarkIsSkippedByEveryReader) {
  const std::string model = fileText(models::defaultFigurePath());
  EXPECT_EQ(formatBody(parseBody(kBom + model, "m.json")), model);
  EXPECT_EQ(parsePosture(kBom + kPosture, "p.json").joints.size(), 1u);
  EXPECT_EQ(parseBvh(kBom + kBvh, "m.bvh").frames, 1);
  EXPECT_EQ(parseDigitized(kBom + kDigitized, "d.dig").size(), 1u);
  const std::string shapes = fileText(std::string(HUMAN_DATA_DIR) + "/right_knee.shapes.json");
  EXPECT_EQ(parseJointShapes(kBom + shapes, "s.json").standards.size(),
            parseJointShapes(shapes, "s.json").standards.size());
  EXPECT_EQ(parsePostureSlot(kBom + kPosture, "slot.json").poses.size(), 1u);
  EXPECT_EQ(parseBvhMap(kBom + "{\"format\": \"human-bvh-map\", \"version\": 1, \"joints\": "
                               "[{\"joint\": \"Hips\", \"segment\": \"pelvis\"}]}",
                        "map.json")
                .entries.size(),
            1u);
  // Positions count from the first character after the mark.
  EXPECT_EQ(errorOf([] { parsePosture(kBom + "{\"format\": 1}", "p.json"); }),
            "p.json:1:12: \"format\" must be \"human-posture\"");
}

TEST(TextFiles, AUtf16FileIsNamedAsSuch) {
  const std::string le = "m.json:1:1: the file is UTF-16 (little-endian); save it as UTF-8";
  EXPECT_EQ(errorOf([] { parseBody(utf16("{\"format\": \"human-model\"}", true), "m.json"); }), le);
  EXPECT_EQ(errorOf([] { parseBody(utf16("{\"format\": \"human-model\"}", false), "m.json"); }),
            le);
  EXPECT_EQ(errorOf([] { parseBody("\xFE\xFF\0{", "m.json"); }),
            "m.json:1:1: the file is UTF-16 (big-endian); save it as UTF-8");
  EXPECT_EQ(errorOf([] { parseBvh(utf16(kBvh, true), "m.bvh"); }),
            "m.bvh:1:1: the file is UTF-16 (little-endian); save it as UTF-8");
  EXPECT_EQ(errorOf([] { parseDigitized(utf16(kDigitized, false), "d.dig"); }),
            "d.dig:1:1: the file is UTF-16 (little-endian); save it as UTF-8");
  EXPECT_EQ(errorOf([] { parsePosture(utf16(kPosture, true), "p.json"); }),
            "p.json:1:1: the file is UTF-16 (little-endian); save it as UTF-8");
}

TEST(DigitizedFile, AnEmptyFileIsRefused) {
  EXPECT_EQ(errorOf([] { parseDigitized("", "d.dig"); }),
            "d.dig:1:1: the file is empty; expected '(' to start a segment");
  EXPECT_EQ(errorOf([] { parseDigitized("; a comment only\n\n", "d.dig"); }),
            "d.dig:3:1: the file is empty; expected '(' to start a segment");
}

TEST(ReadFile, NamesWhatItRefuses) {
  EXPECT_EQ(errorOf([] { readFile(testing::TempDir(), 10, "a key file"); }),
            testing::TempDir() + ":1:1: is a directory, not a key file");
  EXPECT_EQ(errorOf([] { readFile("/no/such/file", 10, "a key file"); }),
            "/no/such/file:1:1: cannot open the file: No such file or directory");
}

TEST(PostureSlots, AreHumanPostureFiles) {
  Body b = loadBody(models::defaultFigurePath());
  b.segment(b.find("right_forearm")).pose = radians(Eigen::Vector3d(-40, 0, 5));
  const std::string text = formatPostureSlot(postureOf(b));
  const Posture p = parsePosture(text, "slot.json");
  EXPECT_EQ(p.model, b.name);
  ASSERT_EQ(p.joints.size(), static_cast<size_t>(b.size()));
  const PostureSlot back = parsePostureSlot(text, "slot.json");
  EXPECT_TRUE(back.notice.empty());
  EXPECT_EQ(back.poses.at("right_forearm"), b.segment(b.find("right_forearm")).pose);
}

TEST(PostureSlots, AnOldSlotFileStillLoadsAndSaysSo) {
  const PostureSlot p = parsePostureSlot(
      "{\"format\": \"human-posture-slot\", \"version\": 1, \"root\": {\"position\": [0, 0, 1], "
      "\"rotation_matrix\": [1, 0, 0, 0, 1, 0, 0, 0, 1]}, \"pose_deg\": {\"a\": [30, 0, 0]}}",
      "posture-3.json");
  EXPECT_EQ(p.poses.at("a").x(), radians(30.0));
  EXPECT_EQ(p.root.translation(), Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(p.notice.rfind("posture-3.json: an old posture slot file", 0), 0u) << p.notice;
}

TEST(PostureSlots, AFileWithoutARootLeavesTheRootToTheCaller) {
  const PostureSlot p = parsePostureSlot(kPosture, "slot.json");
  EXPECT_FALSE(p.setsRoot);
  EXPECT_EQ(errorOf([] {
              parsePostureSlot(
                  "{\"format\": \"human-posture\", \"version\": 1, \"joints\": "
                  "{\"a\": [1, 2, 3],\n \"a\": [1, 2, 3]}}",
                  "slot.json");
            }),
            "slot.json:2:2: the member \"a\" appears twice");
}

TEST(JsonParser, IsPublicAndPositioned) {
  const json::Value v = json::parse(kBom + "{\n  \"a\": [1, true]}", "x.json");
  ASSERT_NE(v.find("a"), nullptr);
  EXPECT_EQ(v.find("a")->line, 2);
  EXPECT_EQ(v.find("a")->column, 8);
}

TEST(JsonWriter, BuildsAndDumpsInOrder) {
  json::Value j;
  j["name"] = json::Value::of("default figure");
  j["segments"] = json::Value::of(size_t{21});
  j["zero"] = json::Value::of(0);
  j["area"] = json::Value::of(2.4122295880984868);
  j["ok"] = json::Value::ofBool(true);
  j["min"].push(json::Value::of(-0.5));
  j["min"].push(json::Value::of(1e-7));
  j["empty"] = json::Value::object();
  EXPECT_EQ(json::dump(j),
            "{\n  \"name\": \"default figure\",\n  \"segments\": 21,\n  \"zero\": 0,\n  \"area\": "
            "2.4122295880984868,\n  \"ok\": true,\n  \"min\": [\n    -0.5,\n    1e-07\n  ],\n  "
            "\"empty\": {}\n}");
  EXPECT_EQ(json::dump(j["min"], 0), "[-0.5, 1e-07]");
  const json::Value back = json::parse(json::dump(j), "j.json");
  EXPECT_EQ(back.find("area")->number, 2.4122295880984868);
  EXPECT_EQ(back.find("min")->items[1].number, 1e-7);
}
