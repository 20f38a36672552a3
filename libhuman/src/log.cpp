#include "human/log.h"

#include <cstdarg>
#include <cstdio>
#include <string>

namespace human {
namespace {

bool quiet_ = false, verbose_ = false;

std::string format(const char* f, va_list args) {
  va_list again;
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, f, again);
  va_end(again);
  std::string text(n > 0 ? static_cast<size_t>(n) : 0, '\0');
  if (n > 0) std::vsnprintf(text.data(), text.size() + 1, f, args);
  return text;
}

}  // namespace

void setLogLevels(bool quiet, bool verbose) {
  quiet_ = quiet;
  verbose_ = verbose;
}

bool logs(LogLevel level) {
  switch (level) {
    case LogLevel::Error:
      return true;
    case LogLevel::Note:
      return !quiet_;
    case LogLevel::Detail:
      return verbose_;
  }
  return true;
}

void log(LogLevel level, const char* f, ...) {
  if (!logs(level)) return;
  va_list args;
  va_start(args, f);
  // One write a line, so that lines of two processes sharing stderr do not interleave.
  const std::string line = "human: " + format(f, args) + "\n";
  va_end(args);
  std::fputs(line.c_str(), stderr);
}

void logProgress(const char* f, ...) {
  if (!logs(LogLevel::Note)) return;
  va_list args;
  va_start(args, f);
  const std::string line = "\rhuman: " + format(f, args);
  va_end(args);
  std::fputs(line.c_str(), stderr);
  std::fflush(stderr);
}

}  // namespace human
