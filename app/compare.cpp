// human compare: the cardinal surface against the Catmull-Clark surfaces of the same control
// net, per segment and for the whole figure, with the time each takes at equal vertex count.
#include "human/compare.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "commands.h"
#include "human/json.h"
#include "human/log.h"
#include "human/subdivision.h"
#include "human/tessellate.h"
#include "human/widgets/private_x_server.h"
#include "human/widgets/side_by_side.h"

namespace human::app {
namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

// One surface made `repeat` more times after its first build, each timed.
struct Timed {
  double first = 0;     ///< the first build, topology included
  double median = 0;    ///< of the later builds (topology kept)
  double topology = 0;  ///< subdivision: refiner, stencils, factorisation
  double solve = 0;     ///< interpolating: median cage solve
};

template <class Build>
Timed time(int repeat, Build&& build) {
  Timed t;
  auto start = Clock::now();
  build();
  t.first = std::chrono::duration<double>(Clock::now() - start).count();
  std::vector<double> runs;
  for (int k = 0; k < repeat; ++k) {
    start = Clock::now();
    build();
    runs.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  }
  t.median = median(runs);
  return t;
}

struct Surface {
  Smoothing smoothing;
  const char* caption;
  const Mesh* mesh;
  SurfaceComparison c;
  Timed t;
};

std::string fmt(const char* f, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, f, v);
  return buffer;
}

// Distances in mm, areas in cm^2, volumes in cm^3 (the model is in metres).
std::string mm(double m) { return fmt("%.2f", 1e3 * m); }
std::string cm2(double m2) { return fmt("%.1f", 1e4 * m2); }
std::string cm3(double m3) { return fmt("%.1f", 1e6 * m3); }

using Json = human::json::Value;

Json toJson(const Distances& d) {
  Json j = Json::object();
  j["max"] = Json::of(d.max);
  j["rms"] = Json::of(d.rms);
  j["count"] = Json::of(d.count);
  return j;
}

// Each vertex's distance (mm) to the nearest point of the same chain of `reference`.
std::vector<double> distancesTo(const Mesh& mesh, const Mesh& reference, int chains) {
  std::vector<TriangleDistance> trees;
  for (int c = 0; c < chains; ++c) trees.emplace_back(reference, c);
  std::vector<double> d(mesh.positions.size());
  for (size_t v = 0; v < d.size(); ++v) {
    d[v] = 1e3 * trees[mesh.chainOfVertex[v]].distance(mesh.positions[v]);
  }
  return d;
}

// The three surfaces side by side, coloured by their distance from the cardinal one.
void renderImage(const CompareArgs& args, const Body& body, const std::vector<Surface>& s) {
  const Mesh& card = *s[0].mesh;
  const int chains = static_cast<int>(body.chains().size());
  widgets::SideBySideOptions o;
  o.width = args.size.width;
  o.height = args.size.height;
  o.view = args.view.view;
  std::vector<widgets::SideBySidePanel> panels(3);
  panels[0] = {&card, "cardinal (thesis 4.1)\nthrough every control point", {}};
  panels[1] = {s[1].mesh,
               "Catmull-Clark limit of the same net (OpenSubdiv)\ncontrol points off by up to " +
                   mm(s[1].c.controlPointsAll.max) + " mm",
               distancesTo(*s[1].mesh, card, chains)};
  panels[2] = {s[2].mesh,
               "Catmull-Clark, cage solved to interpolate\nup to " + mm(s[2].c.toReferenceAll.max) +
                   " mm from the cardinal surface",
               distancesTo(*s[2].mesh, card, chains)};
  double top = 0;
  for (double d : panels[1].values) top = std::max(top, d);
  o.distanceMax = top <= 10 ? std::max(1.0, std::ceil(top)) : 5 * std::ceil(top / 5);
  std::optional<widgets::PrivateXServer> xserver;
  if (widgets::PrivateXServer::needed()) {
    xserver.emplace(args.size.width, args.size.height, logs(LogLevel::Detail));
  }
  widgets::renderSideBySide(body, panels, o, args.image);
}

