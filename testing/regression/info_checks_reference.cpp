// Checks the surface checks of `human info --json` against libhuman's own, computed here the
// way testing/bench/surface_report.cpp poses the figure (applyPosture, then the standard
// shapes, then a fresh tessellation at 9 x 9), not through the app's code.
//   info_checks_reference MODEL INFO_JSON --posture FILE
//   info_checks_reference MODEL INFO_JSON --bvh FILE FRAME...
// Exit 0 when every key is there and agrees (counts exactly, the rest within 1e-9), 1 otherwise.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "human/bvh.h"
#include "human/io.h"
#include "human/joined_surface.h"
#include "human/posture.h"
#include "human/retarget.h"
#include "human/shapes.h"
#include "human/surface_checks.h"
#include "human/tessellate.h"

using namespace human;
using Json = nlohmann::json;

namespace {

int failures = 0;

void fail(const std::string& where, const std::string& what) {
  std::printf("FAIL %s: %s\n", where.c_str(), what.c_str());
  ++failures;
}

// The seven keys of `got` against the library's report `want`.
void compare(const Json& got, const SurfaceReport& want, const std::string& where) {
  const struct {
    const char* key;
    double value;
    bool count;
  } keys[] = {{"components", double(want.components), true},
              {"boundaryEdges", double(want.boundaryEdges), true},
              {"nonManifoldEdges", double(want.nonManifoldEdges), true},
              {"selfIntersections", double(want.selfIntersections), true},
              {"seamNormalJumpDeg", want.seamNormalJumpDeg, false},
              {"controlPointDistance", want.controlPointDistance, false},
              {"volume", want.volume, false}};
  for (const auto& k : keys) {
    if (!got.contains(k.key) || !got[k.key].is_number()) {
      fail(where, std::string("no number \"") + k.key + "\"");
      continue;
    }
    if (k.count && !got[k.key].is_number_integer())
      fail(where, std::string(k.key) + " not a count");
    const double value = got[k.key].get<double>();
    const bool same = k.count ? value == k.value : std::abs(value - k.value) <= 1e-9;
    std::printf("%s %-20s info %.12g  library %.12g%s\n", where.c_str(), k.key, value, k.value,
                same ? "" : "  DIFFERENT");
    if (!same) fail(where, k.key);
  }
}

// What human info measures by default: the joined surface (human/joined_surface.h).
SurfaceReport reference(Body body, const std::vector<JointShapes>& shapes) {
  applyJointShapes(body, shapes);
  return checkJoinedSurface(body, joinedSurface(body));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: %s MODEL INFO_JSON --posture FILE | --bvh FILE FRAME...\n",
                 argv[0]);
    return 2;
  }
  const std::string modelPath = argv[1], mode = argv[3];
  std::ifstream in(argv[2]);
  const Json info = Json::parse(in);
  const Body model = loadBody(modelPath);
  const std::vector<JointShapes> shapes = loadBodyJointShapes(model, modelPath);
  if (mode == "--posture") {
    Body body = model;
    applyPosture(body, loadPosture(argv[4]));
    compare(info, reference(body, shapes), "posture");
  } else {
    const Bvh motion = loadBvh(argv[4]);
    const BvhRetarget retarget(model, motion, defaultBvhMap(motion, model));
    const Json& frames = info.at("frames");
    if (frames.size() != static_cast<size_t>(argc - 5)) {
      fail("frames",
           std::to_string(frames.size()) + " frames, expected " + std::to_string(argc - 5));
    }
    for (int k = 5; k < argc && static_cast<size_t>(k - 5) < frames.size(); ++k) {
      const int f = std::stoi(argv[k]);
      const Json& got = frames[k - 5];
      if (got.value("frame", -1) != f) fail("frame " + std::to_string(f), "frame number");
      Body body = model;
      applyPosture(body, retarget.posture(f));
      compare(got, reference(body, shapes), "frame " + std::to_string(f));
    }
    // The worst of a count is its largest over the frames.
    long long most = 0;
    for (const Json& f : frames) most = std::max(most, f.at("selfIntersections").get<long long>());
    if (info.at("worst").at("selfIntersections").get<long long>() != most) {
      fail("worst", "selfIntersections is not the largest of the frames'");
    }
  }
  if (failures == 0) std::printf("ok: human info agrees with the library\n");
  return failures == 0 ? 0 : 1;
}
