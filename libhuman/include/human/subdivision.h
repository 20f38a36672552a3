// The same control net smoothed by Catmull-Clark subdivision (OpenSubdiv), so that it can be
// compared with the cardinal surface; and one switch over all the ways of making a surface.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "human/body.h"
#include "human/mesh.h"

namespace human {

/// How a surface is made from the control points.
enum class Smoothing {
  Cardinal,                  ///< the thesis's cardinal patches: through every control point
  Subdivision,               ///< Catmull-Clark limit surface of the control net taken as cage
  SubdivisionInterpolating,  ///< Catmull-Clark limit of a cage solved to pass through the points
  Joined,  ///< the cardinal tubes cut back and joined by sleeves: one closed surface
};

/// "cardinal", "subdivision", "subdivision-interpolating" or "joined"; nullopt for anything else.
std::optional<Smoothing> parseSmoothing(const std::string& name);
/// The name parseSmoothing() reads.
const char* smoothingName(Smoothing s);

/// The Catmull-Clark limit surface of every chain's control net, in the layout of the cardinal
/// Tessellator: the same vertices at the same (u, v) chain parameters, the same triangles,
/// segment ids and chains, with normals from the limit surface's analytic derivatives.
///
/// The cage of a chain is its rings x points as quads; a pole ring at a chain's end becomes one
/// vertex with a fan of triangles, as the cardinal surface closes it, so closed chains stay
/// closed; open ends are boundaries (VTX_BOUNDARY_EDGE_ONLY). The topology (OpenSubdiv's
/// refiner and the limit stencils of every vertex) is made once and reused for as long as the
/// ring and point counts stay the same; then only the stencils are applied to the moved points.
///
/// With `interpolating`, the cage is solved (least squares, Eigen's sparse QR, factorised with
/// the topology) so that the limit surface passes through every control point.
class SubdivisionSurface {
 public:
  /// `samples` per patch edge as for Tessellator (2..65).
  explicit SubdivisionSurface(int samples = 9, bool interpolating = false);
  ~SubdivisionSurface();
  SubdivisionSurface(const SubdivisionSurface&) = delete;
  SubdivisionSurface& operator=(const SubdivisionSurface&) = delete;

  /// Validates the body, makes the topology when it is new, and evaluates the surface.
  const Mesh& build(const Body& body);
  const Mesh& mesh() const;
  /// The cage used by the last build, world coordinates: the control points themselves, or the
  /// solved points when interpolating. Chain by chain, ring by ring; a pole is one vertex.
  const std::vector<Eigen::Vector3d>& cage() const;
  /// The mesh vertex at each cage vertex's control point (ring i, point j), in cage order.
  const std::vector<int>& controlVertices() const;

  /// What the last build did and how long its parts took.
  struct Stats {
    bool topologyBuilt = false;  ///< the refiner and stencils were (re)made by this build
    int cageVertices = 0, cageFaces = 0;
    int64_t stencilWeights = 0;  ///< control-point weights over all vertex stencils
    double topologySeconds = 0;  ///< the last topology made: refiner, stencils, factorisation
    double solveSeconds = 0;     ///< interpolating only: the cage solve
    double evaluateSeconds = 0;  ///< applying the stencils: positions, derivatives, normals
    double maxResidual = 0;      ///< interpolating only: largest |limit - control point|
  };
  const Stats& stats() const;
  int samples() const;
  bool interpolating() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct JoinedSurface;

/// Makes the surface with any Smoothing, keeping its topology between calls.
class Surfacer {
 public:
  explicit Surfacer(Smoothing smoothing = Smoothing::Cardinal, int samples = 9);
  ~Surfacer();
  Surfacer(const Surfacer&) = delete;
  Surfacer& operator=(const Surfacer&) = delete;

  /// The body's surface; the cardinal path updates incrementally after the first build.
  const Mesh& build(const Body& body);
  const Mesh& mesh() const;
  Smoothing smoothing() const { return smoothing_; }
  /// Patches of the last build: cardinal patches, or faces of the subdivision cage.
  int patches() const;
  /// The last joined surface with its plan (Smoothing::Joined), or nullptr.
  const JoinedSurface* joined() const;

 private:
  Smoothing smoothing_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace human
