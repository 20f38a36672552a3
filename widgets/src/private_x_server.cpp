#include "human/widgets/private_x_server.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/random.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "human/log.h"

namespace human::widgets {
namespace {

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
constexpr auto kStartTimeout = std::chrono::seconds(20);
constexpr auto kStopTimeout = std::chrono::seconds(5);

// What the signal handler needs, in async-signal-safe form.
volatile sig_atomic_t gServerPid = 0;
char gAuthFile[4096] = {};
struct sigaction gOldActions[3];

extern "C" void stopServerAndReraise(int sig) {
  const int savedErrno = errno;
  const pid_t pid = gServerPid;
  if (pid > 0) {
    kill(pid, SIGTERM);
    while (waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
    }
    gServerPid = 0;
  }
  if (gAuthFile[0]) unlink(gAuthFile);
  // Die of the same signal, as the caller expects (exit status 128 + sig in a shell).
  struct sigaction dfl = {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  sigaction(sig, &dfl, nullptr);
  errno = savedErrno;
  raise(sig);  // delivered when this handler returns
}

// A signal that was ignored when we started (nohup's SIGHUP, SIGINT in a background job) stays
// ignored, as is the custom for programs that catch signals.
void installHandlers() {
  struct sigaction sa = {};
  sa.sa_handler = stopServerAndReraise;
  sigemptyset(&sa.sa_mask);
  for (int s : kSignals) sigaddset(&sa.sa_mask, s);
  for (int i = 0; i < 3; ++i) {
    sigaction(kSignals[i], nullptr, &gOldActions[i]);
    if (gOldActions[i].sa_handler != SIG_IGN) sigaction(kSignals[i], &sa, nullptr);
  }
}

void restoreHandlers() {
  for (int i = 0; i < 3; ++i) sigaction(kSignals[i], &gOldActions[i], nullptr);
}

// Blocks our three signals for the lifetime of the object.
class SignalBlock {
 public:
  SignalBlock() {
    sigset_t set;
    sigemptyset(&set);
    for (int s : kSignals) sigaddset(&set, s);
    sigprocmask(SIG_BLOCK, &set, &old_);
  }
  ~SignalBlock() { sigprocmask(SIG_SETMASK, &old_, nullptr); }

 private:
  sigset_t old_;
};

std::string errnoText(int e) { return std::strerror(e); }

void putU16(std::string& out, size_t v) {
  out.push_back(static_cast<char>((v >> 8) & 0xff));
  out.push_back(static_cast<char>(v & 0xff));
}

// An Xauthority file with one MIT-MAGIC-COOKIE-1 entry of family FamilyWild and empty display
// number, which Xlib matches for any display; the server accepts every cookie in its -auth file.
// The server reads it lazily, at the first connection, so it must stay until the server stops
// (a SIGKILL of human leaves this 0600 file behind; nothing else).
std::string writeAuthFile() {
  unsigned char cookie[16];
  if (getrandom(cookie, sizeof cookie, 0) != static_cast<ssize_t>(sizeof cookie)) {
    throw XServerError("cannot make an X authorization cookie: " + errnoText(errno));
  }
  std::string entry;
  putU16(entry, 0xffff);  // FamilyWild
  putU16(entry, 0);       // address
  putU16(entry, 0);       // display number
  const std::string name = "MIT-MAGIC-COOKIE-1";
  putU16(entry, name.size());
  entry += name;
  putU16(entry, sizeof cookie);
  entry.append(reinterpret_cast<const char*>(cookie), sizeof cookie);

  const char* tmp = std::getenv("TMPDIR");
  std::string path = std::string(tmp && *tmp ? tmp : "/tmp") + "/human-xauth-XXXXXX";
  const int fd = mkostemp(path.data(), O_CLOEXEC);  // created with mode 0600
  if (fd < 0) throw XServerError("cannot create " + path + ": " + errnoText(errno));
  if (write(fd, entry.data(), entry.size()) != static_cast<ssize_t>(entry.size())) {
    const int e = errno;
    close(fd);
    unlink(path.c_str());
    throw XServerError("cannot write " + path + ": " + errnoText(e));
  }
  close(fd);
  return path;
}

// Waits for a child, retrying on EINTR; returns its status.
int reap(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

std::string describe(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "was killed by signal " + std::to_string(WTERMSIG(status));
  return "stopped";
}

// The executable `name` in PATH, or "" (looked up before fork, where execv needs no search).
std::string findInPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path && *path ? path : "/usr/local/bin:/usr/bin:/bin";
  size_t start = 0;
  while (start <= dirs.size()) {
    size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    const std::string dir = end > start ? dirs.substr(start, end - start) : ".";
    const std::string candidate = dir + "/" + name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return "";
}

// A pipe whose ends are both above 2 (so redirecting stdio in the child cannot clobber them)
// and close on exec.
void makePipe(int fds[2]) {
  int raw[2];
  fds[0] = fds[1] = -1;
  if (pipe2(raw, O_CLOEXEC) != 0) throw XServerError("pipe: " + errnoText(errno));
  for (int k = 0; k < 2; ++k) {
    fds[k] = fcntl(raw[k], F_DUPFD_CLOEXEC, 3);
    close(raw[k]);
  }
  if (fds[0] < 0 || fds[1] < 0) {
    const int e = errno;
    for (int k = 0; k < 2; ++k) {
      if (fds[k] >= 0) close(fds[k]);
    }
    throw XServerError("pipe: " + errnoText(e));
  }
}

// Reads what Xvfb writes on -displayfd once it accepts connections: the display number it
// chose and a newline. On failure returns what was read and says why in `failure`; a server
// that died is reaped and `pid` set to -1.
std::string readDisplayNumber(int fd, pid_t& pid, bool verbose, std::string& failure) {
  std::string number;
  const auto deadline = std::chrono::steady_clock::now() + kStartTimeout;
  while (failure.empty()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      failure =
          "Xvfb did not report a display within " + std::to_string(kStartTimeout.count()) + " s";
      break;
    }
    pollfd p = {fd, POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    char buffer[32];
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      // Closed without a number: the server died. Reap it to say how.
      const int status = reap(pid);
      gServerPid = 0;
      pid = -1;
      failure = "Xvfb " + describe(status) + " before it reported a display" +
                (verbose ? "" : " (run with --verbose to see its messages)");
      break;
    }
    number.append(buffer, static_cast<size_t>(n));
    if (number.find('\n') != std::string::npos) break;
  }
  return number;
}

}  // namespace

bool PrivateXServer::needed() {
  const char* display = std::getenv("DISPLAY");
  return display == nullptr || display[0] == '\0';
}

PrivateXServer::PrivateXServer(int width, int height, bool verbose) {
  if (gServerPid != 0) throw XServerError("a private X server is already running");
  const std::string xvfb = findInPath("Xvfb");
  if (xvfb.empty()) {
    throw XServerError(
        "DISPLAY is not set and Xvfb is not installed (not in PATH): install the xvfb package, "
        "or set DISPLAY to an X server");
  }

  int displayPipe[2] = {-1, -1}, execPipe[2] = {-1, -1};
  try {
    makePipe(displayPipe);
    makePipe(execPipe);
    authFile_ = writeAuthFile();
  } catch (...) {
    for (int fd : {displayPipe[0], displayPipe[1], execPipe[0], execPipe[1]}) {
      if (fd >= 0) close(fd);
    }
    throw;
  }
  std::snprintf(gAuthFile, sizeof gAuthFile, "%s", authFile_.c_str());

  // Everything the child needs is prepared before fork: it may only make async-signal-safe calls.
  const std::string screen =
      std::to_string(std::max(width, 1280)) + "x" + std::to_string(std::max(height, 1024)) + "x24";
  std::vector<std::string> args = {"Xvfb",      "-displayfd", std::to_string(displayPipe[1]),
                                   "-screen",   "0",          screen,
                                   "-nolisten", "tcp",        "-noreset",
                                   "-auth",     authFile_};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t parent = getpid();

  {
    SignalBlock block;  // no handler may run between fork and recording the pid
    pid_ = fork();
    if (pid_ == 0) {
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (getppid() != parent) _exit(1);  // the parent died before prctl took effect
      setpgid(0, 0);  // a Ctrl-C at the terminal reaches us, and we stop the server in order
      sigset_t none;
      sigemptyset(&none);
      sigprocmask(SIG_SETMASK, &none, nullptr);
      fcntl(displayPipe[1], F_SETFD, 0);  // the one descriptor Xvfb inherits
      const int null = open("/dev/null", O_RDWR);
      dup2(null, 0);
      if (!verbose) {
        dup2(null, 1);
        dup2(null, 2);
      } else {
        dup2(2, 1);
      }
      execv(xvfb.c_str(), argv.data());
      const int e = errno;
      (void)!write(execPipe[1], &e, sizeof e);
      _exit(127);
    }
    if (pid_ < 0) {
      const int e = errno;
      for (int fd : {displayPipe[0], displayPipe[1], execPipe[0], execPipe[1]}) close(fd);
      stop();
      throw XServerError("cannot fork for Xvfb: " + errnoText(e));
    }
    gServerPid = pid_;
    installHandlers();
    handlers_ = true;
  }
  close(displayPipe[1]);
  close(execPipe[1]);

  // The exec pipe closes on a successful exec, or carries errno when exec failed.
  int execErrno = 0;
  ssize_t got;
  while ((got = read(execPipe[0], &execErrno, sizeof execErrno)) < 0 && errno == EINTR) {
  }
  close(execPipe[0]);
  if (got == static_cast<ssize_t>(sizeof execErrno)) {
    close(displayPipe[0]);
    stop();
    throw XServerError("cannot run " + xvfb + ": " + errnoText(execErrno));
  }

  std::string failure;
  std::string number = readDisplayNumber(displayPipe[0], pid_, verbose, failure);
  close(displayPipe[0]);
  if (!failure.empty()) {
    stop();
    throw XServerError(failure);
  }

  number.erase(number.find('\n'));
  display_ = ":" + number;
  if (const char* old = std::getenv("XAUTHORITY")) oldXauthority_ = old;
  setenv("DISPLAY", display_.c_str(), 1);
  setenv("XAUTHORITY", authFile_.c_str(), 1);
  log(LogLevel::Detail, "started Xvfb pid %d on display %s, cookie in %s", static_cast<int>(pid_),
      display_.c_str(), authFile_.c_str());
}

PrivateXServer::~PrivateXServer() { stop(); }

void PrivateXServer::stop() noexcept {
  SignalBlock block;  // a signal now would find the server half stopped
  if (pid_ > 0) {
    kill(pid_, SIGTERM);
    const auto deadline = std::chrono::steady_clock::now() + kStopTimeout;
    bool reaped = false;
    while (!reaped && std::chrono::steady_clock::now() < deadline) {
      const pid_t r = waitpid(pid_, nullptr, WNOHANG);
      reaped = r == pid_ || (r < 0 && errno != EINTR);
      if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (!reaped) {
      kill(pid_, SIGKILL);
      reap(pid_);
    }
    log(LogLevel::Detail, "stopped Xvfb pid %d", static_cast<int>(pid_));
    pid_ = -1;
  }
  gServerPid = 0;
  if (handlers_) {
    restoreHandlers();
    handlers_ = false;
  }
  if (!authFile_.empty()) {
    unlink(authFile_.c_str());
    authFile_.clear();
    gAuthFile[0] = '\0';
  }
  if (!display_.empty()) {
    unsetenv("DISPLAY");
    if (oldXauthority_) {
      setenv("XAUTHORITY", oldXauthority_->c_str(), 1);
    } else {
      unsetenv("XAUTHORITY");
    }
    display_.clear();
  }
}

}  // namespace human::widgets
