// human_save_stress MODEL PATH RUN [shapes]: saves MODEL to PATH over and over (each version
// named "stress RUN.N", with its posture changed), printing N after each save, until killed;
// with RUN "once", saves it once and stops. Without "shapes" the model is saved without its
// standard shapes (their paths are relative to the model's folder). With "shapes", PATH's
// folder holds the model's standard-shape files, and every version inserts or deletes a ring
// of the right thigh, which the knee's standards take too: a model and shape files out of step
// would not load. The test kill_writer.sh kills it at random moments and checks that what is
// on the disk always loads and is a version the writer had finished.
#include <cstdio>
#include <filesystem>
#include <string>

#include "human/document.h"
#include "human/io.h"
#include "human/model_load.h"

namespace {

int withShapes(const std::string& path, const std::string& run) {
  human::LoadedModel m = human::loadModelWithShapes(path);
  human::Body body = m.body;
  std::vector<human::JointShapes> shapes = m.shapes;
  for (long i = 0;; ++i) {
    body.name = "stress " + run + "." + std::to_string(i);
    human::Document doc(body, path, path, shapes);
    human::Editor& e = doc.editor();
    const int thigh = e.body().find("right_thigh");
    e.setPose(e.body().find("right_shank"),
              Eigen::Vector3d(0.01 * static_cast<double>(i % 90), 0, 0));
    const bool done =
        e.body().segment(thigh).rings.size() > 6 ? e.deleteRing(thigh, 2) : e.insertRing(thigh, 1);
    if (!done) {
      std::fprintf(stderr, "human_save_stress: %s\n", e.message().c_str());
      return 1;
    }
    doc.save();
    std::printf("%ld\n", i);
    std::fflush(stdout);
    body = doc.body();
    shapes = doc.jointShapes();
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 && argc != 5) {
    std::fprintf(stderr, "usage: human_save_stress MODEL PATH RUN [shapes]\n");
    return 2;
  }
  if (argc == 5 && std::string(argv[4]) == "shapes") {
    if (std::string(argv[3]) != "once") return withShapes(argv[2], argv[3]);
    // The model and copies of its standard-shape files, side by side in PATH's folder.
    namespace fs = std::filesystem;
    human::Body body = human::loadBody(argv[1]);
    const fs::path from = fs::path(argv[1]).parent_path(), to = fs::path(argv[2]).parent_path();
    for (human::JointShapesRef& r : body.jointShapes) {
      const fs::path name = fs::path(r.file).filename();
      fs::copy_file(from / r.file, to / name, fs::copy_options::overwrite_existing);
      r.file = name.string();
    }
    human::saveBody(body, argv[2]);
    return 0;
  }
  human::Body body = human::loadBody(argv[1]);
  body.jointShapes.clear();
  if (std::string(argv[3]) == "once") {
    human::saveBody(body, argv[2]);
    return 0;
  }
  for (long i = 0;; ++i) {
    body.name = "stress " + std::string(argv[3]) + "." + std::to_string(i);
    body.segment(static_cast<int>(i % body.size())).pose.z() = 1e-3 * static_cast<double>(i % 97);
    human::saveBody(body, argv[2]);
    std::printf("%ld\n", i);
    std::fflush(stdout);
  }
}
