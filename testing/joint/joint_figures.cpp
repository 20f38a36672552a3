// joint_figures DATA_DIR OUT_DIR: the knee figures of thesis chapter 6 as PNGs (needs an X
// server): figure 6-3 (the knee at 100 degrees) and 6-4 (at 80 degrees), each with no
// interpolation, 3 standards and 5 standards from top to bottom, and figure 6-5 (the five
// standards side by side, 180 to 20 degrees), all seen from the side.
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "human/io.h"
#include "human/shapes.h"
#include "human/tessellate.h"
#include "human/widgets/private_x_server.h"
#include "human/widgets/render.h"
#include "joint_study.h"

using namespace human;

namespace {

const study::JointSpec kKnee{"right_thigh", "right_shank", 1, {0, 40, 80, 120, 160}};

// Appends `part` moved by `offset` to `all`.
void append(Mesh& all, const Mesh& part, const Eigen::Vector3d& offset) {
  const int base = static_cast<int>(all.positions.size());
  for (size_t v = 0; v < part.positions.size(); ++v) {
    all.positions.push_back(part.positions[v] + offset);
    all.normals.push_back(part.normals[v]);
    all.uv.push_back(part.uv[v]);
    all.segment.push_back(part.segment[v]);
    all.chainOfVertex.push_back(part.chainOfVertex[v]);
  }
  for (const auto& t : part.triangles)
    all.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

Mesh legAt(const Body& raw, double flexionDeg, const JointShapes* shapes) {
  Body b = raw;
  b.segment(b.find(kKnee.child)).pose.x() = flexionDeg * M_PI / 180;
  if (shapes) shapes->apply(b);
  // The thigh and shank alone, so that the camera comes close to the knee.
  Tessellator tess(9);
  return tess.build(study::jointRegion(b, b.find(kKnee.parent), b.find(kKnee.child)));
}

void render(const Body& raw, const Mesh& mesh, int w, int h, const std::string& path) {
  widgets::RenderOptions o;
  o.four = false;
  o.view = widgets::View::Side;
  o.width = w;
  o.height = h;
  o.skeleton = false;
  widgets::renderToPng(raw, mesh, o, path);
  std::printf("wrote %s\n", path.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: joint_figures DATA_DIR OUT_DIR\n");
    return 2;
  }
  const std::string data = argv[1], out = argv[2];
  try {
    // Its own Xvfb (-displayfd picks a free display), so that it cannot race with the servers
    // of the tests that run beside it, as `xvfb-run -a` could.
    std::optional<human::widgets::PrivateXServer> xserver;
    if (human::widgets::PrivateXServer::needed()) xserver.emplace(1600, 1200, false);
    const Body leg = loadBody(data + "/leg.json");
    const JointShapes five = loadJointShapes(data + "/right_knee.shapes.json");
    const JointShapes three = study::subset(five, kKnee, {0, 80, 160});
    for (const auto& [name, included] : {std::make_pair("figure_6_3_knee_100", 100.0),
                                         std::make_pair("figure_6_4_knee_80", 80.0)}) {
      Mesh all;
      const JointShapes* rows[] = {nullptr, &three, &five};
      for (int r = 0; r < 3; ++r) {
        append(all, legAt(leg, 180 - included, rows[r]), Eigen::Vector3d(0, 0, -0.6 * r));
      }
      render(leg, all, 500, 900, out + "/" + name + ".png");
    }
    Mesh all;
    const double angles[] = {180, 140, 100, 60, 20};
    for (int i = 0; i < 5; ++i) {
      append(all, legAt(leg, 180 - angles[i], &five), Eigen::Vector3d(0, -0.7 * (4 - i), 0));
    }
    render(leg, all, 1200, 420, out + "/figure_6_5_standards.png");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "joint_figures: %s\n", e.what());
    return 2;
  }
  return 0;
}
