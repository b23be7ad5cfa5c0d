#include "lanegeo/eval/covariance_consistency.hpp"

#include <Eigen/Cholesky>
#include <limits>

namespace lanegeo::eval {

double positionNees(const Eigen::Vector2d& error, const Eigen::Matrix2d& p) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (!p.allFinite() || !error.allFinite()) return kInf;
  // Symmetric 2x2 positive definite <=> p00 > 0 and det > 0 (Sylvester).
  const double det = p(0, 0) * p(1, 1) - p(0, 1) * p(1, 0);
  if (!(p(0, 0) > 0.0) || !(det > 0.0)) return kInf;
  const Eigen::LLT<Eigen::Matrix2d> llt(0.5 * (p + p.transpose()));
  if (llt.info() != Eigen::Success) return kInf;
  return error.dot(llt.solve(error));
}

}  // namespace lanegeo::eval
