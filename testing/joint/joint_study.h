// The knee and elbow studies of thesis 6.2: making standard shapes by the rules of 6.1, and
// sweeping a joint to measure volume, folding and self-intersection.
#pragma once

#include <string>
#include <vector>

#include "human/body.h"
#include "human/shapes.h"

namespace human::study {

/// A joint to study: the two segments and the flexion angle's sign and range.
struct JointSpec {
  std::string parent, child;
  double flexionSign = 1;            ///< +1 when a positive rx closes the joint (knee), -1 (elbow)
  std::vector<double> standardsDeg;  ///< flexion angles of the standards (0 = straight)
};

/// Reshapes the two segments of `body` (already posed at `flexion`, radians, >= 0) by the rules
/// of thesis 6.1: the rings near the joint tilt toward the bisecting plane and move toward the
/// joint, sy grows so that the points keep their distance from the axis, and what would pass
/// through the bisecting plane is drawn back to it, widening the ring to keep its area.
void shapeJoint(Body& body, const JointSpec& spec, double flexion);

/// The standards of a joint, made with shapeJoint() from the body's raw rings.
JointShapes makeStandards(const Body& body, const JointSpec& spec);

/// What one angle of a sweep measured.
struct SweepRow {
  double flexionDeg = 0;
  double volumeRatio = 0;  ///< the two segments' volume over the straight limb's
  double ringGap = 0;      ///< smallest gap between consecutive rings (negative: folding)
  bool folding = false;
  long long intersections = 0;  ///< pairs of triangles that cut each other
};

/// Sweeps the joint from straight to `maxDeg` in `stepDeg` steps. With `shapes` null the rings
/// stay raw (no interpolation).
std::vector<SweepRow> sweep(const Body& body, const JointSpec& spec, const JointShapes* shapes,
                            double maxDeg, double stepDeg, int samples = 9);

/// For a posed body: the bands (ring index along the two segments' tube) of each pair of
/// intersecting triangles, with counts.
std::vector<std::pair<std::pair<int, int>, int>> intersectionRings(const Body& body,
                                                                   const JointSpec& spec);

/// The parent and child segments alone as one closed tube, where they stand in `body`.
Body jointRegion(const Body& body, int parent, int child);

/// The same standards restricted to those at the given flexion angles (degrees).
JointShapes subset(const JointShapes& all, const JointSpec& spec, const std::vector<double>& deg);

}  // namespace human::study
