// The two errors of libhuman's readers: a bad file, and a model that breaks a rule.
#pragma once

#include <stdexcept>
#include <string>

namespace human {

/// A bad input file: the message reads "file:line:column: what is wrong".
class ParseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An error in a model: what is wrong and, where known, which segment.
class ModelError : public std::runtime_error {
 public:
  explicit ModelError(const std::string& what, int segment = -1)
      : std::runtime_error(what), segment_(segment) {}
  /// Index of the segment at fault, or -1.
  int segment() const { return segment_; }

 private:
  int segment_;
};

}  // namespace human
