#include "human/document.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "human/io.h"
#include "human/units.h"

namespace human {
namespace {

std::string fileName(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

// "rx 80, parent_rz -10": a key as the status strip shows it (whole degrees where they are).
std::string keyText(const JointShapes& js, const Eigen::VectorXd& key) {
  std::string o;
  for (int i = 0; i < key.size(); ++i) {
    char b[64];
    std::snprintf(b, sizeof b, "%s%s %.6g", i ? ", " : "", toString(js.parameters[i]),
                  degrees(key[i]) + 0.0);
    o += b;
  }
  return o;
}

// The mirror image of a state is its own inverse (x and twist negated, points reversed), so
// mirroring a mirrored joint's rings gives the state in the terms of the joint's file.
std::vector<double> stateInFileTerms(const Body& body, const JointShapes& js) {
  const std::vector<int> segs = js.segmentsIn(body);
  std::vector<double> state = shapeStateOf(body, segs);
  if (!js.mirrored) return state;
  Body image = body;
  setShapeState(image, segs, state, true);
  return shapeStateOf(image, segs);
}

}  // namespace

Document::Document(Body body, std::string path, std::string sourcePath,
                   std::vector<JointShapes> jointShapes)
    : editor_(std::move(body)),
      path_(std::move(path)),
      source_(std::move(sourcePath)),
      shapes_(std::move(jointShapes)) {
  if (!shapes_.empty()) editor_.setShapeHook(jointShapesHook(shapes_));
  savedRevision_ = editor_.revision();
  // The model's references name the files, in the order loadBodyJointShapes() reads them.
  const std::vector<JointShapesRef>& refs = this->body().jointShapes;
  const std::string& model = this->sourcePath();
  const std::string dir = std::filesystem::path(model).parent_path().string();
  files_.assign(shapes_.size(), "");
  for (size_t j = 0; j < shapes_.size() && refs.size() == shapes_.size(); ++j) {
    const JointShapesRef& ref = refs[j];
    if (model.empty() || (!ref.joint.empty() && ref.joint != shapes_[j].child)) continue;
    const std::filesystem::path file(ref.file);
    files_[j] =
        file.is_absolute() || dir.empty() ? ref.file : (std::filesystem::path(dir) / file).string();
  }
}

void Document::save() {
  if (path_.empty()) throw std::runtime_error("no file to save to");
  saveCopy(path_);
  savedRevision_ = editor_.revision();
}

void Document::saveCopy(const std::string& path) const {
  saveBody(relocatedModel(body(), sourcePath().empty() ? path : sourcePath(), path), path);
}

std::vector<bool> Document::readableSlots(const std::string& dir, SlotKind kind, int count) {
  std::vector<bool> readable(static_cast<size_t>(std::max(0, count)), false);
  for (int k = 0; k < count; ++k) readable[k] = slotReadable(slotPath(dir, kind, k));
  return readable;
}

std::vector<bool> Document::readableSlots(const std::string& dir, SlotKind kind, int count,
                                          int segment) const {
  std::vector<bool> readable = readableSlots(dir, kind, count);
  const int j = kind == SlotKind::Shape ? standardsJoint(segment) : -1;
  if (j < 0) return readable;
  // Past the standards an old shape-N.json still loads (loadSlot says so).
  const size_t n = shapes_[j].standards.size();
  for (size_t k = 0; k < readable.size(); ++k) readable[k] = k < n || readable[k];
  return readable;
}

int Document::standardsJoint(int segment) const {
  if (segment < 0 || segment >= body().size()) return -1;
  const std::string& name = body().segment(segment).name;
  for (size_t j = 0; j < shapes_.size(); ++j) {
    if (shapes_[j].child == name) return static_cast<int>(j);
  }
  for (size_t j = 0; j < shapes_.size(); ++j) {
    if (shapes_[j].parent == name) return static_cast<int>(j);
  }
  return -1;
}

std::string Document::jointLabel(int j) const {
  const JointShapes& js = shapes_[j];
  if (files_[j].empty()) return js.child;
  std::string stem = fileName(files_[j]);
  stem = stem.substr(0, stem.find('.'));
  for (char& c : stem) c = c == '_' ? ' ' : c;
  // One file serves both sides: the left knee reads right_knee.shapes.json mirrored.
  for (const auto& [side, other] : {std::pair<std::string, std::string>{"right", "left"},
                                    std::pair<std::string, std::string>{"left", "right"}}) {
    const size_t at = stem.find(side);
    if (at != std::string::npos && js.child.find(other) != std::string::npos &&
        js.child.find(side) == std::string::npos) {
      return stem.replace(at, side.size(), other);
    }
  }
  return stem;
}

std::string Document::slotLabel(const std::string& dir, SlotKind kind, int k, int segment) const {
  const int j = kind == SlotKind::Shape ? standardsJoint(segment) : -1;
  const std::string file = fileName(slotPath(dir, kind, k));
  if (j < 0) return file;
  const JointShapes& js = shapes_[j];
  const int n = static_cast<int>(js.standards.size());
  const std::string joint = jointLabel(j) + ": ";
  if (k < n) {
    return joint + "standard " + std::to_string(k + 1) + " of " + std::to_string(n) + ", key " +
           keyText(js, js.standards[k].key);
  }
  if (slotReadable(slotPath(dir, kind, k))) return joint + file + " (an old slot file)";
  if (k > n)
    return joint + std::to_string(n) + " standards: slot " + std::to_string(n) + " adds one";
  try {
    const Eigen::VectorXd key = js.orientationOf(body());
    for (int i = 0; i < n; ++i) {
      if (js.standards[i].key == key) {
        return joint + "free: a save replaces standard " + std::to_string(i + 1) + " (same key " +
               keyText(js, key) + ")";
      }
    }
    return joint + "free: a save adds a standard at " + keyText(js, key);
  } catch (const ModelError&) {
    return joint + "free";
  }
}

SlotResult Document::loadSlot(const std::string& dir, SlotKind kind, int k, int segment) {
  const int j = kind == SlotKind::Shape ? standardsJoint(segment) : -1;
  if (j >= 0 && k >= 0 && k < static_cast<int>(shapes_[j].standards.size())) {
    return loadStandard(j, k);
  }
  const std::string path = slotPath(dir, kind, k);
  if (!slotReadable(path)) {
    return {false, "slot " + std::to_string(k) + " is empty (X): nothing to load"};
  }
  try {
    const std::string text = readSlotFile(path);
    bool ok;
    std::string notice;
    if (kind == SlotKind::Posture) {
      const PostureSlot p = parsePostureSlot(text, path);
      editor_.applyPosture(p.poses, p.setsRoot ? p.root : body().root);
      ok = editor_.message().empty();
      notice = p.notice;
    } else {
      ok = editor_.applyRings(parseShapeSlot(text, path).rings);
      if (j >= 0) {
        notice = fileName(path) +
                 ": an old shape slot file; it loads as before, and a save into"
                 " slot " +
                 std::to_string(shapes_[j].standards.size()) + " makes it a standard";
      }
    }
    if (!ok) return {false, "not loaded: " + editor_.message()};
    if (!notice.empty() && !toldOldSlot_) {
      toldOldSlot_ = true;
      return {true, notice};
    }
    return {true, "loaded " + fileName(path)};
  } catch (const std::exception& e) {
    return {false, std::string("not loaded: ") + e.what()};
  }
}

SlotResult Document::saveSlot(const std::string& dir, SlotKind kind, int k, int segment) {
  const bool posture = kind == SlotKind::Posture;
  if (!posture && (segment < 0 || segment >= body().size())) {
    return {false, "SHAPE I/O: pick the joint's child segment first"};
  }
  if (const int j = posture ? -1 : standardsJoint(segment); j >= 0) return saveStandard(j, k);
  const std::string path = slotPath(dir, kind, k);
  try {
    if (!dir.empty()) std::filesystem::create_directories(dir);
    const std::string text =
        posture ? formatPostureSlot(postureOf(body())) : formatShapeSlot(shapeOf(body(), segment));
    writeFileAtomically(path, text);
    return {true, "saved " + fileName(path)};
  } catch (const std::exception& e) {
    return {false, std::string("not saved: ") + e.what()};
  }
}

// --- SHAPE I/O at a joint with standard shapes ----------------------------------------------

SlotResult Document::loadStandard(int j, int k) {
  const JointShapes& js = shapes_[j];
  const StandardShape& st = js.standards[k];
  try {
    const std::vector<int> segs = js.segmentsIn(body());  // parent, child
    Body shaped = body();
    setShapeState(shaped, segs, st.state, js.mirrored);
    // The key in posture terms: a mirror image turns the other way about y and z.
    const double flip = js.mirrored ? -1 : 1;
    Eigen::Vector3d child = body().segment(segs[1]).pose, parent = body().segment(segs[0]).pose;
    for (size_t i = 0; i < js.parameters.size(); ++i) {
      switch (js.parameters[i]) {
        case ShapeParameter::ChildRx:
          child.x() = st.key[i];
          break;
        case ShapeParameter::ChildRy:
          child.y() = flip * st.key[i];
          break;
        case ShapeParameter::ChildRz:
          child.z() = flip * st.key[i];
          break;
        case ShapeParameter::ParentRz:
          parent.z() = flip * st.key[i];
          break;
      }
    }
    editor_.begin("load " + jointLabel(j) + " standard " + std::to_string(k + 1));
    bool clamped = editor_.setPose(segs[0], parent).clamped();
    clamped = editor_.setPose(segs[1], child).clamped() || clamped;
    // SHAPE has just reshaped the joint at the key; the standard's own rings make it exact.
    if (!editor_.applyRings({{body().segment(segs[0]).name, shaped.segment(segs[0]).rings},
                             {body().segment(segs[1]).name, shaped.segment(segs[1]).rings}})) {
      const std::string why = editor_.message();
      editor_.cancel();
      return {false, "not loaded: " + why};
    }
    editor_.end();
    return {true, "loaded standard " + std::to_string(k + 1) + ", posed at " + keyText(js, st.key) +
                      (clamped ? " (clamped to the joint limits)" : "")};
  } catch (const ModelError& e) {
    return {false, std::string("not loaded: ") + e.what()};
  }
}

SlotResult Document::saveStandard(int j, int k) {
  const std::string& file = files_[j];
  const std::string joint = jointLabel(j);
  if (file.empty()) {
    return {false, "not saved: the model has no file, so " + joint +
                       "'s standard-shape file is not known"};
  }
  JointShapes next = shapes_[j];
  const int n = static_cast<int>(next.standards.size());
  if (k > n) {
    return {false, "not saved: " + joint + " has " + std::to_string(n) + " standards; slot " +
                       std::to_string(n) + " adds one"};
  }
  try {
    checkJointShapesFit(next, body());
    const std::vector<double> state = stateInFileTerms(body(), next);
    int at = k;
    if (k < n) {
      next.standards[k].state = state;
      next.prepare();
    } else {
      const Eigen::VectorXd key = next.orientationOf(body());
      StandardShape added = next.interpolateStandard(key, keyText(next, key));
      added.state = state;
      next.addStandard(std::move(added));
      for (at = 0; next.standards[at].key != key; ++at) {
      }
    }
    // The file holds the standards in its own joint's terms, whichever joint uses it.
    JointShapes onDisk = next;
    if (!body().jointShapes[j].joint.empty()) {
      const JointShapes own = loadJointShapes(file);
      onDisk.child = own.child;
      onDisk.parent = own.parent;
    }
    saveJointShapes(onDisk, file);
    for (size_t i = 0; i < shapes_.size(); ++i) {
      if (files_[i] != file) continue;
      shapes_[i].standards = next.standards;
      shapes_[i].prepare();
    }
    editor_.setShapeHook(jointShapesHook(shapes_));
    // The slot's label already names the standard; the message says what happened to it.
    const std::string into = " " + fileName(file);
    if (k < n) return {true, "saved into" + into};
    if (at < n) {
      return {true, "same key as standard " + std::to_string(at + 1) + ": replaced it in" + into};
    }
    return {true, "added to" + into};
  } catch (const std::exception& e) {
    return {false, std::string("not saved: ") + e.what()};
  }
}

}  // namespace human
