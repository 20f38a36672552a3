// joint_study make-standards DATA_DIR   writes right_knee.shapes.json and right_elbow.shapes.json
// joint_study sweep DATA_DIR [--table FILE] [--check]
//   sweeps the knee (and the elbow) with no interpolation, 3 and 5 standards, prints the table
//   and, with --check, fails unless 5 standards keep the knee's volume within 3 % with no folding
//   and no self-intersection over the whole sweep.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>

#include "human/io.h"
#include "human/shapes.h"
#include "joint_study.h"

using namespace human;
using namespace human::study;

namespace {

const JointSpec kKnee{"right_thigh", "right_shank", 1, {0, 40, 80, 120, 160}};
const JointSpec kElbow{"right_upper_arm", "right_forearm", -1, {0, 40, 80, 120, 150}};

struct Summary {
  double worstVolume = 0, smallestGap = INFINITY;
  bool folding = false;
  long long intersections = 0;
};

// Over the rows up to `maxFlexion` degrees of flexion.
Summary summarise(const std::vector<SweepRow>& rows, double maxFlexion = 1e9) {
  Summary s;
  for (const SweepRow& r : rows) {
    if (r.flexionDeg > maxFlexion + 1e-9) continue;
    s.worstVolume = std::max(s.worstVolume, std::abs(r.volumeRatio - 1));
    s.smallestGap = std::min(s.smallestGap, r.ringGap);
    s.folding = s.folding || r.folding;
    s.intersections += r.intersections;
  }
  return s;
}

std::string cell(const SweepRow& r) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%+.1f %% / %s%.1f mm / %lld", 100 * (r.volumeRatio - 1),
                r.folding ? "fold " : "", 1000 * r.ringGap, r.intersections);
  return buf;
}

