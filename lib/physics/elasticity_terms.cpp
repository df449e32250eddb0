#include "physics/elasticity_terms.hpp"

namespace pum {

namespace {

/// B_c (m × 3): the Voigt strain of ψ_a e_c in row a.
Eigen::MatrixXd strain_rows(const ShapeEvaluation& s, int c) {
  const Index m = s.size();
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(m, 3);
  if (c == 0) {
    b.col(0) = s.gradients.col(0);
    b.col(2) = s.gradients.col(1);
  } else {
    b.col(1) = s.gradients.col(1);
    b.col(2) = s.gradients.col(0);
  }
  return b;
}

/// N_c: t_c = N_c · σ for the Voigt stress σ and the normal n.
Eigen::Vector3d traction_row(const Vec2& n, int c) {
  return c == 0 ? Eigen::Vector3d(n.x(), 0.0, n.y()) : Eigen::Vector3d(0.0, n.y(), n.x());
}

}  // namespace

void ElasticStiffnessIntegrand::add_matrix(const ShapeEvaluation& s, const IntegrationPoint& p,
                                           LocalMatrix<double>& k) const {
  const Index m = s.size();
  const Eigen::MatrixXd b[2] = {strain_rows(s, 0), strain_rows(s, 1)};
  for (int c = 0; c < 2; ++c) {
    const Eigen::MatrixXd bd = p.weight * (b[c] * d_);
    for (int e = 0; e < 2; ++e) k.block(c * m, e * m, m, m).noalias() += bd * b[e].transpose();
  }
}

Eigen::MatrixXd traction_flux(const ShapeEvaluation& s, const Vec2& normal, const Eigen::Matrix3d& d,
                              const std::array<bool, 2>& prescribed) {
  const Index m = s.size();
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(2 * m, 2);
  for (int c = 0; c < 2; ++c) {
    if (!prescribed[static_cast<std::size_t>(c)]) continue;
    const Eigen::Vector3d dn = d * traction_row(normal, c);
    for (int e = 0; e < 2; ++e) t.block(e * m, c, m, 1) = strain_rows(s, e) * dn;
  }
  return t;
}

ElasticPenaltyIntegrand::ElasticPenaltyIntegrand(const ApproximationSpace& space, ComponentData<double> g,
                                                 double alpha, const ElasticMaterial& material)
    : EssentialIntegrand<double>(space, std::move(g), alpha * material.stiffness_scale()) {}

void ElasticPenaltyIntegrand::add_matrix(const ShapeEvaluation& s, const IntegrationPoint& p,
                                         LocalMatrix<double>& k) const {
  const Index m = s.size();
  const double w = p.weight * this->scaled(s);
  for (int c = 0; c < 2; ++c)
    if (g_[static_cast<std::size_t>(c)]) k.block(c * m, c * m, m, m).noalias() += w * s.values * s.values.transpose();
}

void ElasticPenaltyIntegrand::add_vector(const ShapeEvaluation& s, const IntegrationPoint& p,
                                         LocalVector<double>& f) const {
  const Index m = s.size();
  const double w = p.weight * this->scaled(s);
  for (int c = 0; c < 2; ++c)
    if (const PointData<double>& g = g_[static_cast<std::size_t>(c)]) f.segment(c * m, m) += (w * g(p.x, p.normal)) * s.values;
}

}  // namespace pum
