#include "commands.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "human/editor.h"
#include "human/io.h"
#include "human/log.h"
#include "human/mesh.h"
#include "human/model_load.h"
#include "human/shapes.h"
#include "human/subdivision.h"
#include "human/tessellate.h"
#include "human/units.h"
#include "human/widgets/commands.h"
#include "human/widgets/modeller_window.h"
#include "human/widgets/private_x_server.h"

namespace human::app {
// 92160 -> "92,160"
std::string grouped(long long v) {
  std::string digits = std::to_string(v < 0 ? -v : v), out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return v < 0 ? "-" + out : out;
}

namespace {

struct Counts {
  int segments = 0, chains = 0, rings = 0, points = 0;
};

Counts count(const human::Body& body) {
  Counts c;
  c.segments = body.size();
  c.chains = static_cast<int>(body.chains().size());
  for (const human::Segment& s : body.segments()) {
    c.rings += static_cast<int>(s.rings.size());
    for (const human::Ring& r : s.rings) c.points += static_cast<int>(r.points.size());
  }
  return c;
}

}  // namespace

namespace {

human::LoadedModel load(const std::string& path, const std::vector<PoseOverride>& poses = {}) {
  human::LoadedModel m =
      human::loadModelWithShapes(path, [&](human::Body& body, std::vector<std::string>& notes) {
        for (const PoseOverride& p : poses) {
          const int s = body.find(p.segment);
          if (s < 0) throw human::ModelError("no segment named \"" + p.segment + "\"");
          const human::ClampReport r = body.setPose(
              s, human::radians(Eigen::Vector3d(p.degrees[0], p.degrees[1], p.degrees[2])));
          for (const auto& c : r.items) {
            char buf[300];
            std::snprintf(buf, sizeof buf, "%s: %s %s %g degrees is outside its limits, set to %g",
                          path.c_str(), p.segment.c_str(), "rx\0ry\0rz" + 3 * c.axis,
                          human::degrees(c.requested), human::degrees(c.applied));
            notes.push_back(buf);
          }
        }
      });
  for (const std::string& n : m.notes) human::log(human::LogLevel::Note, "%s", n.c_str());
  return m;
}

}  // namespace

human::Body loadModel(const std::string& path, const std::vector<PoseOverride>& poses) {
  return load(path, poses).body;
}

int runInfo(const InfoArgs& args) {
  const human::Body body = load(args.model).body;
  human::Surfacer surfacer(args.smoothing, args.samples);
  const human::Mesh& mesh = surfacer.build(body);
  const human::MeshMeasures m = human::measure(mesh);
  const Counts c = count(body);
  const int patches = surfacer.patches();

  if (args.json) {
    nlohmann::ordered_json j;
    j["file"] = args.model;
    j["name"] = body.name;
    j["segments"] = c.segments;
    j["chains"] = c.chains;
    j["rings"] = c.rings;
    j["points"] = c.points;
    j["patches"] = patches;
    j["samples"] = args.samples;
    j["smoothing"] = human::smoothingName(args.smoothing);
    j["vertices"] = mesh.positions.size();
    j["triangles"] = mesh.triangles.size();
    j["bounds"] = {{"min", {m.boundsMin.x(), m.boundsMin.y(), m.boundsMin.z()}},
                   {"max", {m.boundsMax.x(), m.boundsMax.y(), m.boundsMax.z()}}};
    j["area"] = m.area;
    j["volume"] = m.volume;
    j["boundaryEdges"] = m.boundaryEdges;
    j["nonManifoldEdges"] = m.nonManifoldEdges;
    std::cout << j.dump(2) << "\n";
    return kOk;
  }

  const Eigen::Vector3d size = m.boundsMax - m.boundsMin;
  auto row = [](const char* label, const std::string& value) {
    std::printf("%-16s %s\n", label, value.c_str());
  };
  auto fmt = [](const char* f, auto... v) {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, f, v...);
    return std::string(buffer);
  };
  row("model", (body.name.empty() ? "(unnamed)" : body.name) + "  (" + args.model + ")");
  row("segments", grouped(c.segments));
  row("chains", grouped(c.chains));
  row("rings", grouped(c.rings));
  row("control points", grouped(c.points));
  row("patches", grouped(patches));
  row("smoothing", human::smoothingName(args.smoothing));
  row("vertices", grouped(static_cast<long long>(mesh.positions.size())) +
                      fmt("  (%d x %d samples a patch)", args.samples, args.samples));
  row("triangles", grouped(static_cast<long long>(mesh.triangles.size())));
  row("bounds x", fmt("%+.4f .. %+.4f m", m.boundsMin.x(), m.boundsMax.x()));
  row("bounds y", fmt("%+.4f .. %+.4f m", m.boundsMin.y(), m.boundsMax.y()));
  row("bounds z", fmt("%+.4f .. %+.4f m", m.boundsMin.z(), m.boundsMax.z()));
  row("size", fmt("%.4f x %.4f x %.4f m", size.x(), size.y(), size.z()));
  row("surface area", fmt("%.4f m^2", m.area));
  row("volume", fmt("%.5f m^3  (sum over the closed chains)", m.volume));
  row("boundary edges", grouped(m.boundaryEdges));
  row("non-manifold", grouped(m.nonManifoldEdges));
  return kOk;
}

