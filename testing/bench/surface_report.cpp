// The surface checks over the range-of-motion set: the default figure with its standard shapes,
// posed by every file of data/postures/rom and by every tenth frame of data/motion/walk_cmu.bvh,
// tessellated and checked; one Markdown table row per posture, the volume against rest, and
// the time the checks take on the full figure.
// With --joined, the one closed surface of human/joined_surface.h instead of the seven tubes.
//   surface_report [DATA_DIR] [--samples S] [--no-bvh] [--joined] [--only NAME]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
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

namespace {

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// The segments with the most crossing pairs, "name:count", for finding the fault.
std::string worstSegments(const SurfaceReport& r, const Body& body) {
  std::vector<int> order(r.segments.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return r.segments[a].selfIntersections > r.segments[b].selfIntersections;
  });
  std::string out;
  for (size_t k = 0; k < order.size() && k < 3; ++k) {
    if (r.segments[order[k]].selfIntersections == 0) break;
    out += (k ? " " : "") + body.segment(order[k]).name + ":" +
           std::to_string(r.segments[order[k]].selfIntersections);
  }
  return out.empty() ? "-" : out;
}

struct Row {
  std::string name;
  SurfaceReport report;
  std::string worst;
};

void printRow(const Row& row, double restVolume) {
  const SurfaceReport& r = row.report;
  std::printf("| %s | %d | %lld | %lld | %lld (%lld) | %.2g | %.2g | %.3f | %+.2f | %s |\n",
              row.name.c_str(), r.components, static_cast<long long>(r.boundaryEdges),
              static_cast<long long>(r.nonManifoldEdges),
              static_cast<long long>(r.selfIntersections),
              static_cast<long long>(r.intersectionsWithinChains), r.seamNormalJumpDeg,
              r.controlPointDistance * 1000, r.volume * 1000,
              100 * (r.volume - restVolume) / restVolume, row.worst.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = HUMAN_DATA_DIR;
  int samples = 9;
  bool bvh = true, joined = false;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--joined")) {
      joined = true;
    } else if (!std::strcmp(argv[i], "--only") && i + 1 < argc) {
      only = argv[++i];
    } else if (!std::strcmp(argv[i], "--samples") && i + 1 < argc) {
      samples = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--no-bvh")) {
      bvh = false;
    } else {
      data = argv[i];
    }
  }
  try {
    const std::string modelPath = data + "/default.json";
    const Body model = loadBody(modelPath);
    const std::vector<JointShapes> shapes = loadBodyJointShapes(model, modelPath);
    Tessellator tess(samples);

    const auto check = [&](Body body, const std::string& name) {
      applyJointShapes(body, shapes);
      Row row;
      row.name = name;
      if (joined) {
        JoinOptions o;
        o.samples = samples;
        const JoinedSurface j = joinedSurface(body, o);
        SurfaceCheckOptions co;
        if (!only.empty()) co.pairsKept = 1u << 30;
        row.report = checkJoinedSurface(body, j, co);
        if (!only.empty()) {
          // Which parts the crossing triangles belong to: tube, hole border or sleeve.
          std::map<std::string, int> parts;
          const char* kinds[] = {"tube", "border", "sleeve"};
          auto part = [&](int t) {
            const int k = j.triangleKind[t], jn = j.triangleJunction[t];
            const std::string seg = body.segment(j.mesh.segment[j.mesh.triangles[t][0]]).name;
            return std::string(kinds[k]) +
                   (jn >= 0 ? "(" +
                                  body.segment(j.plan.chains[j.plan.junctions[jn].childChain]
                                                   .segments.front())
                                      .name +
                                  ")"
                            : "") +
                   ":" + seg;
          };
          for (const IntersectingPair& p : row.report.pairs) {
            const std::string a = part(p.a), b = part(p.b);
            ++parts[std::min(a, b) + " x " + std::max(a, b)];
          }
          for (const auto& [k, v] : parts) std::printf("  %s: %d\n", k.c_str(), v);
        }
        for (const std::string& p : j.plan.problems) row.worst += "not joined: " + p + "; ";
      } else {
        row.report = checkSurface(body, tess.build(body));
      }
      row.worst += worstSegments(row.report, body);
      if (!only.empty()) {
        // Which segments the crossing pairs join, for finding the fault.
        std::map<std::string, int> pairs;
        for (const IntersectingPair& p : row.report.pairs) {
          const std::string a = p.segmentA >= 0 ? body.segment(p.segmentA).name : "?";
          const std::string b = p.segmentB >= 0 ? body.segment(p.segmentB).name : "?";
          ++pairs[std::min(a, b) + " x " + std::max(a, b)];
        }
        for (const auto& [k, v] : pairs) std::printf("  %s: %d\n", k.c_str(), v);
      }
      return row;
    };

    // Timings on the figure at rest (best of five).
    Body rest = model;
    applyJointShapes(rest, shapes);
    const Mesh& restMesh = tess.build(rest);
    double pairTime = 1e9, allTime = 1e9;
    for (int k = 0; k < 5; ++k) {
      auto t0 = std::chrono::steady_clock::now();
      const auto pairs = selfIntersectingPairs(restMesh);
      pairTime = std::min(pairTime, seconds(t0));
      t0 = std::chrono::steady_clock::now();
      const SurfaceReport r = checkSurface(rest, restMesh);
      allTime = std::min(allTime, seconds(t0));
    }
    std::printf("figure at rest: %zu vertices, %zu triangles (%d x %d samples a patch)\n",
                restMesh.positions.size(), restMesh.triangles.size(), samples, samples);
    std::printf("self-intersection check %.3f s, all checks %.3f s (best of 5)\n\n", pairTime,
                allTime);

    std::vector<Row> rows;
    rows.push_back(check(model, "rest"));
    if (!only.empty() && only != "rest") rows.clear();
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(data + "/postures/rom")) {
      if (e.path().extension() == ".json" && (only.empty() || e.path().stem() == only)) {
        files.push_back(e.path().string());
      }
    }
    std::sort(files.begin(), files.end());
    for (const std::string& f : files) {
      Body body = model;
      std::vector<std::string> warnings;
      applyPosture(body, loadPosture(f), &warnings);
      for (const std::string& w : warnings) std::fprintf(stderr, "%s\n", w.c_str());
      rows.push_back(check(body, std::filesystem::path(f).stem().string()));
    }
    if (bvh) {
      const Bvh motion = loadBvh(data + "/motion/walk_cmu.bvh");
      const BvhRetarget retarget(model, motion, defaultBvhMap(motion, model));
      for (int f = 0; f < motion.frames; f += 10) {
        Body body = model;
        applyPosture(body, retarget.posture(f));
        const std::string name = "walk_cmu frame " + std::to_string(f);
        if (only.empty() || only == name) rows.push_back(check(body, name));
      }
    }
    std::printf(
        "| posture | components | boundaryEdges | nonManifoldEdges | "
        "selfIntersections (within chains) | seamNormalJumpDeg | "
        "controlPointDistance mm | volume L | volume vs rest %% | most crossings |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    for (const Row& row : rows) printRow(row, rows.front().report.volume);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
