// A model being edited: the Editor, where the model's file lives (save writes there; its
// standard-shape references are relative to the file it was read from), the joints' standard
// shapes, and whether it has changed since it was last saved. The modeller, the C interface and
// the tests all edit through one of these.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "human/editor.h"
#include "human/shapes.h"
#include "human/slots.h"

namespace human {

/// What a slot operation did, as a line for the status strip.
struct SlotResult {
  bool ok = false;
  std::string message;  ///< "loaded posture-3.json", "slot 7 is empty (X): nothing to load"
};

class Document {
 public:
  /// `path`: where save() writes ("" refuses to save). `sourcePath`: the file the body was read
  /// from, against which its standard-shape references resolve ("" means `path`). The joint
  /// shapes go to the editor: after a joint turns, SHAPE(orientation) reshapes it, and an edit
  /// of a segment they shape goes into them (Editor::StandardsEdit).
  explicit Document(Body body, std::string path = "", std::string sourcePath = "",
                    std::vector<JointShapes> jointShapes = {});
  Editor& editor() { return editor_; }
  const Editor& editor() const { return editor_; }
  const Body& body() const { return editor_.body(); }
  const std::string& path() const { return path_; }
  /// The file the model's references are relative to: sourcePath, or path when none was given.
  const std::string& sourcePath() const { return source_.empty() ? path_ : source_; }
  const std::vector<JointShapes>& jointShapes() const { return editor_.jointShapes(); }
  /// True when the body or the standards differ from what was opened or last saved (an undo
  /// back to that state clears it).
  bool unsavedChanges() const { return editor_.historyState() != savedState_; }
  /// True when joint j's standards differ from its standard-shape file's.
  bool standardsChanged(int joint) const;
  /// Saves to path(): the model and the standard-shape files whose standards changed,
  /// together (model_save.h): each is read back and the set loaded and compared with the body
  /// before any old file is replaced (each kept as .bak). Saved elsewhere than the file the
  /// model came from, changed standards go to new files beside it ("MODEL.right_knee.shapes.
  /// json") and the original ones stay as they were. Throws std::runtime_error saying why,
  /// with nothing replaced.
  void save();
  /// The same to `path`, as a copy: path(), the files and the unsaved-changes flag stay.
  void saveCopy(const std::string& path) const;

  // --- POSTURE I/O and SHAPE I/O (thesis 3.4.4, 5.2): numbered slots ----------------------
  // POSTURE I/O's slots are files in a folder. SHAPE I/O's slots, when the picked segment is
  // at a joint with standard shapes, are that joint's standards (slot k is standard k); at any
  // other joint they are files in the folder.
  /// For each of `count` slots of a kind, whether its file can be read.
  static std::vector<bool> readableSlots(const std::string& dir, SlotKind kind, int count);
  /// For each of `count` slots, whether it can be loaded with `segment` picked.
  std::vector<bool> readableSlots(const std::string& dir, SlotKind kind, int count,
                                  int segment) const;
  /// What slot k is, for the status strip: its file name ("shape-3.json"), or at a joint with
  /// standards "right knee: standard 3 of 5, key rx 80".
  std::string slotLabel(const std::string& dir, SlotKind kind, int k, int segment) const;
  /// Loads slot k: a posture for the whole figure, or a shape into the segments it names; at a
  /// joint with standards, poses the joint at standard k's key. One undo step.
  SlotResult loadSlot(const std::string& dir, SlotKind kind, int k, int segment = -1);
  /// Saves slot k atomically: the posture, or the shape at the joint of `segment` (its child).
  /// At a joint with standards: standard k takes the joint's current rings (its key stays),
  /// or, in the first free slot, a standard is added at the joint's current orientation; one
  /// undo step, written with the model by the next save().
  SlotResult saveSlot(const std::string& dir, SlotKind kind, int k, int segment);
  /// The joint (an index into jointShapes()) whose standards SHAPE I/O's slots are with
  /// `segment` picked: the joint it is the child of, else one it is the parent of; -1 if none.
  int standardsJoint(int segment) const;
  /// The standard-shape file of joint j, resolved against sourcePath() ("" when not known).
  const std::string& jointShapesFile(int j) const { return files_.at(j); }

 private:
  struct Plan;
  Editor editor_;
  std::string path_, source_;
  std::vector<std::string> files_;        // each joint's standard-shape file, "" when not known
  std::vector<std::string> savedShapes_;  // each joint's standards as its file holds them
  std::vector<std::pair<std::string, std::string>> fileNames_;  // the file's own joint names
  uint64_t savedState_ = 0;
  bool toldOldSlot_ = false;  // an old slot file's notice is shown once

  std::string shapesText(int j) const;
  Plan plan(const std::string& target) const;
  void write(const Plan& p) const;
  SlotResult saveStandard(int j, int k);
  std::string jointLabel(int j) const;
};

}  // namespace human
