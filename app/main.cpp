// human: the command line of the human surface modeller (thesis: Chung 1987).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>

#include "commands.h"
#include "human/body.h"
#include "human/io.h"
#include "human/widgets/png_output.h"
#include "human/widgets/version.h"
#include "options.h"
#include "private_x_server.h"

namespace {

using human::app::kBadInput;
using human::app::kInternal;

// "1280x800" -> width, height; an error text for CLI11 otherwise.
std::string parseSize(const std::string& text, int& width, int& height) {
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X')) {
    return "size must look like 1280x800";
  }
  if (w < 16 || h < 16 || w > 8192 || h > 8192) return "width and height must be 16..8192";
  width = w;
  height = h;
  return "";
}

// "right_shank=80" or "right_shank=80,0,5" -> a pose override; std::invalid_argument otherwise.
human::app::PoseOverride parsePose(const std::string& text) {
  human::app::PoseOverride p;
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw std::invalid_argument("pose must look like right_shank=80 or right_shank=80,0,5");
  }
  p.segment = text.substr(0, eq);
  std::string rest = text.substr(eq + 1);
  for (int k = 0; k < 3 && !rest.empty(); ++k) {
    const size_t comma = rest.find(',');
    const std::string number = rest.substr(0, comma);
    size_t used = 0;
    try {
      p.degrees[k] = std::stod(number, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != number.size() || !std::isfinite(p.degrees[k])) {
      throw std::invalid_argument("pose angle \"" + number + "\" is not a number of degrees");
    }
    rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
    if (comma != std::string::npos && rest.empty()) throw std::invalid_argument("pose ends in ,");
  }
  if (!rest.empty()) throw std::invalid_argument("pose has more than three angles");
  return p;
}

