// A private Xvfb for offscreen rendering on machines without a display (Debian's VTK 9.1 needs
// an X server even offscreen).
#pragma once

#include <sys/types.h>

#include <optional>
#include <stdexcept>
#include <string>

namespace human::widgets {

/// Xvfb could not be started (not installed, failed, or too slow to come up).
class XServerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Starts Xvfb on a display number it picks itself (-displayfd, so concurrent runs never
/// clash), with a private MIT-MAGIC-COOKIE, and points DISPLAY and XAUTHORITY at it. The
/// server is stopped and waited for by stop(), the destructor, or SIGINT/SIGTERM/SIGHUP (the
/// signal is then re-raised); the child gets PR_SET_PDEATHSIG so that it dies with us even
/// when we crash. One instance at a time.
class PrivateXServer {
 public:
  /// True when DISPLAY is unset or empty, i.e. rendering needs a server of our own.
  static bool needed();

  /// Starts a server whose screen is at least width x height (24-bit). With `verbose` Xvfb's
  /// own messages are not silenced; its pid and display are logged at LogLevel::Detail.
  PrivateXServer(int width, int height, bool verbose);
  ~PrivateXServer();
  PrivateXServer(const PrivateXServer&) = delete;
  PrivateXServer& operator=(const PrivateXServer&) = delete;

  /// Terminates the server (SIGTERM, then SIGKILL after 5 s) and reaps it. Idempotent.
  void stop() noexcept;

  pid_t pid() const { return pid_; }
  const std::string& display() const { return display_; }

 private:
  pid_t pid_ = -1;
  std::string display_;
  std::string authFile_;
  std::optional<std::string> oldXauthority_;
  bool handlers_ = false;
};

}  // namespace human::widgets
