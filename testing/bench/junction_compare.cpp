// The two junction candidates of docs/junctions.md side by side at the End-cut junctions (the
// waist and the neck): the Hermite sleeve of human/joined_surface.h, and a Catmull-Clark
// collar, the limit surface (human/subdivision.h, plain and interpolating) of one chain made
// of the parent's kept rings up to its cut ring followed by the child's from its first kept
// ring on. Both are measured along the two seams the sleeve has with the cardinal tubes:
// distance from the tube's seam point to the candidate, angle between their normals, distance
// of the two seam rings' control points, and the time to make each. Prints a Markdown table.
//   junction_compare [DATA_DIR] [--fine S] [--repeats R] [POSTURE ...]
// POSTURE names files of DATA_DIR/postures/rom without ".json"; "rest" is the unposed figure.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "human/compare.h"
#include "human/io.h"
#include "human/joined_surface.h"
#include "human/posture.h"
#include "human/shapes.h"
#include "human/subdivision.h"
#include "human/surface_checks.h"
#include "human/tessellate.h"

using namespace human;
using Eigen::Vector3d;

namespace {

constexpr int kSeamSamples = 48;  // points along each seam curve
constexpr int kSamples = 9;       // samples per patch edge of the surfaces that are timed

template <class F>
double medianMs(int repeats, F&& f) {
  std::vector<double> t;
  for (int k = 0; k < repeats; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    t.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// A one-chain body with ring k placed in the world as ring `refs[k]` of `body`: one segment a
// ring, each the only child of the one before, carrying the ring's world frame (its segment's
// world transform, tz, tilt and twist) as rest offset and rest rotation; the ring keeps its
// scale and its points.
Body collarBody(const Body& body, const std::vector<Eigen::Isometry3d>& world,
                const std::vector<Chain::RingRef>& refs) {
  Body out;
  out.name = "collar";
  out.tension = body.tension;
  Eigen::Isometry3d previous = Eigen::Isometry3d::Identity();
  for (size_t k = 0; k < refs.size(); ++k) {
    const Ring& src = body.segment(refs[k].segment).rings[refs[k].ring];
    Eigen::Isometry3d frame = world[refs[k].segment];
    frame.translate(Vector3d(0, 0, src.tz));
    frame.rotate(Eigen::AngleAxisd(src.tilt, Vector3d::UnitX()));
    frame.rotate(Eigen::AngleAxisd(src.twist, Vector3d::UnitZ()));
    Segment s;
    s.name = "ring_" + std::to_string(k);
    s.parent = static_cast<int>(k) - 1;
    const Eigen::Isometry3d local = k == 0 ? frame : previous.inverse() * frame;
    if (k == 0) {
      out.root = frame;
    } else {
      // jointRotation is Ry Rx Rz; Eigen's eulerAngles(1, 0, 2) gives (ry, rx, rz) of that.
      const Vector3d e = local.rotation().eulerAngles(1, 0, 2);
      s.restOffset = local.translation();
      s.restRotation = Vector3d(e[1], e[0], e[2]);
    }
    Ring r = src;
    r.tz = r.tilt = r.twist = 0;
    s.rings.push_back(r);
    out.addSegment(s);
    previous = frame;
  }
  return out;
}

// The largest distance between the collar body's control table and the rows of the source
// chains' tables it copies: rounding level when collarBody kept every control point.
double tableDifference(const Body& collar, const Body& body,
                       const std::vector<Eigen::Isometry3d>& world, const JoinPlan& plan,
                       const Junction& j) {
  const ChainTable c = chainTable(collar, collar.chains().front(), collar.worldTransforms());
  const ChainTable p = chainTable(body, plan.chains[j.parentChain], world);
  const ChainTable q = chainTable(body, plan.chains[j.childChain], world);
  const int first = plan.firstRing[j.parentChain], cut = static_cast<int>(j.port.u);
  double worst = 0;
  for (int i = 0; i < c.rings; ++i) {
    const bool fromParent = i <= cut - first;
    const ChainTable& s = fromParent ? p : q;
    const int r = fromParent ? first + i : j.ring + i - (cut - first + 1);
    for (int k = 0; k < c.points; ++k) worst = std::max(worst, (c.at(i, k) - s.at(r, k)).norm());
  }
  return worst;
}

// Ericson's closest point of a triangle, as barycentric weights of its corners.
Vector3d closestWeights(const Vector3d& p, const Vector3d& a, const Vector3d& b,
                        const Vector3d& c) {
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return {1 - v, v, 0};
  }
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return {1 - w, 0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - w, w};
  }
  const double denom = 1 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return {1 - v - w, v, w};
}

// The nearest point of some triangles of a mesh to p: its distance, and the mesh's vertex
// normals interpolated there with the same weights.
struct Nearest {
  double distance = std::numeric_limits<double>::infinity();
  Vector3d normal = Vector3d::Zero();
};

Nearest nearestOnMesh(const Mesh& mesh, const std::vector<int>& triangles, const Vector3d& p) {
  Nearest best;
  for (int t : triangles) {
    const auto& tri = mesh.triangles[t];
    const Vector3d& a = mesh.positions[tri[0]];
    const Vector3d& b = mesh.positions[tri[1]];
    const Vector3d& c = mesh.positions[tri[2]];
    // A sphere round the triangle that is farther than the best so far cannot hold it.
    const double reach = std::max((b - a).norm(), (c - a).norm());
    if ((p - a).norm() - reach > best.distance) continue;
    const Vector3d w = closestWeights(p, a, b, c);
    const double d = (p - (w[0] * a + w[1] * b + w[2] * c)).norm();
    if (d < best.distance) {
      best.distance = d;
      best.normal =
          (w[0] * mesh.normals[tri[0]] + w[1] * mesh.normals[tri[1]] + w[2] * mesh.normals[tri[2]])
              .normalized();
    }
  }
  return best;
}

double angleDeg(const Vector3d& a, const Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / M_PI;
}

// One seam point of a cardinal tube: its patch sample and outward normal.
struct SeamPoint {
  PatchSample sample;
  Vector3d normal;
};

// Ring curve u of a chain's cardinal tube sampled kSeamSamples times, from v = phase on.
std::vector<SeamPoint> ringCurve(const Body& body, const std::vector<Eigen::Isometry3d>& world,
                                 const Chain& chain, double u, double phase) {
  const ChainSurface tube(body, chain, world);
  std::vector<SeamPoint> out;
  for (int k = 0; k < kSeamSamples; ++k) {
    const PatchSample x = tube.at(u, phase + tube.points() * static_cast<double>(k) / kSeamSamples);
    out.push_back({x, tube.normal(x)});
  }
  return out;
}

// Both seams of an End-cut junction pushed `away` rings into their tubes (0: the seams):
// [0] on the parent from its cut ring, [1] on the child from its first kept ring; the k-th
// point of each is at the sleeve's s = k / kSeamSamples when away is 0.
std::vector<SeamPoint> seam(const Body& body, const std::vector<Eigen::Isometry3d>& world,
                            const JoinPlan& plan, const Junction& j, int side, int away = 0) {
  if (side == 0) {
    return ringCurve(body, world, plan.chains[j.parentChain], j.port.u - away, j.port.phase);
  }
  return ringCurve(body, world, plan.chains[j.childChain], j.ring + away, 0);
}

// The control points of the two seam rings, in the world.
std::vector<Vector3d> seamControlPoints(const Body& body,
                                        const std::vector<Eigen::Isometry3d>& world,
                                        const JoinPlan& plan, const Junction& j) {
  std::vector<Vector3d> out;
  const Chain::RingRef refs[2] = {plan.chains[j.parentChain].rings[static_cast<int>(j.port.u)],
                                  plan.chains[j.childChain].rings[j.ring]};
  for (const Chain::RingRef& r : refs) {
    const Ring& ring = body.segment(r.segment).rings[r.ring];
    for (size_t k = 0; k < ring.points.size(); ++k) {
      out.push_back(world[r.segment] * ring.point(static_cast<int>(k)));
    }
  }
  return out;
}

// One row of the table: the worst gap and angle on the parent's and the child's seam, the
// worst control-point distance, and times (ms; first build and again, negative when none).
struct Measure {
  double gap[2] = {0, 0}, angle[2] = {0, 0};
  double control = 0;
  std::string time = "-";
};

// The mesh measure: each seam point to the nearest point of the triangles, and the normal
// there against the tube's.
void measureOnMesh(const Mesh& mesh, const std::vector<int>& triangles,
                   const std::vector<SeamPoint> seams[2], Measure& m) {
  for (int side = 0; side < 2; ++side) {
    for (const SeamPoint& p : seams[side]) {
      const Nearest q = nearestOnMesh(mesh, triangles, p.sample.position);
      m.gap[side] = std::max(m.gap[side], q.distance);
      m.angle[side] = std::max(m.angle[side], angleDeg(p.normal, q.normal));
    }
  }
}

double controlDistance(const Mesh& mesh, const std::vector<Vector3d>& points) {
  const TriangleDistance tree(mesh);
  double worst = 0;
  for (const Vector3d& p : points) worst = std::max(worst, tree.distance(p));
  return worst;
}

std::vector<int> allTriangles(const Mesh& mesh) {
  std::vector<int> t(mesh.triangles.size());
  for (size_t k = 0; k < t.size(); ++k) t[k] = static_cast<int>(k);
  return t;
}

// The sleeve measured on its own parameters: the seam point of the tube against the sleeve at
// the same s (t = 0 on the parent, 1 on the child), positions and analytic normals.
Measure sleeveAnalytic(const Body& body, const std::vector<Eigen::Isometry3d>& world,
                       const JoinPlan& plan, const Junction& j,
                       const std::vector<SeamPoint> seams[2]) {
  Measure m;
  for (int side = 0; side < 2; ++side) {
    for (int k = 0; k < kSeamSamples; ++k) {
      const double s = static_cast<double>(k) / kSeamSamples;
      const PatchSample x = evaluateSleeve(body, world, plan, j, s, side);
      const PatchSample& t = seams[side][k].sample;
      m.gap[side] = std::max(m.gap[side], (x.position - t.position).norm());
      m.angle[side] = std::max(m.angle[side], normalAngleDeg(t, x));
    }
  }
  return m;
}

// Time to evaluate one sleeve at the joined surface's samples (columns around, rows across)
// through the public evaluateSleeve, which makes both tubes' tables again on every call; and
// the time of making those tables as often, so that the difference is the sleeve's own.
std::string sleeveTime(const Body& body, const std::vector<Eigen::Isometry3d>& world,
                       const JoinPlan& plan, const Junction& j, int repeats) {
  const Chain::RingRef ref = plan.chains[j.childChain].rings[j.ring];
  const int columns =
      static_cast<int>(body.segment(ref.segment).rings[ref.ring].points.size()) * (kSamples - 1);
  const int rows = JoinOptions{}.sleeveRows + 1;
  double sink = 0;
  const double total = medianMs(repeats, [&] {
    for (int c = 0; c < columns; ++c) {
      for (int r = 0; r < rows; ++r) {
        sink += evaluateSleeve(body, world, plan, j, static_cast<double>(c) / columns,
                               static_cast<double>(r) / (rows - 1))
                    .position.x();
      }
    }
  });
  const double tables = medianMs(repeats, [&] {
    for (int k = 0; k < columns * rows; ++k) {
      const ChainSurface a(body, plan.chains[j.parentChain], world);
      const ChainSurface b(body, plan.chains[j.childChain], world);
      sink += a.at(0, 0).position.x() + b.at(0, 0).position.x();
    }
  });
  if (!std::isfinite(sink)) std::fprintf(stderr, "non-finite sleeve point\n");
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.3f (%.3f without the tables), %d points", total, total - tables,
                columns * rows);
  return buf;
}