namespace {

// $XDG_<kind>_HOME, else ~/<fallback>.
std::string xdgDir(const char* variable, const char* fallback) {
  const char* v = std::getenv(variable);
  if (v && *v) return v;
  const char* home = std::getenv("HOME");
  return std::string(home && *home ? home : ".") + "/" + fallback;
}

}  // namespace

int runEdit(const EditArgs& args) {
  namespace hw = human::widgets;
  hw::KeyBindings keys = hw::KeyBindings::defaults();
  try {
    if (!args.keys.empty()) {
      keys.load(args.keys);
    } else {
      const std::string user = xdgDir("XDG_CONFIG_HOME", ".config") + "/human/keys.json";
      if (std::filesystem::exists(user)) keys.load(user);
    }
  } catch (const hw::BindingError& e) {
    human::log(human::LogLevel::Error, "%s", e.what());
    return kBadInput;
  }
  if (args.helpKeys) {
    for (const hw::CommandInfo& c : hw::commandTable()) {
      std::string chords;
      for (const std::string& k : keys.keysFor(c.name)) chords += (chords.empty() ? "" : ", ") + k;
      std::printf("%-22s %-16s %s\n", c.name, chords.empty() ? "-" : chords.c_str(), c.description);
    }
    return kOk;
  }

  // No model named: the bundled default figure, from the source tree or the working directory.
  std::string model = args.model;
  if (model.empty()) {
    model = std::filesystem::exists("data/default.json")
                ? "data/default.json"
                : std::string(HUMAN_DATA_DIR) + "/default.json";
  }
  const human::LoadedModel loaded = load(model);
  const human::Body& body = loaded.body;

  hw::ModellerOptions options;
  options.slotDirectory =
      args.slots.empty() ? xdgDir("XDG_DATA_HOME", ".local/share") + "/human/slots" : args.slots;
  options.menuDwellSeconds = args.dwell;
  options.samples = args.samples;

  hw::EditOptions edit;
  edit.width = args.size.width;
  edit.height = args.size.height;
  edit.play = args.play;
  edit.record = args.record;
  edit.screenshot = args.screenshot;
  edit.exitAfterPlay = args.exitAfterPlay;
  if (args.exitAfterPlay && args.play.empty()) {
    human::log(human::LogLevel::Error, "--exit needs --play LOG");
    return kBadInput;
  }
  if (args.exitAfterPlay) edit.saveModel = args.saveAs;

  std::optional<hw::PrivateXServer> xserver;
  if (hw::PrivateXServer::needed()) {
    if (!args.exitAfterPlay) {
      human::log(human::LogLevel::Error,
                 "edit needs a display and DISPLAY is not set (run it on an X desktop, or "
                 "replay a log without one: --play LOG --exit --screenshot PNG)");
      return kBadInput;
    }
    xserver.emplace(args.size.width, args.size.height, args.verbose);
  }
  // MOVE JOINT and loaded postures shape the joints with the model's standard shapes.
  hw::runModeller(
      human::Document(body, args.saveAs.empty() ? model : args.saveAs, model, loaded.shapes),
      options, keys, edit);
  return kOk;
}

}  // namespace human::app
