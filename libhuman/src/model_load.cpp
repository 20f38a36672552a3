#include "human/model_load.h"

#include <cmath>
#include <cstdio>

#include "human/io.h"
#include "human/units.h"

namespace human {
namespace {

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

LoadedModel loadModelWithShapes(const std::string& path, const PoseStep& pose) {
  LoadedModel m;
  m.model = namingFile(path, [&] { return loadBody(path); });
  m.shapes = loadBodyJointShapes(m.model, path);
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
