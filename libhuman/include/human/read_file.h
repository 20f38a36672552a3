// The one way every reader of the project takes a file into memory.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "human/errors.h"

namespace human {

/// The whole file at `path`. Refuses a directory, an unreadable file and one larger than
/// `maxBytes` (each reader sets the limit its format needs) with ParseError
/// "path:1:1: what is wrong", calling the file `what` ("a posture file").
std::string readFile(const std::string& path, size_t maxBytes, const char* what);

/// Reads a file as readFile() does (empty: readFile itself). A save checks what it is about
/// to write by loading through one that reads the new files in place of the old.
using FileReader =
    std::function<std::string(const std::string& path, size_t maxBytes, const char* what)>;

}  // namespace human