void printJson(const CompareArgs& args, const Body& body, const std::vector<Surface>& s,
               int repeat) {
  const Mesh& card = *s[0].mesh;
  const size_t vertices = card.positions.size();
  Json j = Json::object();
  j["file"] = Json::of(args.model);
  j["name"] = Json::of(body.name);
  j["samples"] = Json::of(args.samples);
  j["vertices"] = Json::of(vertices);
  j["triangles"] = Json::of(card.triangles.size());
  j["units"] = Json::of("m, m^2, m^3, s");
  for (const Surface& x : s) {
    Json e = Json::object();
    e["controlPoints"] = toJson(x.c.controlPointsAll);
    e["toCardinal"] = toJson(x.c.toReferenceAll);
    e["area"] = Json::of(x.c.area);
    e["volume"] = Json::of(x.c.volume);
    Json& seconds = e["seconds"];
    seconds["first"] = Json::of(x.t.first);
    seconds["median"] = Json::of(x.t.median);
    seconds["runs"] = Json::of(repeat);
    if (x.smoothing != Smoothing::Cardinal) seconds["topology"] = Json::of(x.t.topology);
    if (x.smoothing == Smoothing::SubdivisionInterpolating) seconds["solve"] = Json::of(x.t.solve);
    Json& segments = e["segments"] = Json::array();
    for (int k = 0; k < body.size(); ++k) {
      Json g = Json::object();
      g["name"] = Json::of(body.segment(k).name);
      g["controlPoints"] = toJson(x.c.controlPoints[k]);
      g["toCardinal"] = toJson(x.c.toReference[k]);
      g["area"] = Json::of(x.c.measures[k].area);
      g["volume"] = Json::of(x.c.measures[k].volume);
      segments.push(std::move(g));
    }
    j["surfaces"][smoothingName(x.smoothing)] = std::move(e);
  }
  std::cout << json::dump(j, 2) << "\n";
}

// The table: one row a segment, then the whole figure.
void printTable(const CompareArgs& args, const Body& body, const std::vector<Surface>& s) {
  const Mesh& card = *s[0].mesh;
  const size_t vertices = card.positions.size();
  const std::string name = body.name.empty() ? "(unnamed)" : body.name;
  const std::string file = std::filesystem::path(args.model).filename().string();
  const std::vector<std::string> head = {"segment",
                                         "ctrl card",
                                         "ctrl subd max/rms",
                                         "ctrl interp",
                                         "subd-card max/rms",
                                         "interp-card max/rms",
                                         "area card",
                                         "subd",
                                         "interp",
                                         "vol card",
                                         "subd",
                                         "interp"};
  std::vector<std::vector<std::string>> rows;
  auto row = [&](const std::string& label, const Distances* cp[3], const Distances* to[3],
                 const double area[3], const double vol[3]) {
    rows.push_back({label, mm(cp[0]->max), mm(cp[1]->max) + " / " + mm(cp[1]->rms), mm(cp[2]->max),
                    mm(to[1]->max) + " / " + mm(to[1]->rms),
                    mm(to[2]->max) + " / " + mm(to[2]->rms), cm2(area[0]), cm2(area[1]),
                    cm2(area[2]), cm3(vol[0]), cm3(vol[1]), cm3(vol[2])});
  };
  for (int k = 0; k < body.size(); ++k) {
    if (s[0].c.controlPoints[k].count == 0) continue;
    const Distances* cp[3] = {&s[0].c.controlPoints[k], &s[1].c.controlPoints[k],
                              &s[2].c.controlPoints[k]};
    const Distances* to[3] = {&s[0].c.toReference[k], &s[1].c.toReference[k],
                              &s[2].c.toReference[k]};
    const double area[3] = {s[0].c.measures[k].area, s[1].c.measures[k].area,
                            s[2].c.measures[k].area};
    const double vol[3] = {s[0].c.measures[k].volume, s[1].c.measures[k].volume,
                           s[2].c.measures[k].volume};
    row(body.segment(k).name, cp, to, area, vol);
  }
  {
    const Distances* cp[3] = {&s[0].c.controlPointsAll, &s[1].c.controlPointsAll,
                              &s[2].c.controlPointsAll};
    const Distances* to[3] = {&s[0].c.toReferenceAll, &s[1].c.toReferenceAll,
                              &s[2].c.toReferenceAll};
    const double area[3] = {s[0].c.area, s[1].c.area, s[2].c.area};
    const double vol[3] = {s[0].c.volume, s[1].c.volume, s[2].c.volume};
    row(args.markdown ? "**whole figure**" : "whole figure", cp, to, area, vol);
  }

  std::printf("%s%s (%s): %s vertices and %s triangles in each surface, %d x %d samples a patch\n",
              args.markdown ? "" : "human compare: ", name.c_str(), file.c_str(),
              std::to_string(vertices).c_str(), std::to_string(card.triangles.size()).c_str(),
              args.samples, args.samples);
  std::printf(
      "%sctrl: control points to each surface; X-card: between that surface and the cardinal one, "
      "both ways, RMS weighted by area. Distances in mm, areas in cm^2, volumes in cm^3.\n\n",
      args.markdown ? "" : "  ");
  if (args.markdown) {
    auto line = [](const std::vector<std::string>& cells) {
      std::string out = "|";
      for (const std::string& c : cells) out += " " + c + " |";
      std::printf("%s\n", out.c_str());
    };
    line(head);
    std::vector<std::string> rule(head.size(), "---:");
    rule[0] = "---";
    line(rule);
    for (const auto& r : rows) line(r);
  } else {
    std::vector<size_t> width(head.size());
    for (size_t c = 0; c < head.size(); ++c) {
      width[c] = head[c].size();
      for (const auto& r : rows) width[c] = std::max(width[c], r[c].size());
    }
    auto line = [&](const std::vector<std::string>& cells) {
      std::string out;
      for (size_t c = 0; c < cells.size(); ++c) {
        const std::string pad(width[c] - cells[c].size(), ' ');
        out += c == 0 ? cells[c] + pad : "  " + pad + cells[c];
      }
      std::printf("%s\n", out.c_str());
    };
    line(head);
    for (const auto& r : rows) line(r);
  }
}

