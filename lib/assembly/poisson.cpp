#include "assembly/poisson.hpp"

namespace pum {

void DiffusionIntegrand::add_matrix(const ShapeEvaluation& s, const IntegrationPoint& p,
                                    Eigen::MatrixXd& k) const {
  k.noalias() += p.weight * s.gradients * s.gradients.transpose();
}

void LoadIntegrand::add_vector(const ShapeEvaluation& s, const IntegrationPoint& p, Eigen::VectorXd& f) const {
  f.noalias() += (p.weight * f_(p.x)) * s.values;
}

double local_length_scale(const ApproximationSpace& space, const ShapeEvaluation& s) {
  double sum = 0.0;
  for (Index node : s.pu.nodes) sum += space.node_scale(node);
  return sum / double(std::max<Index>(1, s.pu.size()));
}

void NitscheIntegrand::add_matrix(const ShapeEvaluation& s, const IntegrationPoint& p,
                                  Eigen::MatrixXd& k) const {
  const Eigen::VectorXd dn = s.gradients * p.normal;
  const double stabilisation = beta_ / local_length_scale(space_, s);
  k.noalias() -= p.weight * (s.values * dn.transpose() + dn * s.values.transpose());
  k.noalias() += (p.weight * stabilisation) * s.values * s.values.transpose();
}

void NitscheIntegrand::add_vector(const ShapeEvaluation& s, const IntegrationPoint& p,
                                  Eigen::VectorXd& f) const {
  const double g = g_(p.x);
  const double stabilisation = beta_ / local_length_scale(space_, s);
  f.noalias() += (p.weight * g) * (stabilisation * s.values - s.gradients * p.normal);
}

void PenaltyIntegrand::add_matrix(const ShapeEvaluation& s, const IntegrationPoint& p,
                                  Eigen::MatrixXd& k) const {
  k.noalias() += (p.weight * alpha_ / local_length_scale(space_, s)) * s.values * s.values.transpose();
}

void PenaltyIntegrand::add_vector(const ShapeEvaluation& s, const IntegrationPoint& p,
                                  Eigen::VectorXd& f) const {
  f.noalias() += (p.weight * alpha_ / local_length_scale(space_, s) * g_(p.x)) * s.values;
}

}  // namespace pum
