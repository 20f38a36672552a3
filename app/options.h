// Command-line options shared by several subcommands.
#pragma once

#include <CLI/CLI.hpp>

#include "sequence.h"

namespace human::app {

/// --posture, --bvh, --bvh-map, --frames and --fit, filling `args`.
inline void addPostureOptions(CLI::App* cmd, PostureArgs& args) {
  auto* posture = cmd->add_option("--posture", args.posture,
                                  "Posture file (docs/formats/posture.md) to pose the model with");
  auto* bvh = cmd->add_option("--bvh", args.bvh, "BVH motion capture file to pose the model with");
  posture->excludes(bvh);
  cmd->add_option("--bvh-map", args.bvhMap,
                  "Mapping of BVH joints to segments (docs/formats/bvh-map.md); default: the "
                  "built-in map that fits the joint names (CMU, Mixamo, or the figure's own)")
      ->needs(bvh);
  cmd->add_option("--frames", args.frames,
                  "BVH frames FIRST[:LAST[:STEP]], 0-based, LAST included (default: all)")
      ->needs(bvh);
  cmd->add_flag("--fit", args.fit,
                "Fit the model's segment lengths to the BVH skeleton, so that every mapped joint "
                "lies where the BVH puts it")
      ->needs(bvh);
}

}  // namespace human::app
