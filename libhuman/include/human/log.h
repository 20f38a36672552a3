// Messages for the user on stderr, each line "human: ...", with a quiet and a verbose level.
#pragma once

namespace human {

/// Which messages are shown: errors always; notes unless quiet; details only when verbose.
enum class LogLevel { Error, Note, Detail };

/// Sets what log() shows from now on (the command line's --quiet and --verbose).
void setLogLevels(bool quiet, bool verbose);
/// Whether a message at `level` is shown.
bool logs(LogLevel level);

/// printf-style; writes "human: " + the message + a newline when `level` is shown.
void log(LogLevel level, const char* format, ...) __attribute__((format(printf, 2, 3)));
/// The same without the newline and starting with a carriage return: a progress bar that
/// rewrites its line on a terminal.
void logProgress(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace human
