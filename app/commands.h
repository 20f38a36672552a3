// The subcommands of `human`: each takes its parsed options and returns an exit code, or
// throws (main turns exceptions into messages and exit codes).
#pragma once

#include <string>

namespace human::app {

/// Exit codes of every subcommand.
enum Exit { kOk = 0, kBadInput = 2, kInternal = 3 };

struct RenderArgs {
  std::string model;
  std::string output;
  std::string view = "four";  ///< front, side, top, perspective (or global), four
  int width = 1280, height = 800;
  int samples = 9;  ///< tessellation samples per patch edge
  bool skeleton = true;
  int timeFrames = 0;  ///< extra frames to render and time (reported on stderr)
  bool verbose = false;
};
int runRender(const RenderArgs& args);

struct InfoArgs {
  std::string model;
  int samples = 9;
  bool json = false;
};
int runInfo(const InfoArgs& args);

}  // namespace human::app