struct Row {
  std::string candidate, junction, posture;
  Measure m;
};

// The collar of junction j: the parent's kept rings up to its cut, then the child's from its
// first kept ring to its last.
std::vector<Chain::RingRef> collarRings(const JoinPlan& plan, const Junction& j) {
  const Chain& p = plan.chains[j.parentChain];
  const Chain& c = plan.chains[j.childChain];
  std::vector<Chain::RingRef> refs(p.rings.begin() + plan.firstRing[j.parentChain],
                                   p.rings.begin() + static_cast<int>(j.port.u) + 1);
  refs.insert(refs.end(), c.rings.begin() + j.ring,
              c.rings.begin() + plan.lastRing[j.childChain] + 1);
  return refs;
}

// The Catmull-Clark collar, plain or interpolating: measured on its limit mesh made with `fine`
// samples a patch edge, timed with kSamples (a new surface each time: topology, and for the
// interpolating one its factorisation, included; then the same surface built again).
// `inside` are ring curves two rings into the tubes, measured the same way for the note.
Measure collarMeasure(const Body& collar, bool interpolating, int fine, int repeats,
                      const std::vector<SeamPoint> seams[2], const std::vector<SeamPoint> inside[2],
                      const std::vector<Vector3d>& controls, std::string& note) {
  Measure m, away;
  SubdivisionSurface cc(fine, interpolating);
  const Mesh& mesh = cc.build(collar);
  measureOnMesh(mesh, allTriangles(mesh), seams, m);
  measureOnMesh(mesh, allTriangles(mesh), inside, away);
  m.control = controlDistance(mesh, controls);
  char buf[240];
  std::snprintf(buf, sizeof buf,
                "%d cage vertices, %d faces, largest residual %.2g mm; two rings into the "
                "tubes: gap %.2g / %.2g mm, normals %.2g / %.2g deg",
                cc.stats().cageVertices, cc.stats().cageFaces, cc.stats().maxResidual * 1000,
                away.gap[0] * 1000, away.gap[1] * 1000, away.angle[0], away.angle[1]);
  note = buf;
  const double first = medianMs(repeats, [&] {
    SubdivisionSurface s(kSamples, interpolating);
    s.build(collar);
  });
  SubdivisionSurface again(kSamples, interpolating);
  again.build(collar);
  const double more = medianMs(repeats, [&] { again.build(collar); });
  std::snprintf(buf, sizeof buf, "%.3f first, %.3f again, %zu points", first, more,
                again.mesh().positions.size());
  m.time = buf;
  return m;
}

