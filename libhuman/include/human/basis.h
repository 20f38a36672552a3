// The cardinal spline basis of thesis 4.1 and the bicubic patch built on it.
#pragma once

#include <Eigen/Core>

namespace human {

/// The cardinal basis matrix M(a) of thesis 4.1; a = 0.5 is Catmull-Rom.
Eigen::Matrix4d cardinalMatrix(double a = 0.5);

/// Weights w such that C(t) = sum_k w[k] p[k] for the four control points p1..p4.
Eigen::Vector4d cardinalWeights(double t, double a = 0.5);
/// Weights of the first derivative dC/dt.
Eigen::Vector4d cardinalDerivativeWeights(double t, double a = 0.5);

/// A point on the cardinal curve through p2 and p3 (p1 and p4 shape the tangents).
Eigen::Vector3d cardinalCurve(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                              const Eigen::Vector3d& p3, const Eigen::Vector3d& p4, double t,
                              double a = 0.5);
/// The tangent dC/dt of the same curve.
Eigen::Vector3d cardinalCurveTangent(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                     const Eigen::Vector3d& p3, const Eigen::Vector3d& p4, double t,
                                     double a = 0.5);

/// The 16 control points of one patch: g[i][j], i along the first parameter (u), j along v.
struct PatchControl {
  Eigen::Vector3d g[4][4];
};

/// Position and both partial derivatives of a bicubic cardinal patch at (u, v).
struct PatchSample {
  Eigen::Vector3d position;
  Eigen::Vector3d du;
  Eigen::Vector3d dv;
};

/// p(u,v) = [u^3 u^2 u 1] M G M^T [v^3 v^2 v 1]^T with its derivatives, for x, y and z.
PatchSample evaluatePatch(const PatchControl& g, double u, double v, double a = 0.5);

}  // namespace human