int run(int argc, char** argv) {
  CLI::App app{"human: a human surface modeller on cardinal splines (Chung 1987)", "human"};
  app.set_version_flag("--version", std::string("human ") + HUMAN_VERSION + " (VTK " +
                                        human::widgets::vtkVersion() + ")");
  app.require_subcommand(1);
  app.fallthrough();  // --verbose may come after the subcommand
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose,
               "Say what happens on stderr (the private Xvfb's pid, timings)");
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return std::string("human: ") + e.what() + "\nRun with --help for more information.\n";
  });

  human::app::RenderArgs render;
  std::string size = "1280x800";
  CLI::App* renderCmd = app.add_subcommand(
      "render",
      "Render the shaded surface and the skeleton offscreen to a PNG: the model's own posture, "
      "a posture file's, or each frame of a BVH range (-o frame-{frame}.png). Exit codes: 0 ok, "
      "1 an image differs from its --reference, 2 bad input, 3 internal error");
  renderCmd->add_option("model", render.postures.model, "Model file (JSON)")->required();
  renderCmd
      ->add_option("-o,--output", render.output,
                   "PNG file to write; {frame} or {frame:04} "
                   "stand for the BVH frame number")
      ->required();
  human::app::addPostureOptions(renderCmd, render.postures);
  renderCmd
      ->add_option("--view", render.view,
                   "front, side, top, perspective or four (the thesis layout)")
      ->check(CLI::IsMember({"front", "side", "top", "perspective", "global", "four"}))
      ->capture_default_str();
  renderCmd->add_option("--size", size, "Image size WIDTHxHEIGHT")
      ->check(CLI::Validator(
          [&render](std::string& s) { return parseSize(s, render.width, render.height); }, "WxH"))
      ->capture_default_str();
  renderCmd->add_option("--samples", render.samples, "Samples per patch edge")
      ->check(CLI::Range(2, 64))
      ->capture_default_str();
  const std::vector<std::string> smoothings = {"cardinal", "subdivision",
                                               "subdivision-interpolating"};
  renderCmd
      ->add_option("--smoothing", render.smoothing,
                   "cardinal (the thesis's patches), subdivision (Catmull-Clark limit of the "
                   "control net) or subdivision-interpolating (through the control points)")
      ->check(CLI::IsMember(smoothings))
      ->capture_default_str();
  bool noSkeleton = false;
  renderCmd->add_flag("--no-skeleton", noSkeleton, "Draw the surface only");
  auto* drawSurface = renderCmd->add_flag_function(
      "--surface", [&render](int64_t) { render.draw = "surface"; },
      "Draw the shaded surface (the default)");
  auto* drawGrid = renderCmd->add_flag_function(
      "--grid", [&render](int64_t) { render.draw = "grid"; },
      "Draw the grid of ring and meridian curves instead (front blue, back red)");
  auto* drawBoth = renderCmd->add_flag_function(
      "--both", [&render](int64_t) { render.draw = "both"; }, "Draw the surface and the grid");
  drawSurface->excludes(drawGrid)->excludes(drawBoth);
  drawGrid->excludes(drawBoth);
  renderCmd->add_option("--background", render.background,
                        "Plain background colour: #rrggbb, r,g,b, white, black, grey or green");
  renderCmd->add_option("--reference", render.reference,
                        "Baseline PNG to compare with ({frame} allowed); exit 1 above the "
                        "threshold, writing a difference image");
  renderCmd
      ->add_option("--threshold", render.threshold,
                   "Largest accepted error of --reference (vtkImageDifference's "
                   "thresholded error, summed over the pixels)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  renderCmd->add_option("--diff", render.diff,
                        "Where the difference image goes (default: OUTPUT.diff.png)");
  renderCmd->add_flag("-q,--quiet", render.quiet, "No progress bar or notes on stderr");
  renderCmd
      ->add_option("--time-frames", render.timeFrames,
                   "Render this many more frames and print the mean frame time")
      ->check(CLI::Range(0, 1000));

  human::app::ExportArgs exportArgs;
  CLI::App* exportCmd = app.add_subcommand(
      "export",
      "Write the surface as a mesh with normals and per-segment groups: .obj, .stl (binary), "
      ".ply, .vtp or .glb (needs no display)");
  exportCmd->add_option("model", exportArgs.postures.model, "Model file (JSON)")->required();
  exportCmd
      ->add_option("-o,--output", exportArgs.output,
                   "Mesh file; {frame} or {frame:04} stand for the BVH frame number")
      ->required();
  human::app::addPostureOptions(exportCmd, exportArgs.postures);
  exportCmd->add_option("--samples", exportArgs.samples, "Samples per patch edge")
      ->check(CLI::Range(2, 64))
      ->capture_default_str();
  exportCmd
      ->add_option("--smoothing", exportArgs.smoothing,
                   "cardinal (the thesis's patches), subdivision or subdivision-interpolating")
      ->check(CLI::IsMember(smoothings))
      ->capture_default_str();
  exportCmd->add_flag("-q,--quiet", exportArgs.quiet, "No progress or notes on stderr");

  human::app::DigitizedArgs digitized;
  CLI::App* digitizedCmd = app.add_subcommand(
      "digitized",
      "Read the digitized description of thesis 7.3 ((segment rx ry rz (ring1 tz (x1 y1 ...) "
      "...)) into a model, or write a model's (needs no display)");
  digitizedCmd->add_option("model", digitized.model, "Model file (JSON)")->required();
  auto* readOpt = digitizedCmd->add_option("--read", digitized.read,
                                           "Digitized description to read into the model");
  digitizedCmd->add_option("-o,--output", digitized.output, "Where the new model goes (--read)")
      ->needs(readOpt);
  digitizedCmd->add_option("--write", digitized.write, "Write the model's digitized description")
      ->excludes(readOpt);

  human::app::BvhArgs bvhArgs;
  CLI::App* bvhCmd = app.add_subcommand(
      "bvh",
      "Show how a BVH file maps onto a model; write a frame's posture, the model fitted "
      "to the BVH skeleton, or the map (needs no display)");
  bvhCmd->add_option("bvh", bvhArgs.bvh, "BVH motion capture file")->required();
  bvhCmd->add_option("model", bvhArgs.model, "Model file (JSON)")->required();
  bvhCmd->add_option("--bvh-map", bvhArgs.map,
                     "Mapping file (docs/formats/bvh-map.md); default: the built-in map that "
                     "fits the joint names (CMU, Mixamo, or the figure's own)");
  bvhCmd->add_option("--frame", bvhArgs.frame, "Frame for --posture-out (0-based)")
      ->capture_default_str();
  bvhCmd->add_option("--posture-out", bvhArgs.postureOut, "Write that frame's posture file");
  bvhCmd->add_option("--fit-out", bvhArgs.fitOut,
                     "Write the model with its segment lengths fitted to the BVH skeleton");
  bvhCmd->add_option("--map-out", bvhArgs.mapOut, "Write the map in use as a mapping file");

  human::app::InfoArgs info;
  CLI::App* infoCmd = app.add_subcommand(
      "info", "Print counts, bounds, surface area and volume of a model (needs no display)");
  infoCmd->add_option("model", info.model, "Model file (JSON)")->required();
  infoCmd->add_option("--samples", info.samples, "Samples per patch edge")
      ->check(CLI::Range(2, 64))
      ->capture_default_str();
  infoCmd->add_flag("--json", info.json, "Machine-readable output");
  infoCmd
      ->add_option("--smoothing", info.smoothing,
                   "cardinal, subdivision or "
                   "subdivision-interpolating")
      ->check(CLI::IsMember(smoothings))
      ->capture_default_str();

  human::app::CompareArgs compare;
  std::string compareSize = "1500x800";
  CLI::App* compareCmd = app.add_subcommand(
      "compare",
      "Measure the cardinal surface against the Catmull-Clark surfaces of the same control net: "
      "control-point and surface distances, areas and volumes per segment, and build times");
  compareCmd->add_option("model", compare.model, "Model file (JSON)")->required();
  compareCmd
      ->add_option_function<std::vector<std::string>>(
          "--pose",
          [&compare](const std::vector<std::string>& items) {
            for (const std::string& item : items) compare.poses.push_back(parsePose(item));
          },
          "Set a segment's posture first: SEGMENT=RX[,RY[,RZ]] in degrees (repeatable); a knee "
          "at the thesis's joint angle A has RX = 180 - A")
      ->check(CLI::Validator(
          [](std::string& s) {
            try {
              parsePose(s);
              return std::string();
            } catch (const std::invalid_argument& e) {
              return std::string(e.what());
            }
          },
          "SEGMENT=RX[,RY[,RZ]]"));
  compareCmd->add_option("--samples", compare.samples, "Samples per patch edge")
      ->check(CLI::Range(2, 64))
      ->capture_default_str();
  compareCmd->add_option("--repeat", compare.repeat, "Timed builds of each surface (median)")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  compareCmd->add_flag("--json", compare.json, "Machine-readable output (SI units)");
  compareCmd->add_flag("--markdown", compare.markdown, "The tables as Markdown");
  compareCmd->add_option("--image", compare.image,
                         "Also render the three surfaces side by side to this PNG");
  compareCmd
      ->add_option("--view", compare.view, "View of the image: front, side, top or perspective")
      ->check(CLI::IsMember({"front", "side", "top", "perspective", "global"}))
      ->capture_default_str();
  compareCmd->add_option("--size", compareSize, "Image size WIDTHxHEIGHT")
      ->check(CLI::Validator(
          [&compare](std::string& s) { return parseSize(s, compare.width, compare.height); },
          "WxH"))
      ->capture_default_str();

  human::app::EditArgs edit;
  std::string editSize = "1280x800";
  CLI::App* editCmd = app.add_subcommand(
      "edit", "The interactive modeller: four views, the thesis's modes and pop-up menus");
  editCmd->add_option("model", edit.model, "Model file (JSON); default: the bundled figure");
  editCmd->add_option("--keys", edit.keys, "Key bindings file over the defaults (docs/keys.md)");
  editCmd->add_option("--slots", edit.slots,
                      "Directory of the numbered posture and shape files (POSTURE/SHAPE I/O)");
  editCmd->add_option("--save-as", edit.saveAs, "Where ctrl+s saves (default: the model file)");
  editCmd->add_option("--size", editSize, "Window size WIDTHxHEIGHT")
      ->check(CLI::Validator(
          [&edit](std::string& s) { return parseSize(s, edit.width, edit.height); }, "WxH"))
      ->capture_default_str();
  editCmd->add_option("--samples", edit.samples, "Surface samples per patch edge")
      ->check(CLI::Range(2, 64))
      ->capture_default_str();
  editCmd->add_option("--dwell", edit.dwell, "Seconds to hold the button on a menu item")
      ->check(CLI::Range(0.05, 5.0))
      ->capture_default_str();
  editCmd->add_option("--play", edit.play, "Replay a recorded event log once the window is open");
  editCmd->add_option("--record", edit.record, "Record the session's events into a log");
  editCmd->add_option("--screenshot", edit.screenshot, "Write the window as a PNG at the end");
  editCmd->add_flag("--exit", edit.exitAfterPlay,
                    "With --play: replay offscreen, write --screenshot and --save-as, exit "
                    "(needs no display)");
  editCmd->add_flag("--help-keys", edit.helpKeys, "Print the key bindings and the commands");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kBadInput;  // help and version are successes
  }

  if (*renderCmd) {
    render.skeleton = !noSkeleton;
    render.verbose = verbose;
    return human::app::runRender(render);
  }
  if (*compareCmd) {
    compare.verbose = verbose;
    return human::app::runCompare(compare);
  }
  if (*editCmd) {
    edit.verbose = verbose;
    return human::app::runEdit(edit);
  }
  if (*exportCmd) return human::app::runExport(exportArgs);
  if (*digitizedCmd) return human::app::runDigitized(digitized);
  if (*bvhCmd) {
    bvhArgs.fit = !bvhArgs.fitOut.empty();
    return human::app::runBvh(bvhArgs);
  }
  return human::app::runInfo(info);
}

}  // namespace

int main(int argc, char** argv) {
  // Every exception ends here: bad input is 2, anything else 3. The private X server, if one
  // was started, has already been stopped by its destructor during unwinding.
  try {
    return run(argc, argv);
  } catch (const human::ParseError& e) {
    std::fprintf(stderr, "human: %s\n", e.what());
    return kBadInput;
  } catch (const human::ModelError& e) {
    std::fprintf(stderr, "human: %s\n", e.what());
    return kBadInput;
  } catch (const human::widgets::OutputError& e) {
    std::fprintf(stderr, "human: %s\n", e.what());
    return kBadInput;
  } catch (const human::app::XServerError& e) {
    std::fprintf(stderr, "human: %s\n", e.what());
    return kInternal;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "human: internal error: %s\n", e.what());
    return kInternal;
  } catch (...) {
    std::fprintf(stderr, "human: internal error\n");
    return kInternal;
  }
}
