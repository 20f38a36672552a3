#include "human/model_load.h"

#include <cmath>
#include <cstdio>

#include "human/io.h"
#include "human/model_save.h"
#include "human/units.h"

namespace human {
namespace {

constexpr size_t kModelBytes = 16u << 20;  // as loadBody reads

std::string degreesText(double angle) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", degrees(angle));
  return buf;
}

}  // namespace

std::vector<std::string> shapeJoints(Body& body, const std::vector<JointShapes>& shapes,
                                     const std::string& path) {
  std::vector<std::string> notes;
  if (shapes.empty()) return notes;
  for (const ShapeClamp& c : namingFile(path, [&] { return applyJointShapes(body, shapes); })) {
    notes.push_back(path + ": an orientation outside the standard shapes (" +
                    degreesText(c.requested) + " degrees) was shaped as at " +
                    degreesText(c.applied) + " degrees");
  }
  return notes;
}

LoadedModel loadModelWithShapes(const std::string& path, const PoseStep& pose,
                                const FileReader& read) {
  LoadedModel m;
  if (!read) {
    if (const int n = namingFile(path, [&] { return finishInterruptedSave(path); }); n > 0) {
      m.notes.push_back(path + ": finished a save that was interrupted (" + std::to_string(n) +
                        (n == 1 ? " file)" : " files)"));
    }
  }
  m.model = namingFile(path, [&] {
    return read ? parseBody(read(path, kModelBytes, "a model file"), path) : loadBody(path);
  });
  m.shapes = loadBodyJointShapes(m.model, path, read);
  m.body = m.model;
  namingFile(path, [&] {
    if (pose) pose(m.body, m.notes);
    for (std::string& note : shapeJoints(m.body, m.shapes, path)) m.notes.push_back(note);
    m.body.validate();
    return 0;
  });
  return m;
}

}  // namespace human
