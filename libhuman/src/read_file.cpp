#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "json_reader.h"

namespace human::json {

std::string readFile(const std::string& path, size_t maxBytes, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path + ":1:1: cannot open the file: " + std::strerror(errno));
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    throw ParseError(path + ":1:1: is a directory, not " + what);
  }
  std::string text;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<size_t>(in.gcount()));
    if (text.size() > maxBytes) {
      throw ParseError(path + ":1:1: the file is larger than " + std::to_string(maxBytes >> 20) +
                       " MiB; not " + what);
    }
  }
  if (in.bad()) throw ParseError(path + ":1:1: cannot read the file: " + std::strerror(errno));
  return text;
}

}  // namespace human::json
