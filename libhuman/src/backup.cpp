// Saving with a backup: the file about to be replaced is first linked (or, where links are not
// possible, copied) to a temporary name beside it, which is then renamed over `path.bak`.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "human/io.h"

namespace human {

void keepBackup(const std::string& path) {
  struct stat st;
  if (::lstat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode)) {
    const std::string bak = path + ".bak";
    const std::string tmp = bak + ".tmp." + std::to_string(::getpid());
    ::unlink(tmp.c_str());
    if (::link(path.c_str(), tmp.c_str()) == 0) {
      if (::rename(tmp.c_str(), bak.c_str()) != 0) {
        const int e = errno;
        ::unlink(tmp.c_str());
        throw std::runtime_error("cannot keep the backup " + bak + ": " + std::strerror(e));
      }
    } else {
      std::ifstream in(path, std::ios::binary);
      const std::string old((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (!in || in.bad()) throw std::runtime_error("cannot read " + path + " to keep a backup");
      writeFileAtomically(bak, old);
    }
  }
}

void writeFileKeepingBackup(const std::string& path, const std::string& text) {
  keepBackup(path);
  writeFileAtomically(path, text);
}

}  // namespace human
