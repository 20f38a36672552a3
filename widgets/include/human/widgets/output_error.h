// The error every writer of the widgets throws for a file it cannot write.
#pragma once

#include <stdexcept>

namespace human::widgets {

/// The output file could not be written (bad directory, no permission, disk full).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace human::widgets