int sweepJoint(std::FILE* out, const std::string& dir, const char* model, const char* shapesFile,
               const JointSpec& spec, double maxDeg, bool check, bool full) {
  const Body body = loadBody(dir + "/" + model);
  const JointShapes five = loadJointShapes(dir + "/" + shapesFile);
  const std::vector<double> threeDeg = {spec.standardsDeg.front(), spec.standardsDeg[2],
                                        spec.standardsDeg.back()};
  const JointShapes three = subset(five, spec, threeDeg);
  const auto none = sweep(body, spec, nullptr, maxDeg, 5);
  const auto r3 = sweep(body, spec, &three, maxDeg, 5);
  const auto r5 = sweep(body, spec, &five, maxDeg, 5);
  std::fprintf(out,
               "\n%s (%s): volume change / smallest ring gap / intersecting triangle pairs, "
               "interpolator %s\n\n",
               spec.child.c_str(), model, toString(five.method));
  std::fprintf(out, "| joint angle | no interpolation | 3 standards | 5 standards |\n");
  std::fprintf(out, "|---|---|---|---|\n");
  for (size_t i = 0; i < r5.size(); ++i) {
    if (!full && static_cast<int>(std::lround(r5[i].flexionDeg)) % 20 != 0) continue;
    std::fprintf(out, "| %.0f | %s | %s | %s |\n", 180 - r5[i].flexionDeg, cell(none[i]).c_str(),
                 cell(r3[i]).c_str(), cell(r5[i]).c_str());
  }
  // Every interpolator over the sweep in 5 degree steps, down to 60 degrees and beyond (where
  // the thigh and the calf press against each other).
  const double kDeepFlexion = 120;
  std::fprintf(out,
               "\n| %s, 5 degree steps | 180 to 60 degrees: worst volume change, smallest "
               "ring gap, intersecting pairs | 55 to 20 degrees: the same |\n|---|---|---|\n",
               spec.child.c_str());
  auto part = [&](const std::vector<SweepRow>& rows, bool deep) {
    std::vector<SweepRow> in;
    for (const SweepRow& r : rows) {
      if ((r.flexionDeg > kDeepFlexion + 1e-9) == deep) in.push_back(r);
    }
    const Summary s = summarise(in);
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.1f %%, %s%.1f mm, %lld", 100 * s.worstVolume,
                  s.folding ? "fold " : "", 1000 * s.smallestGap, s.intersections);
    return std::string(buf);
  };
  auto line = [&](const std::string& what, const std::vector<SweepRow>& rows) {
    std::fprintf(out, "| %s | %s | %s |\n", what.c_str(), part(rows, false).c_str(),
                 part(rows, true).c_str());
  };
  line("no interpolation", none);
  for (Interpolator m : {Interpolator::Multilinear, Interpolator::InverseSquare,
                         Interpolator::Cubic, Interpolator::RadialBasis}) {
    for (const JointShapes* base : {&three, &five}) {
      JointShapes js = *base;
      js.method = m;
      js.prepare();
      line(std::to_string(js.standards.size()) + " standards, " + toString(m),
           sweep(body, spec, &js, maxDeg, 5));
    }
  }
  const Summary fiveDefault = summarise(r5);
  if (!check) return 0;
  int failures = 0;
  std::fprintf(stderr,
               "%s, 5 standards, the whole sweep: worst volume change %.1f %%, "
               "smallest ring gap %.1f mm, %s, %lld intersecting pairs\n",
               spec.child.c_str(), 100 * fiveDefault.worstVolume, 1000 * fiveDefault.smallestGap,
               fiveDefault.folding ? "folding" : "no folding", fiveDefault.intersections);
  if (fiveDefault.worstVolume > 0.03) {
    std::fprintf(stderr, "%s: volume changes by %.1f %% with 5 standards (at most 3 %%)\n",
                 spec.child.c_str(), 100 * fiveDefault.worstVolume);
    ++failures;
  }
  if (fiveDefault.folding) {
    std::fprintf(stderr, "%s: rings fold with 5 standards\n", spec.child.c_str());
    ++failures;
  }
  if (fiveDefault.intersections > 0) {
    std::fprintf(stderr, "%s: %lld pairs of triangles intersect with 5 standards\n",
                 spec.child.c_str(), fiveDefault.intersections);
    ++failures;
  }
  // The study must be able to see what it is looking for: without interpolation the closed
  // joint folds (thesis figure 6-4, top).
  const Summary raw = summarise(none);
  if (!raw.folding && raw.intersections == 0) {
    std::fprintf(stderr, "%s: the raw joint neither folds nor intersects; the measures are blind\n",
                 spec.child.c_str());
    ++failures;
  }
  return failures;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: joint_study make-standards|sweep DATA_DIR [--table F] [--check]\n");
    return 2;
  }
  const std::string mode = argv[1], dir = argv[2];
  std::string table;
  bool check = false, full = false;
  for (int i = 3; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--table") && i + 1 < argc)
      table = argv[++i];
    else if (!std::strcmp(argv[i], "--check"))
      check = true;
    else if (!std::strcmp(argv[i], "--full"))
      full = true;
  }
  try {
    if (mode == "make-standards") {
      const Body leg = loadBody(dir + "/leg.json");
      saveJointShapes(makeStandards(leg, kKnee), dir + "/right_knee.shapes.json");
      const Body arm = loadBody(dir + "/arm.json");
      saveJointShapes(makeStandards(arm, kElbow), dir + "/right_elbow.shapes.json");
      std::printf("wrote %s/right_knee.shapes.json and right_elbow.shapes.json\n", dir.c_str());
      return 0;
    }
    if (mode == "try") {
      // joint_study try DATA_DIR knee|elbow: standards made in memory, measured at their own
      // angles and over the sweep with 5 standards (for tuning shapeJoint()).
      const bool knee = argc > 3 && std::string(argv[3]) == "knee";
      const JointSpec& spec = knee ? kKnee : kElbow;
      const Body b = loadBody(dir + (knee ? "/leg.json" : "/arm.json"));
      const JointShapes js = makeStandards(b, spec);
      for (const SweepRow& r : sweep(b, spec, &js, spec.standardsDeg.back(), 5)) {
        for (double d : spec.standardsDeg) {
          if (std::abs(d - r.flexionDeg) < 1e-9) {
            std::printf("standard at %3.0f: %s\n", 180 - r.flexionDeg, cell(r).c_str());
          }
        }
      }
      // Where the worst standard cuts itself: the rings (u) of the triangles, in the region body.
      for (double deg : {spec.standardsDeg[3], spec.standardsDeg[4]}) {
        Body p = b;
        p.segment(p.find(spec.child)).pose.x() = spec.flexionSign * deg * M_PI / 180;
        js.apply(p);
        std::map<std::pair<int, int>, int> where;
        for (const auto& [u, count] : intersectionRings(p, spec)) where[u] += count;
        std::printf("flexion %.0f, intersecting ring bands (a, b): ", deg);
        for (const auto& [u, n] : where) std::printf("(%d,%d)x%d ", u.first, u.second, n);
        std::printf("\n");
      }
      const Summary s = summarise(sweep(b, spec, &js, spec.standardsDeg.back(), 5));
      std::printf("sweep: worst volume %.1f %%, gap %.1f mm, folding %s, pairs %lld\n",
                  100 * s.worstVolume, 1000 * s.smallestGap, s.folding ? "yes" : "no",
                  s.intersections);
      return 0;
    }
    if (mode == "posed") {
      // joint_study posed DATA_DIR knee|elbow FLEXION_DEG OUT.json [--raw]: the limb at that
      // flexion with SHAPE applied (or raw), as a model file for human render.
      if (argc < 6) return 2;
      const bool knee = std::string(argv[3]) == "knee";
      const JointSpec& spec = knee ? kKnee : kElbow;
      Body b = loadBody(dir + (knee ? "/leg.json" : "/arm.json"));
      const JointShapes js =
          loadJointShapes(dir + (knee ? "/right_knee.shapes.json" : "/right_elbow.shapes.json"));
      b.segment(b.find(spec.child)).pose.x() = spec.flexionSign * std::atof(argv[4]) * M_PI / 180;
      bool raw = false;
      for (int i = 6; i < argc; ++i) raw = raw || !std::strcmp(argv[i], "--raw");
      if (!raw) js.apply(b);
      b.jointShapes.clear();
      saveBody(b, argv[5]);
      return 0;
    }
    if (mode != "sweep") {
      std::fprintf(stderr, "joint_study: unknown mode %s\n", mode.c_str());
      return 2;
    }
    std::FILE* out = table.empty() ? stdout : std::fopen(table.c_str(), "w");
    if (!out) {
      std::fprintf(stderr, "joint_study: cannot write %s\n", table.c_str());
      return 2;
    }
    int failures =
        sweepJoint(out, dir, "leg.json", "right_knee.shapes.json", kKnee, 160, check, full);
    failures +=
        sweepJoint(out, dir, "arm.json", "right_elbow.shapes.json", kElbow, 150, false, full);
    if (out != stdout) {
      std::fclose(out);
      std::printf("wrote %s\n", table.c_str());
    }
    return failures == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "joint_study: %s\n", e.what());
    return 2;
  }
}