// The collar's mesh measure on the sleeve's triangles of a surface made with more samples
// (whose plan must cut where the timed one does); false when it does not.
bool sleeveOnMesh(const Body& body, const JoinedSurface& fine, const Junction& j,
                  const std::vector<SeamPoint> seams[2], const std::vector<Vector3d>& controls,
                  Measure& m) {
  for (size_t fi = 0; fi < fine.plan.junctions.size(); ++fi) {
    const Junction& f = fine.plan.junctions[fi];
    if (f.childChain != j.childChain) continue;
    if (f.ring != j.ring || f.port.kind != j.port.kind || f.port.u != j.port.u) {
      std::printf("  with more samples the plan differs: %s\n",
                  describeJunction(body, fine.plan, f).c_str());
      return false;
    }
    std::vector<int> tris;
    for (size_t t = 0; t < fine.mesh.triangles.size(); ++t) {
      if (fine.triangleJunction[t] == static_cast<int>(fi) && fine.triangleKind[t] == 2) {
        tris.push_back(static_cast<int>(t));
      }
    }
    measureOnMesh(fine.mesh, tris, seams, m);
    m.control = controlDistance(fine.mesh, controls);
    return true;
  }
  return false;
}

// The mesh measure's own floor: the seam points to the cardinal tubes' own triangles, made
// with `samples` whose vertices do not all fall on the seam points.
void printMeasureFloor(const Body& body, const Junction& j, const std::vector<SeamPoint> seams[2],
                       int samples) {
  Tessellator tess(samples);
  const Mesh& tubes = tess.build(body);
  Measure floor;
  for (int side = 0; side < 2; ++side) {
    const int chain = side == 0 ? j.parentChain : j.childChain;
    std::vector<int> tris;
    for (size_t t = 0; t < tubes.triangles.size(); ++t) {
      if (tubes.chainOfVertex[tubes.triangles[t][0]] == chain) tris.push_back(static_cast<int>(t));
    }
    std::vector<SeamPoint> one[2];
    one[side] = seams[side];
    measureOnMesh(tubes, tris, one, floor);
  }
  std::printf(
      "  the mesh measure on the tubes themselves (%d samples): gap %.2g / %.2g mm, "
      "normals %.2g / %.2g deg\n",
      samples, floor.gap[0] * 1000, floor.gap[1] * 1000, floor.angle[0], floor.angle[1]);
}

