// Tubes of cardinal patches over each chain (thesis 4.3.1-4.3.2), tessellated into one mesh.
#pragma once

#include <memory>

#include "human/basis.h"
#include "human/body.h"
#include "human/change.h"
#include "human/mesh.h"

namespace human {

/// The m x n table T of one chain in world coordinates, with one phantom ring added at each
/// end (so that every ring of the body lies on the surface). A ring whose points coincide is a
/// pole: its phantom neighbour is the next ring turned half way round, which closes the tube
/// smoothly; an open end is extended linearly.
struct ChainTable {
  int rings = 0, points = 0;       ///< m (without phantoms) and n
  std::vector<Eigen::Vector3d> p;  ///< (m + 2) x n, row r + 1 is ring r
  std::vector<int> segmentOfRing;  ///< m + 2 entries
  bool closedStart = false, closedEnd = false;
  /// Ring in -1..m, point taken mod n.
  const Eigen::Vector3d& at(int ring, int point) const {
    const int j = ((point % points) + points) % points;
    return p[static_cast<size_t>(ring + 1) * points + j];
  }
};

/// Builds the world-space table of a chain.
ChainTable chainTable(const Body& body, const Chain& chain,
                      const std::vector<Eigen::Isometry3d>& world);
/// The same into `t`, reusing its memory (for what is made again on every event).
void chainTable(const Body& body, const Chain& chain, const std::vector<Eigen::Isometry3d>& world,
                ChainTable& t);

/// The 4 x 4 control points of patch (i, j) of a table: rings i-1..i+2 and points j-1..j+2
/// taken modulo n (figure 4-7). Patch i spans ring i to ring i+1.
PatchControl extractPatch(const ChainTable& t, int i, int j);

/// Turns a body into a mesh; keeps what it made so that after a change only the patches whose
/// control points moved relative to each other are evaluated again, and what moved rigidly is
/// only transformed.
class Tessellator {
 public:
  /// `samples` per patch edge, at least 2 (9 gives 9 x 9 samples a patch).
  explicit Tessellator(int samples = 9);
  ~Tessellator();
  Tessellator(const Tessellator&) = delete;
  Tessellator& operator=(const Tessellator&) = delete;

  /// Evaluates everything from scratch. Validates the body first.
  const Mesh& build(const Body& body);
  /// Brings the mesh up to date with the body, evaluating only what changed shape. Falls back
  /// to build() when the ring or point counts, the tree or the tension changed.
  const Mesh& update(const Body& body);
  /// The same, told what changed since the last build or update (the Editor's record), so
  /// nothing is compared: only the rings and placements the record names are looked at.
  const Mesh& update(const Body& body, const BodyChange& change);
  const Mesh& mesh() const;

  /// Work done by the last build or update.
  struct Stats {
    int patchesEvaluated = 0;
    int patchesTransformed = 0;
    int patchesTotal = 0;
    bool full = false;
  };
  const Stats& stats() const;
  /// The vertex ranges [begin, end) the last build or update wrote (positions and normals);
  /// every other vertex is as it was.
  const std::vector<std::pair<int, int>>& written() const;
  int samples() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace human
