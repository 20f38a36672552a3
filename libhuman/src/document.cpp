#include "human/document.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "human/io.h"
#include "human/model_load.h"
#include "human/model_save.h"
#include "human/units.h"

namespace human {
namespace {

namespace fs = std::filesystem;

std::string fileName(const std::string& path) { return fs::path(path).filename().string(); }

std::string normal(const std::string& path) {
  return fs::absolute(fs::path(path)).lexically_normal().string();
}

// `file` as a reference from a model saved at `model`: relative to its folder where it can be.
std::string referenceTo(const std::string& file, const std::string& model) {
  const fs::path dir = fs::absolute(fs::path(model)).parent_path();
  const fs::path rel = fs::path(normal(file)).lexically_relative(dir);
  return rel.empty() ? normal(file) : rel.string();
}

// The first ring whose parameters or points differ by more than 1e-9, as a message.
std::string firstDifference(const Body& a, const Body& b) {
  if (a.size() != b.size()) return "the number of segments differs";
  for (int i = 0; i < a.size(); ++i) {
    const Segment &s = a.segment(i), &t = b.segment(i);
    if (s.rings.size() != t.rings.size()) return "segment '" + s.name + "' has other rings";
    if (std::abs(s.length - t.length) > 1e-9) return "segment '" + s.name + "' has another length";
    for (size_t r = 0; r < s.rings.size(); ++r) {
      const Ring &g = s.rings[r], &h = t.rings[r];
      double d = std::max({std::abs(g.tz - h.tz), std::abs(g.tilt - h.tilt),
                           std::abs(std::remainder(g.twist - h.twist, 2 * M_PI)),
                           std::abs(g.sx - h.sx), std::abs(g.sy - h.sy)});
      if (g.points.size() != h.points.size()) d = 1;
      for (size_t j = 0; j < g.points.size() && d <= 1e-9; ++j) {
        d = std::max(d, (g.points[j] - h.points[j]).cwiseAbs().maxCoeff());
      }
      if (d > 1e-9) {
        return "ring " + std::to_string(r) + " of segment '" + s.name +
               "' would come back otherwise";
      }
    }
  }
  return "";
}

// "right knee" for right_knee.shapes.json, "left knee" for the left joint reading it mirrored.
std::string labelFor(const std::string& file, const std::string& child) {
  if (file.empty()) return child;
  std::string stem = fileName(file);
  stem = stem.substr(0, stem.find('.'));
  for (char& c : stem) c = c == '_' ? ' ' : c;
  for (const auto& [side, other] : {std::pair<std::string, std::string>{"right", "left"},
                                    std::pair<std::string, std::string>{"left", "right"}}) {
    const size_t at = stem.find(side);
    if (at != std::string::npos && child.find(other) != std::string::npos &&
        child.find(side) == std::string::npos) {
      return stem.replace(at, side.size(), other);
    }
  }
  return stem;
}

}  // namespace

// What one save writes: the model (refs naming where each joint's standards will be) and the
// standard-shape files whose standards changed.
struct Document::Plan {
  std::string target;
  std::vector<SaveFile> files;     // the model first
  std::vector<std::string> homes;  // per joint: the file holding its standards after the save
};

Document::Document(Body body, std::string path, std::string sourcePath,
                   std::vector<JointShapes> jointShapes)
    : editor_(std::move(body)), path_(std::move(path)), source_(std::move(sourcePath)) {
  // The model's references name the files, in the order loadBodyJointShapes() reads them.
  const std::vector<JointShapesRef>& refs = this->body().jointShapes;
  const std::string& model = this->sourcePath();
  const std::string dir = fs::path(model).parent_path().string();
  const size_t n = jointShapes.size();
  files_.assign(n, "");
  fileNames_.resize(n);
  for (size_t j = 0; j < n; ++j) {
    fileNames_[j] = {jointShapes[j].child, jointShapes[j].parent};
    if (refs.size() != n) continue;
    const JointShapesRef& ref = refs[j];
    if (model.empty() || (!ref.joint.empty() && ref.joint != jointShapes[j].child)) continue;
    const fs::path file(ref.file);
    files_[j] = file.is_absolute() || dir.empty() ? ref.file : (fs::path(dir) / file).string();
  }
  // A file read by a joint under other names (the left knee reading the right knee's file)
  // keeps the names it has: those of a joint that reads it as it is, or its own.
  for (size_t j = 0; j < n; ++j) {
    if (refs.size() != n || refs[j].joint.empty() || files_[j].empty()) continue;
    bool found = false;
    for (size_t i = 0; i < n && !found; ++i) {
      if (refs[i].joint.empty() && files_[i] == files_[j]) {
        fileNames_[j] = fileNames_[i];
        found = true;
      }
    }
    if (!found) {
      try {
        const JointShapes own = loadJointShapes(files_[j]);
        fileNames_[j] = {own.child, own.parent};
      } catch (const std::exception&) {
      }
    }
  }
  // Joints that read one file share its standards: an edit of one side is the other's too.
  std::vector<int> groups(n);
  for (size_t j = 0; j < n; ++j) {
    groups[j] = static_cast<int>(j);
    for (size_t i = 0; i < j; ++i) {
      if (!files_[j].empty() && files_[i] == files_[j]) {
        groups[j] = groups[i];
        break;
      }
    }
  }
  for (size_t j = 0; j < n; ++j) jointShapes[j].label = labelFor(files_[j], jointShapes[j].child);
  editor_.setJointShapes(std::move(jointShapes), std::move(groups));
  savedShapes_.resize(n);
  for (size_t j = 0; j < n; ++j) savedShapes_[j] = shapesText(static_cast<int>(j));
  savedState_ = editor_.historyState();
}

std::string Document::shapesText(int j) const {
  // The file holds the standards in its own joint's terms, whichever joint uses it.
  JointShapes onDisk = jointShapes()[j];
  onDisk.child = fileNames_[j].first;
  onDisk.parent = fileNames_[j].second;
  onDisk.mirrored = false;
  return formatJointShapes(onDisk);
}

bool Document::standardsChanged(int joint) const {
  return joint >= 0 && joint < static_cast<int>(savedShapes_.size()) &&
         shapesText(joint) != savedShapes_[joint];
}

Document::Plan Document::plan(const std::string& target) const {
  Plan p;
  p.target = target;
  p.homes = files_;
  const bool home = sourcePath().empty() || normal(target) == normal(sourcePath());
  std::vector<SaveFile> shapes;
  for (size_t j = 0; j < files_.size(); ++j) {
    if (!standardsChanged(static_cast<int>(j))) continue;
    if (files_[j].empty()) {
      throw std::runtime_error("the standards of " + jointLabel(static_cast<int>(j)) +
                               " changed, but the model names no file for them");
    }
    // One file for all the joints that read it, written once.
    bool written = false;
    for (size_t i = 0; i < j && !written; ++i) written = files_[i] == files_[j];
    std::string to = files_[j];
    if (!home) {
      const fs::path t(target);
      to = (t.parent_path() / (t.stem().string() + "." + fileName(files_[j]))).string();
    }
    for (size_t i = j; i < files_.size(); ++i) {
      if (files_[i] == files_[j]) p.homes[i] = to;
    }
    if (!written) shapes.push_back({to, shapesText(static_cast<int>(j))});
  }
  Body model = body();
  for (size_t j = 0; j < model.jointShapes.size() && j < p.homes.size(); ++j) {
    if (!p.homes[j].empty()) model.jointShapes[j].file = referenceTo(p.homes[j], target);
  }
  if (p.homes.size() != model.jointShapes.size()) {
    model = relocatedModel(body(), sourcePath().empty() ? target : sourcePath(), target);
  }
  p.files.push_back({target, formatBody(model)});
  p.files.insert(p.files.end(), shapes.begin(), shapes.end());
  return p;
}

void Document::write(const Plan& p) const {
  saveTogether(p.files, [&](const FileReader& read) {
    // What a later load gets: the files read back, loaded, posed by their own posture and
    // shaped; it must be the body being edited.
    LoadedModel back;
    try {
      back = loadModelWithShapes(p.target, nullptr, read);
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string("the files would not load again: ") + e.what());
    }
    const std::string why = firstDifference(back.body, body());
    if (!why.empty()) throw std::runtime_error("the files would not give the model back: " + why);
  });
}

