// Saving a model with its standard-shape files so that a reader never finds them half-written
// or out of step: every file is written beside its place and checked first, then a journal
// names them, then each replaces its old file (kept as .bak); a load that finds the journal
// of an interrupted save finishes it before it reads.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "human/read_file.h"

namespace human {

/// One file of a save: where it goes and what it holds.
struct SaveFile {
  std::string path, text;
};

/// Writes `files` (the first is the model) together. Each goes to `path.saving`; `check` is
/// then given a reader that reads those in place of the files they will replace, and throws
/// when the set does not load. Only then a journal (`model.saving-journal`) is written, each
/// file replaces its old one (kept as `path.bak`), and the journal is removed. Throws
/// std::runtime_error, with nothing replaced, when a write or the check fails.
void saveTogether(const std::vector<SaveFile>& files,
                  const std::function<void(const FileReader&)>& check);

/// Finishes a save of the model at `modelPath` that was interrupted after its journal was
/// written: the files it names replace theirs. Returns how many it replaced (0: none pending).
int finishInterruptedSave(const std::string& modelPath);

/// The journal's path for a model file.
std::string saveJournalPath(const std::string& modelPath);

}  // namespace human
