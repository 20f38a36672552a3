// Loading a model file the one way every program does: the body, its joints' standard shapes
// and the notes a user should read, validated, with errors naming the file.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "human/body.h"
#include "human/read_file.h"
#include "human/shapes.h"

namespace human {

/// A model as loaded: as its file has it, and posed and shaped (thesis 4.3.3), both validated.
struct LoadedModel {
  Body model;                       ///< as in the file: what a save writes back
  Body body;                        ///< posed by the PoseStep, its joints shaped
  std::vector<JointShapes> shapes;  ///< the standards of the joints that have them
  std::vector<std::string> notes;   ///< "PATH: ..." lines for the user (clamped angles)
};

/// Called after the file is read and before the joints are shaped, to set a posture; it may
/// add notes and throw ModelError (which then gets the file's name in front).
using PoseStep = std::function<void(Body& body, std::vector<std::string>& notes)>;

/// Reads the model file, its standard-shape files, poses the body with `pose` when given,
/// shapes the joints and validates. Throws ParseError ("file:line:column: what") or
/// ModelError naming the file.
/// A save of the model that was interrupted is finished first (model_save.h), with a note.
/// `read`, when given, reads the files instead (for checking a save before it is made).
LoadedModel loadModelWithShapes(const std::string& path, const PoseStep& pose = nullptr,
                                const FileReader& read = nullptr);

/// Shapes each joint that has standards at the body's current posture; returns a note for
/// each orientation outside the standards, in order. ModelErrors name `path`.
std::vector<std::string> shapeJoints(Body& body, const std::vector<JointShapes>& shapes,
                                     const std::string& path);

/// Runs `f`, putting "PATH: " in front of a ModelError that does not name the file yet.
template <typename F>
auto namingFile(const std::string& path, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const ModelError& e) {
    const std::string what = e.what();
    if (what.rfind(path, 0) == 0) throw;
    throw ModelError(path + ": " + what);
  }
}

}  // namespace human