void Document::save() {
  if (path_.empty()) throw std::runtime_error("no file to save to");
  const Plan p = plan(path_);
  write(p);
  files_ = p.homes;
  for (size_t j = 0; j < files_.size(); ++j) savedShapes_[j] = shapesText(static_cast<int>(j));
  source_ = path_;
  savedState_ = editor_.historyState();
}

void Document::saveCopy(const std::string& path) const { write(plan(path)); }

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
  const size_t n = jointShapes()[j].standards.size();
  for (size_t k = 0; k < readable.size(); ++k) readable[k] = k < n || readable[k];
  return readable;
}

int Document::standardsJoint(int segment) const {
  if (segment < 0 || segment >= body().size()) return -1;
  const std::string& name = body().segment(segment).name;
  for (size_t j = 0; j < jointShapes().size(); ++j) {
    if (jointShapes()[j].child == name) return static_cast<int>(j);
  }
  for (size_t j = 0; j < jointShapes().size(); ++j) {
    if (jointShapes()[j].parent == name) return static_cast<int>(j);
  }
  return -1;
}

std::string Document::jointLabel(int j) const {
  const JointShapes& js = jointShapes()[j];
  return js.label.empty() ? js.child : js.label;
}

std::string Document::slotLabel(const std::string& dir, SlotKind kind, int k, int segment) const {
  const int j = kind == SlotKind::Shape ? standardsJoint(segment) : -1;
  const std::string file = fileName(slotPath(dir, kind, k));
  if (j < 0) return file;
  const JointShapes& js = jointShapes()[j];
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
  if (j >= 0 && k >= 0 && k < static_cast<int>(jointShapes()[j].standards.size())) {
    if (!editor_.poseAtStandard(j, k)) return {false, "not loaded: " + editor_.message()};
    return {true, "loaded " + editor_.standardsNote()};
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
                 std::to_string(jointShapes()[j].standards.size()) + " makes it a standard";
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

SlotResult Document::saveStandard(int j, int k) {
  const int n = static_cast<int>(jointShapes()[j].standards.size());
  if (k > n) {
    return {false, "not saved: " + jointLabel(j) + " has " + std::to_string(n) +
                       " standards; slot " + std::to_string(n) + " adds one"};
  }
  const bool ok = k < n ? editor_.replaceStandard(j, k) : editor_.addStandardHere(j);
  if (!ok) return {false, "not saved: " + editor_.message()};
  return {true, editor_.standardsNote() + " (not saved yet)"};
}

}  // namespace human
