#include "human/document.h"

#include <filesystem>
#include <stdexcept>

#include "human/io.h"

namespace human {
namespace {

std::string fileName(const std::string& path) {
  return std::filesystem::path(path).filename().string();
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

SlotResult Document::loadSlot(const std::string& dir, SlotKind kind, int k) {
  const std::string path = slotPath(dir, kind, k);
  if (!slotReadable(path)) {
    return {false, "slot " + std::to_string(k) + " is empty (X): nothing to load"};
  }
  try {
    const std::string text = readSlotFile(path);
    bool ok;
    if (kind == SlotKind::Posture) {
      const PostureSlot p = parsePostureSlot(text, path);
      editor_.applyPosture(p.poses, p.root);
      ok = editor_.message().empty();
    } else {
      ok = editor_.applyRings(parseShapeSlot(text, path).rings);
    }
    if (!ok) return {false, "not loaded: " + editor_.message()};
    return {true, "loaded " + fileName(path)};
  } catch (const std::exception& e) {
    return {false, std::string("not loaded: ") + e.what()};
  }
}

SlotResult Document::saveSlot(const std::string& dir, SlotKind kind, int k, int segment) const {
  const bool posture = kind == SlotKind::Posture;
  if (!posture && (segment < 0 || segment >= body().size())) {
    return {false, "SHAPE I/O: pick the joint's child segment first"};
  }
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

}  // namespace human