void printTimes(const CompareArgs& args, const std::vector<Surface>& s, int repeat) {
  const size_t vertices = s[0].mesh->positions.size();
  const double base = s[0].t.median;
  std::printf(
      "\n%sTime to make each surface at equal vertex count (%zu vertices), median of %d "
      "builds:\n\n",
      args.markdown ? "" : "", vertices, repeat);
  if (args.markdown) {
    std::printf("| surface | build | per vertex | against cardinal | made once per topology |\n");
    std::printf("|---|---:|---:|---:|---|\n");
  }
  for (const Surface& x : s) {
    const std::string once =
        x.smoothing == Smoothing::Cardinal
            ? std::string("layout only")
            : fmt("%.0f ms: refiner and limit stencils", 1e3 * x.t.topology) +
                  (x.smoothing == Smoothing::SubdivisionInterpolating ? ", cage factorisation"
                                                                      : "");
    const std::string build = fmt("%.3f ms", 1e3 * x.t.median);
    const std::string per = fmt("%.1f ns", 1e9 * x.t.median / static_cast<double>(vertices));
    const std::string ratio = x.smoothing == Smoothing::Cardinal
                                  ? std::string("1")
                                  : fmt("%.1fx slower", x.t.median / base);
    const std::string label = std::string(smoothingName(x.smoothing)) +
                              (x.smoothing == Smoothing::SubdivisionInterpolating
                                   ? fmt(" (solve %.3f ms)", 1e3 * x.t.solve)
                                   : "");
    if (args.markdown) {
      std::printf("| %s | %s | %s | %s | %s |\n", label.c_str(), build.c_str(), per.c_str(),
                  ratio.c_str(), once.c_str());
    } else {
      std::printf("  %-44s %10s %9s a vertex  %-12s  once: %s\n", label.c_str(), build.c_str(),
                  per.c_str(), ratio.c_str(), once.c_str());
    }
  }
}

}  // namespace

int runCompare(const CompareArgs& args) {
  const Body body = loadModel(args.model, args.poses);
  const int repeat = std::max(args.repeat, 1);

  Tessellator cardinal(args.samples);
  SubdivisionSurface approx(args.samples, false), interp(args.samples, true);
  std::vector<Surface> s = {
      {Smoothing::Cardinal, "cardinal", nullptr, {}, {}},
      {Smoothing::Subdivision, "subdivision", nullptr, {}, {}},
      {Smoothing::SubdivisionInterpolating, "interpolating", nullptr, {}, {}},
  };
  s[0].t = time(repeat, [&] { s[0].mesh = &cardinal.build(body); });
  s[1].t = time(repeat, [&] { s[1].mesh = &approx.build(body); });
  std::vector<double> solves;
  s[2].t = time(repeat, [&] {
    s[2].mesh = &interp.build(body);
    solves.push_back(interp.stats().solveSeconds);
  });
  // The first build of each subdivision surface made its topology; later ones reused it.
  s[1].t.topology = approx.stats().topologySeconds;
  s[2].t.topology = interp.stats().topologySeconds;
  s[2].t.solve = median(solves);
  for (Surface& x : s) x.c = compareSurfaces(body, *x.mesh, *s[0].mesh);

  if (!args.image.empty()) renderImage(args, body, s);
  if (args.json) {
    printJson(args, body, s, repeat);
    return kOk;
  }
  printTable(args, body, s);
  printTimes(args, s, repeat);
  return kOk;
}

}  // namespace human::app
