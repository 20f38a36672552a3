#include "human/basis.h"

namespace human {

Eigen::Matrix4d cardinalMatrix(double a) {
  Eigen::Matrix4d m;
  m << -a, 2 - a, -2 + a, a,         //
      2 * a, -3 + a, 3 - 2 * a, -a,  //
      -a, 0, a, 0,                   //
      0, 1, 0, 0;
  return m;
}

Eigen::Vector4d cardinalWeights(double t, double a) {
  const Eigen::RowVector4d T(t * t * t, t * t, t, 1);
  return (T * cardinalMatrix(a)).transpose();
}

Eigen::Vector4d cardinalDerivativeWeights(double t, double a) {
  const Eigen::RowVector4d T(3 * t * t, 2 * t, 1, 0);
  return (T * cardinalMatrix(a)).transpose();
}

Eigen::Vector3d cardinalCurve(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                              const Eigen::Vector3d& p3, const Eigen::Vector3d& p4, double t,
                              double a) {
  const Eigen::Vector4d w = cardinalWeights(t, a);
  return w[0] * p1 + w[1] * p2 + w[2] * p3 + w[3] * p4;
}

Eigen::Vector3d cardinalCurveTangent(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                     const Eigen::Vector3d& p3, const Eigen::Vector3d& p4, double t,
                                     double a) {
  const Eigen::Vector4d w = cardinalDerivativeWeights(t, a);
  return w[0] * p1 + w[1] * p2 + w[2] * p3 + w[3] * p4;
}

PatchSample evaluatePatch(const PatchControl& g, double u, double v, double a) {
  const Eigen::Vector4d wu = cardinalWeights(u, a), du = cardinalDerivativeWeights(u, a);
  const Eigen::Vector4d wv = cardinalWeights(v, a), dv = cardinalDerivativeWeights(v, a);
  PatchSample s{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      s.position += wu[i] * wv[j] * g.g[i][j];
      s.du += du[i] * wv[j] * g.g[i][j];
      s.dv += wu[i] * dv[j] * g.g[i][j];
    }
  }
  return s;
}

}  // namespace human
