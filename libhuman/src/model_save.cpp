#include "human/model_save.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>

#include "human/errors.h"
#include "human/io.h"

namespace human {
namespace {

constexpr const char* kJournalHeader = "human-save-journal 1";

std::string normal(const std::string& path) {
  return std::filesystem::absolute(std::filesystem::path(path)).lexically_normal().string();
}

bool exists(const std::string& path) {
  struct stat st;
  return ::lstat(path.c_str(), &st) == 0;
}

// `from` replaces `path`; the file it replaces is kept as `path.bak` first.
void replaceKeepingBackup(const std::string& path, const std::string& from) {
  keepBackup(path);
  if (::rename(from.c_str(), path.c_str()) != 0) {
    throw std::runtime_error("cannot replace " + path + ": " + std::strerror(errno));
  }
}

}  // namespace

std::string saveJournalPath(const std::string& modelPath) { return modelPath + ".saving-journal"; }

void saveTogether(const std::vector<SaveFile>& files,
                  const std::function<void(const FileReader&)>& check) {
  if (files.empty()) return;
  std::map<std::string, std::string> pending;  // normalised target -> its .saving file
  auto cleanUp = [&] {
    for (const auto& [target, saving] : pending) ::unlink(saving.c_str());
  };
  try {
    for (const SaveFile& f : files) {
      const std::string saving = f.path + ".saving";
      pending[normal(f.path)] = saving;
      writeFileAtomically(saving, f.text);
    }
    // What is checked is what was written: the check reads the files back from the disk.
    const FileReader read = [&](const std::string& path, size_t maxBytes, const char* what) {
      const auto it = pending.find(normal(path));
      return readFile(it != pending.end() ? it->second : path, maxBytes, what);
    };
    if (check) check(read);
  } catch (const std::exception& e) {
    cleanUp();
    throw std::runtime_error(e.what());
  }
  std::ostringstream journal;
  journal << kJournalHeader << "\n";
  for (const SaveFile& f : files) journal << normal(f.path) << "\n";
  const std::string journalPath = saveJournalPath(files.front().path);
  try {
    writeFileAtomically(journalPath, journal.str());
  } catch (const std::exception&) {
    cleanUp();
    throw;
  }
  // From here on the save is decided: a process killed now leaves the journal, and the next
  // load finishes what it names.
  finishInterruptedSave(files.front().path);
}

int finishInterruptedSave(const std::string& modelPath) {
  const std::string journalPath = saveJournalPath(modelPath);
  if (!exists(journalPath)) return 0;
  std::istringstream in(readFile(journalPath, 1u << 20, "a save journal"));
  std::string line;
  if (!std::getline(in, line) || line != kJournalHeader) {
    throw ParseError(journalPath +
                     ":1:1: not a save journal of this program (remove it by hand "
                     "if no save is running)");
  }
  int replaced = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::string saving = line + ".saving";
    if (!exists(saving)) continue;  // replaced already, before the interruption
    replaceKeepingBackup(line, saving);
    ++replaced;
  }
  ::unlink(journalPath.c_str());
  return replaced;
}

}  // namespace human