// Every candidate at every End-cut junction of one posture.
void comparePosture(const Body& body, const std::string& posture, int fine, int repeats,
                    std::vector<Row>& rows) {
  const std::vector<Eigen::Isometry3d> world = body.worldTransforms();
  const JoinedSurface joined = joinedSurface(body);
  JoinOptions fo;
  fo.samples = fine;
  const JoinedSurface fineJoined = joinedSurface(body, fo);
  const JoinPlan& plan = joined.plan;
  for (const Junction& j : plan.junctions) {
    if (j.port.kind != JunctionPort::End) continue;
    const std::string name = body.segment(plan.chains[j.parentChain].segments.back()).name + " / " +
                             body.segment(plan.chains[j.childChain].segments.front()).name;
    std::printf("%s, %s: %s\n", posture.c_str(), name.c_str(),
                describeJunction(body, plan, j).c_str());
    const std::vector<SeamPoint> seams[2] = {seam(body, world, plan, j, 0),
                                             seam(body, world, plan, j, 1)};
    const std::vector<SeamPoint> inside[2] = {seam(body, world, plan, j, 0, 2),
                                              seam(body, world, plan, j, 1, 2)};
    const std::vector<Vector3d> controls = seamControlPoints(body, world, plan, j);

    Measure sa = sleeveAnalytic(body, world, plan, j, seams);
    sa.control = controlDistance(joined.mesh, controls);
    sa.time = sleeveTime(body, world, plan, j, repeats);
    rows.push_back({"sleeve, analytic", name, posture, sa});
    Measure sm;
    if (sleeveOnMesh(body, fineJoined, j, seams, controls, sm)) {
      rows.push_back({"sleeve, mesh measure", name, posture, sm});
    }
    printMeasureFloor(body, j, seams, fine - 4);

    const std::vector<Chain::RingRef> refs = collarRings(plan, j);
    const Body collar = collarBody(body, world, refs);
    std::printf("  collar: %zu rings, its control table differs from the tubes' by %.2g mm\n",
                refs.size(), tableDifference(collar, body, world, plan, j) * 1000);
    for (const bool interpolating : {false, true}) {
      std::string note;
      const Measure cm =
          collarMeasure(collar, interpolating, fine, repeats, seams, inside, controls, note);
      const char* label = interpolating ? "CC collar, interpolating" : "CC collar";
      std::printf("  %s: %s\n", label, note.c_str());
      rows.push_back({label, name, posture, cm});
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = HUMAN_DATA_DIR;
  int fine = 33, repeats = 21;
  std::vector<std::string> postures;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--fine") && i + 1 < argc) {
      fine = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc) {
      repeats = std::max(1, std::atoi(argv[++i]));
    } else if (std::strchr(argv[i], '/')) {
      data = argv[i];
    } else {
      postures.push_back(argv[i]);
    }
  }
  if (fine < 6 || fine > 65) {
    std::fprintf(stderr, "--fine must be 6..65 (the tubes' check uses fine - 4)\n");
    return 2;
  }
  if (postures.empty()) {
    postures = {"rest", "trunk_flexion_035", "trunk_twist_035", "neck_turn_090"};
  }
  try {
    const std::string modelPath = data + "/default.json";
    const Body model = loadBody(modelPath);
    const std::vector<JointShapes> shapes = loadBodyJointShapes(model, modelPath);
    std::vector<Row> rows;
    for (const std::string& p : postures) {
      Body body = model;
      if (p != "rest") {
        std::vector<std::string> warnings;
        applyPosture(body, loadPosture(data + "/postures/rom/" + p + ".json"), &warnings);
        for (const std::string& w : warnings) std::fprintf(stderr, "%s\n", w.c_str());
      }
      applyJointShapes(body, shapes);
      comparePosture(body, p, fine, repeats, rows);
    }
    std::printf(
        "\n| candidate | junction | posture | max seam gap mm (parent / child) | "
        "max seam normal angle deg (parent / child) | control-point distance mm | time ms |\n"
        "|---|---|---|---|---|---|---|\n");
    for (const Row& r : rows) {
      std::printf("| %s | %s | %s | %.2g / %.2g | %.2g / %.2g | %.2g | %s |\n", r.candidate.c_str(),
                  r.junction.c_str(), r.posture.c_str(), r.m.gap[0] * 1000, r.m.gap[1] * 1000,
                  r.m.angle[0], r.m.angle[1], r.m.control * 1000, r.m.time.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
