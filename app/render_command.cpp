// human render, human export and human bvh: postures from files or BVH frames, rendered to PNG
// or written as meshes, one frame or a sequence.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include "commands.h"
#include "human/digitized.h"
#include "human/io.h"
#include "human/mesh.h"
#include "human/posture.h"
#include "human/shapes.h"
#include "human/subdivision.h"
#include "human/tessellate.h"
#include "human/widgets/frame_renderer.h"
#include "human/widgets/image_compare.h"
#include "human/widgets/mesh_writer.h"
#include "human/widgets/png_output.h"
#include "private_x_server.h"
#include "sequence.h"

namespace human::app {
namespace {

std::string baseName(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

void printNotes(const Sequence& seq, bool quiet) {
  if (quiet) return;
  for (const std::string& n : seq.notes()) std::fprintf(stderr, "human: %s\n", n.c_str());
}

// Output names for each frame; one name needs no {frame}, several do.
std::vector<std::string> outputNames(const std::string& pattern, const Sequence& seq,
                                     const char* option) {
  const auto& frames = seq.frames();
  if (frames.size() > 1 && !hasFrameField(pattern)) {
    throw ParseError(std::string(option) + " " + pattern + ": " + std::to_string(frames.size()) +
                     " frames need a {frame} in the file name (e.g. frame-{frame:04}.png)");
  }
  std::vector<std::string> names;
  for (int f : frames) names.push_back(expandFrame(pattern, f < 0 ? 0 : f));
  return names;
}

std::string diffName(const std::string& output) {
  const std::string stem = output.size() > 4 && output.compare(output.size() - 4, 4, ".png") == 0
                               ? output.substr(0, output.size() - 4)
                               : output;
  return stem + ".diff.png";
}

}  // namespace

int runRender(const RenderArgs& args) {
  Sequence seq(args.postures);
  const std::vector<std::string> outputs = outputNames(args.output, seq, "-o");
  std::optional<std::array<double, 3>> background;
  if (!args.background.empty()) {
    background = human::widgets::parseColour(args.background);
    if (!background) {
      throw ParseError("--background " + args.background +
                       ": expected #rrggbb, r,g,b or white, black, grey, green");
    }
  }

  // Tessellate every frame first: the cameras frame the whole range, so the figure does not
  // jump about, and every input problem shows before the X server starts.
  human::Surfacer surfacer(*human::parseSmoothing(args.smoothing), args.samples);
  double bounds[6] = {1e300, -1e300, 1e300, -1e300, 1e300, -1e300};
  for (size_t k = 0; k < seq.frames().size(); ++k) {
    const human::Mesh& mesh = surfacer.build(seq.pose(k));
    const human::MeshMeasures m = human::measure(mesh);
    if (!m.boundsMin.allFinite() || !m.boundsMax.allFinite()) {
      throw ModelError("frame " + std::to_string(seq.frames()[k]) +
                       " gives a surface that is not finite");
    }
    for (int a = 0; a < 3; ++a) {
      bounds[2 * a] = std::min(bounds[2 * a], m.boundsMin[a]);
      bounds[2 * a + 1] = std::max(bounds[2 * a + 1], m.boundsMax[a]);
    }
  }
  printNotes(seq, args.quiet);

  human::widgets::FrameOptions options;
  options.render.width = args.width;
  options.render.height = args.height;
  options.render.skeleton = args.skeleton;
  options.render.four = args.view == "four";
  if (!options.render.four) options.render.view = *human::widgets::parseView(args.view);
  options.draw = args.draw == "grid"   ? human::widgets::Draw::Grid
                 : args.draw == "both" ? human::widgets::Draw::Both
                                       : human::widgets::Draw::Surface;
  options.background = background;

  std::optional<PrivateXServer> xserver;
  if (PrivateXServer::needed()) xserver.emplace(args.width, args.height, args.verbose);

  human::widgets::FrameRenderer renderer(options);
  renderer.fitCameras(bounds);
  Progress progress(static_cast<int>(outputs.size()), args.quiet, "frames");
  int different = 0;
  for (size_t k = 0; k < outputs.size(); ++k) {
    const human::Body& body = seq.pose(k);
    const human::Mesh& mesh = surfacer.build(body);
    if (options.render.four) {
      // No paths, dates or versions here: the same model must give the same image anywhere.
      std::ostringstream info;
      info << "MODEL  " << (body.name.empty() ? "(unnamed)" : body.name) << "  ("
           << baseName(args.postures.model) << ")";
      if (!seq.describe().empty()) info << "      POSTURE  " << seq.describe();
      info << "      SEGMENTS  " << body.size() << "      PATCHES  " << grouped(surfacer.patches())
           << "      TRIANGLES  " << grouped(static_cast<long long>(mesh.triangles.size()));
      if (surfacer.smoothing() != human::Smoothing::Cardinal) {
        info << "      SMOOTHING  " << human::smoothingName(surfacer.smoothing());
      }
      renderer.setInfoText(info.str());
    }
    renderer.show(body, mesh);
    if (args.timeFrames > 0 && k == 0) {
      const double mean = renderer.renderFrames(args.timeFrames);
      std::fprintf(stderr, "human: mean of %d more frames %.1f ms\n", args.timeFrames, 1e3 * mean);
    }
    const double seconds = renderer.write(outputs[k]);
    if (args.verbose) {
      std::fprintf(stderr, "human: %s: rendered and written in %.1f ms\n", outputs[k].c_str(),
                   1e3 * seconds);
    }
    progress.step();
    if (!args.reference.empty()) {
      const int f = seq.frames()[k] < 0 ? 0 : seq.frames()[k];
      const std::string baseline = expandFrame(args.reference, f);
      const std::string diff = args.diff.empty() ? diffName(outputs[k]) : expandFrame(args.diff, f);
      const auto c = human::widgets::compareImages(outputs[k], baseline, args.threshold, diff);
      if (!c.problem.empty()) {
        ++different;
        std::fprintf(stderr, "human: %s: cannot compare: %s\n", outputs[k].c_str(),
                     c.problem.c_str());
      } else if (!c.same) {
        ++different;
        std::fprintf(stderr, "human: %s differs from %s: error %.4f > threshold %.4f; see %s\n",
                     outputs[k].c_str(), baseline.c_str(), c.error, args.threshold, diff.c_str());
      } else if (!args.quiet && outputs.size() == 1) {
        std::fprintf(stderr, "human: %s matches %s (error %.4f, threshold %.4f)\n",
                     outputs[k].c_str(), baseline.c_str(), c.error, args.threshold);
      }
    }
  }
  if (outputs.size() > 1) progress.finish();
  if (different > 0) {
    std::fprintf(stderr, "human: %d of %zu images differ from their reference\n", different,
                 outputs.size());
    return kDifferent;
  }
  return kOk;
}

int runExport(const ExportArgs& args) {
  if (!human::widgets::isMeshFormat(args.output)) {
    throw human::widgets::OutputError(
        args.output + ": unknown mesh format (known: .obj, .stl, .ply, .vtp, .glb)");
  }
  Sequence seq(args.postures);
  const std::vector<std::string> outputs = outputNames(args.output, seq, "-o");
  human::Surfacer surfacer(*human::parseSmoothing(args.smoothing), args.samples);
  Progress progress(static_cast<int>(outputs.size()), args.quiet, "meshes");
  for (size_t k = 0; k < outputs.size(); ++k) {
    const human::Body& body = seq.pose(k);
    const human::Mesh& mesh = surfacer.build(body);
    for (const auto& p : mesh.positions) {
      if (!p.allFinite()) throw ModelError(outputs[k] + ": the surface is not finite");
    }
    human::widgets::writeMesh(mesh, body, outputs[k]);
    progress.step();
  }
  printNotes(seq, args.quiet);
  if (outputs.size() > 1) progress.finish();
  return kOk;
}

int runDigitized(const DigitizedArgs& args) {
  if (args.read.empty() == args.write.empty()) {
    throw ParseError("human digitized: give --read FILE -o MODEL, or --write FILE");
  }
  if (!args.read.empty() && args.output.empty()) {
    throw ParseError("human digitized --read: say with -o where the new model goes");
  }
  PostureArgs pa;
  pa.model = args.model;
  human::Body body = Sequence(pa).model();
  if (!args.read.empty()) {
    const std::vector<human::DigitizedSegment> entries = human::loadDigitized(args.read);
    const std::vector<human::JointShapes> shapes = human::loadBodyJointShapes(body, args.model);
    human::applyDigitized(body, entries, args.read);
    // Standard shapes would reshape a described segment when the model loads: drop those, and
    // keep the others' paths right from the new model's folder.
    namespace fs = std::filesystem;
    const fs::path from = fs::absolute(args.model).parent_path();
    const fs::path to = fs::absolute(args.output).parent_path();
    std::vector<human::JointShapesRef> kept;
    int dropped = 0;
    for (size_t k = 0; k < body.jointShapes.size() && k < shapes.size(); ++k) {
      bool described = false;
      for (const human::DigitizedSegment& d : entries) {
        described = described || (!d.rings.empty() &&
                                  (d.segment == shapes[k].child || d.segment == shapes[k].parent));
      }
      if (described) {
        ++dropped;
        continue;
      }
      human::JointShapesRef ref = body.jointShapes[k];
      if (fs::path(ref.file).is_relative()) {
        ref.file = fs::weakly_canonical(from / ref.file).lexically_relative(to).string();
      }
      kept.push_back(ref);
    }
    body.jointShapes = kept;
    human::saveBody(body, args.output);
    std::printf("%s: %s read into the model%s\n", args.output.c_str(), args.read.c_str(),
                dropped ? " (the standard shapes of the joints it describes are left out)" : "");
    return kOk;
  }
  std::vector<std::string> dropped;
  human::writeFileKeepingBackup(args.write, human::formatDigitized(body, &dropped));
  if (!dropped.empty()) {
    std::fprintf(stderr,
                 "human: %zu tilted rings were written untilted (the form of thesis 7.3 has no "
                 "tilt), the first: %s\n",
                 dropped.size(), dropped[0].c_str());
  }
  return kOk;
}

int runBvh(const BvhArgs& args) {
  const human::Bvh bvh = human::loadBvh(args.bvh);
  PostureArgs pa;
  pa.model = args.model;
  const Sequence modelOnly(pa);
  human::Body body = modelOnly.model();
  const human::BvhMap map =
      args.map.empty() ? human::defaultBvhMap(bvh, body) : human::loadBvhMap(args.map);
  auto retarget = std::make_unique<human::BvhRetarget>(body, bvh, map);
  if (args.fit) {
    body = retarget->fittedBody();
    retarget = std::make_unique<human::BvhRetarget>(body, bvh, map);
  }
  int joints = 0, endSites = 0;
  for (const auto& j : bvh.joints) (j.endSite ? endSites : joints)++;
  std::printf("%-16s %s\n", "bvh", args.bvh.c_str());
  std::printf("%-16s %d (and %d end sites), %d channels\n", "joints", joints, endSites,
              bvh.channels);
  std::printf("%-16s %d at %.6g s (%.4g frames a second)\n", "frames", bvh.frames, bvh.frameTime,
              1 / bvh.frameTime);
  std::printf("%-16s %s (%s)\n", "map", map.name.empty() ? "(unnamed)" : map.name.c_str(),
              map.source.c_str());
  std::printf("%-16s %.6g m a BVH unit%s\n", "scale", retarget->scale(),
              map.scale ? "" : " (auto: the figure's mapped lengths over the BVH's)");
  std::printf("%-16s %zu of %d segments\n", "mapped", retarget->targets().size(), body.size());
  for (const auto& t : retarget->targets()) {
    std::printf("  %-20s <- %s .. %s\n", body.segment(t.segment).name.c_str(),
                bvh.joints[t.joint].name.c_str(), bvh.joints[t.to].name.c_str());
  }
  if (!args.postureOut.empty()) {
    if (args.frame < 0 || args.frame >= bvh.frames) {
      throw ParseError("--frame " + std::to_string(args.frame) + ": the BVH has frames 0 to " +
                       std::to_string(bvh.frames - 1));
    }
    human::savePosture(retarget->posture(args.frame), args.postureOut);
    std::printf("%-16s frame %d written to %s\n", "posture", args.frame, args.postureOut.c_str());
  }
  if (!args.fitOut.empty()) {
    // The standard shapes were made for the model's own segment lengths (and their paths are
    // relative to its folder): the fitted model goes without them.
    const bool hadShapes = !body.jointShapes.empty();
    body.jointShapes.clear();
    human::saveBody(body, args.fitOut);
    std::printf(
        "%-16s written to %s%s\n", "model", args.fitOut.c_str(),
        hadShapes ? " (without the model's standard shapes, made for its own lengths)" : "");
  }
  if (!args.mapOut.empty()) {
    human::writeFileKeepingBackup(args.mapOut, human::formatBvhMap(map));
    std::printf("%-16s written to %s\n", "map", args.mapOut.c_str());
  }
  return kOk;
}

}  // namespace human::app
