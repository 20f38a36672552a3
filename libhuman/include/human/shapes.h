// The joint problem (thesis 4.3.3, 5.3, 7.1): standard shapes of the two segments at a joint,
// keyed by the joint's orientation, and SHAPE(orientation), which interpolates them.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "human/body.h"
#include "human/read_file.h"

namespace human {

/// An orientation parameter a joint's shape depends on (thesis 4.3.3 and 7.1).
enum class ShapeParameter { ChildRx, ChildRy, ChildRz, ParentRz };

/// How SHAPE combines the standards.
enum class Interpolator {
  Multilinear,    ///< bilinear over a grid (5.3), linear in 1-D, multilinear in more
  InverseSquare,  ///< the inverse-square weights of 5.3 over the cell's corners
  Cubic,          ///< interpolating cubic over the grid (4.1 with k = 1), tensor product in n-D
  RadialBasis,    ///< scattered standards: cubic radial basis functions with a linear term
};

const char* toString(ShapeParameter p);
const char* toString(Interpolator m);
/// Parses the names toString() gives; returns false on an unknown name.
bool parseShapeParameter(const std::string& s, ShapeParameter* out);
bool parseInterpolator(const std::string& s, Interpolator* out);

/// One standard: the full shape state of the joint's segments at one orientation.
/// The state is, for the parent then the child, for each ring: tz, tilt, twist, sx, sy, then
/// x, y of every point (the layout shapeStateOf() makes).
struct StandardShape {
  Eigen::VectorXd key;  ///< one value a parameter, radians
  std::vector<double> state;
  std::string label;
};

/// The shape state of `segments` as one vector.
std::vector<double> shapeStateOf(const Body& body, const std::vector<int>& segments);
/// Writes a shape state into `segments`; with `mirrored`, the mirror image (x -> -x, twist
/// negated, points reversed so that they stay counter-clockwise). Throws ModelError when the
/// state does not fit the segments' rings.
void setShapeState(Body& body, const std::vector<int>& segments, const std::vector<double>& state,
                   bool mirrored = false);

/// What SHAPE did to an orientation outside the standards' range.
struct ShapeClamp {
  int parameter;
  double requested, applied;  ///< radians, after wrapping by whole turns
};

/// The standards of one joint and the choice of how to interpolate them.
class JointShapes {
 public:
  std::string child, parent;  ///< the joint is the child's proximal joint
  std::vector<ShapeParameter> parameters;
  std::vector<StandardShape> standards;
  Interpolator method = Interpolator::InverseSquare;
  bool enabled = true;    ///< off: the body keeps its raw rings (no interpolation)
  bool mirrored = false;  ///< the standards are those of the mirror-image joint
  /// The layout of every state: the parent's and the child's ring counts, then the point count
  /// of each ring (parent's rings first).
  std::vector<size_t> ringsPerSegment, pointsPerRing;

  /// Takes the layout from the two segments in the body.
  void takeLayoutFrom(const Body& body);

  /// Checks the standards and precomputes what SHAPE needs (the grid, the radial weights).
  /// Grid methods need one standard at every node of a grid of keys; every method needs at
  /// least one standard, all of one state size, and distinct keys. Throws ModelError.
  void prepare();
  bool prepared() const { return prepared_; }

  /// SHAPE(orientation): the interpolated state. Each parameter is first moved by whole turns
  /// toward the standards' range, then clamped to it; clamps are reported in `clamps`.
  std::vector<double> shape(const Eigen::VectorXd& orientation,
                            std::vector<ShapeClamp>* clamps = nullptr) const;

  /// The joint's orientation in the body, one value a parameter (mirrored when `mirrored`).
  Eigen::VectorXd orientationOf(const Body& body) const;
  /// Parent and child segment indices in the body; throws ModelError if absent or unrelated.
  std::vector<int> segmentsIn(const Body& body) const;

  /// SHAPE at the body's posture, written into the two segments (when enabled).
  std::vector<ShapeClamp> apply(Body& body) const;
  /// The two segments' state in the terms of the standards (mirrored back when `mirrored`):
  /// what a standard made from the body as it is would hold.
  std::vector<double> stateOf(const Body& body) const;
  /// Writes a state in the standards' terms into the two segments (mirrored when `mirrored`).
  void setStateOf(Body& body, const std::vector<double>& state) const;
  /// The standard whose key is `key` (within 1e-9 radians in every parameter), or -1.
  int standardAt(const Eigen::VectorXd& key) const;
  /// The parent's and the child's posture angles with the joint at `key` (the other angles as
  /// the body has them): the inverse of orientationOf().
  void posesAt(const Body& body, const Eigen::VectorXd& key, Eigen::Vector3d* parentPose,
               Eigen::Vector3d* childPose) const;
  /// The joint's name for people ("right knee"); the child's name when empty.
  std::string label;

  /// Thesis 6.2: a new standard at a new orientation, interpolated from the existing ones,
  /// to be edited and added with addStandard().
  StandardShape interpolateStandard(const Eigen::VectorXd& key, const std::string& label) const;
  /// Adds (or, at an existing key, replaces) a standard and prepares again.
  void addStandard(StandardShape s);

 private:
  mutable std::pair<int, int> resolved_{-1, -1};  // parent, child indices segmentsIn found
  bool prepared_ = false;
  std::vector<std::vector<double>> axes_;  // sorted distinct key values per parameter
  std::vector<int> node_;                  // grid node (row-major over axes) -> standard
  Eigen::VectorXd scale_;                  // per parameter, for the radial basis distance
  Eigen::MatrixXd rbfWeights_;             // (standards + polynomial terms) x state size
  int polyTerms_ = 0;
  std::vector<int> rbfVarying_;  // parameters in the radial basis's linear term

  Eigen::VectorXd wrapAndClamp(const Eigen::VectorXd& q, std::vector<ShapeClamp>* clamps) const;
  std::vector<double> gridShape(const Eigen::VectorXd& q) const;
  std::vector<double> radialShape(const Eigen::VectorXd& q) const;
};

/// "rx 80, parent_rz -10": a key as the status strip shows it (degrees, 6 digits).
std::string keyText(const JointShapes& js, const Eigen::VectorXd& key);
/// Reads a standard-shape file (docs/formats/shapes.md); the result is prepared. Throws
/// ParseError ("file:line:column: what") on bad input.
JointShapes loadJointShapes(const std::string& path);
JointShapes parseJointShapes(const std::string& text, const std::string& name);
/// The standard-shape file's text, and its atomic save.
std::string formatJointShapes(const JointShapes& shapes);
void saveJointShapes(const JointShapes& shapes, const std::string& path);

/// Checks that every standard's state fits the body's two segments; throws ModelError.
void checkJointShapesFit(const JointShapes& shapes, const Body& body);

/// Loads the standard-shape files a model refers to (Body::jointShapes), resolved relative to
/// the model file's folder, checked against the body. Throws ParseError naming the place.
std::vector<JointShapes> loadBodyJointShapes(const Body& body, const std::string& modelPath,
                                             const FileReader& read = nullptr);

/// Applies every enabled joint's SHAPE at the body's posture; returns all clamps, in order.
std::vector<ShapeClamp> applyJointShapes(Body& body, const std::vector<JointShapes>& joints);

}  // namespace human
