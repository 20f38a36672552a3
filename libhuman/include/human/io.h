// Reading and writing the model file (JSON, docs/formats/model.md).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "human/body.h"
#include "human/errors.h"

namespace human {

/// Reads a model file. Throws ParseError (file, line, column) on any bad input; the body
/// returned is validated and its mirror links applied. Postures outside their joint limits are
/// clamped and, when `warnings` is given, reported there.
Body loadBody(const std::string& path, std::vector<std::string>* warnings = nullptr);
/// The same from text; `name` stands for the file in messages.
Body parseBody(const std::string& text, const std::string& name,
               std::vector<std::string>* warnings = nullptr);

/// The model as JSON text (mirrored segments are written without rings).
std::string formatBody(const Body& body);
/// Writes the model atomically: a temporary file beside it, flushed, then renamed over it; the
/// file it replaces is kept as `path.bak`.
void saveBody(const Body& body, const std::string& path);
/// Writes any text atomically in the same way; throws std::runtime_error on failure.
void writeFileAtomically(const std::string& path, const std::string& text);
/// writeFileAtomically, keeping the file it replaces as `path.bak` (itself replaced atomically):
/// at every moment both `path` and `path.bak` are whole files, old or new.
void writeFileKeepingBackup(const std::string& path, const std::string& text);
/// Keeps the regular file at `path` (if there is one) as `path.bak`, replaced atomically.
void keepBackup(const std::string& path);

}  // namespace human
