#include "physics/diffusion_terms.hpp"

#include <algorithm>
#include <complex>
#include <type_traits>

namespace pum {

double local_length_scale(const ApproximationSpace& space, const ShapeEvaluation& s) {
  double sum = 0.0;
  for (Index node : s.pu.nodes) sum += space.node_scale(node);
  return sum / double(std::max<Index>(1, s.pu.size()));
}

template <class Scalar>
void DiffusionIntegrand<Scalar>::add_matrix(const ShapeEvaluation& s, const IntegrationPoint& p,
                                            LocalMatrix<Scalar>& k) const {
  const Index m = s.size();
  if constexpr (std::is_same_v<Scalar, double>) {
    // Straight into the block: no m × m temporary per point (m reaches 10³ with high-degree
    // enrichment, where allocating it cost as much as the product).
    for (int c = 0; c < components_; ++c)
      k.block(c * m, c * m, m, m).noalias() += p.weight * s.gradients * s.gradients.transpose();
  } else {
    const Eigen::MatrixXd block = p.weight * s.gradients * s.gradients.transpose();
    for (int c = 0; c < components_; ++c) k.block(c * m, c * m, m, m) += block.template cast<Scalar>();
  }
}

template <class Scalar>
void ReactionIntegrand<Scalar>::add_matrix(const ShapeEvaluation& s, const IntegrationPoint& p,
                                           LocalMatrix<Scalar>& k) const {
  const Index m = s.size();
  const Eigen::MatrixXd mass = p.weight * s.values * s.values.transpose();
  for (int c = 0; c < components_; ++c) k.block(c * m, c * m, m, m) += c_ * mass.template cast<Scalar>();
}

template <class Scalar>
void LoadIntegrand<Scalar>::add_vector(const ShapeEvaluation& s, const IntegrationPoint& p,
                                       LocalVector<Scalar>& f) const {
  const Index m = s.size();
  for (std::size_t c = 0; c < f_.size(); ++c)
    f.segment(static_cast<Index>(c) * m, m) += (p.weight * f_[c](p.x, p.normal)) * s.values.template cast<Scalar>();
}

template <class Scalar>
double EssentialIntegrand<Scalar>::scaled(const ShapeEvaluation& s) const {
  if (!node_gamma_) return parameter_ / local_length_scale(space_, s);
  double gamma = 0.0;
  for (Index node : s.pu.nodes) gamma = std::max(gamma, (*node_gamma_)[static_cast<std::size_t>(node)]);
  return gamma;
}

Eigen::MatrixXd normal_derivative_flux(const ShapeEvaluation& s, const Vec2& normal, int components) {
  const Index m = s.size();
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(components * m, components);
  const Eigen::VectorXd dn = s.gradients * normal;
  for (int c = 0; c < components; ++c) t.block(c * m, c, m, 1) = dn;
  return t;
}

template <class Scalar>
void NitscheIntegrand<Scalar>::add_matrix(const ShapeEvaluation& s, const IntegrationPoint& p,
                                          LocalMatrix<Scalar>& k) const {
  const Index m = s.size();
  const Eigen::MatrixXd t = flux_(s, p.normal);
  const double gamma = this->scaled(s);
  const Eigen::MatrixXd mass = (p.weight * gamma) * s.values * s.values.transpose();
  for (std::size_t c = 0; c < this->g_.size(); ++c) {
    if (!this->g_[c]) continue;
    const Index o = static_cast<Index>(c) * m;
    const Eigen::VectorXd tc = p.weight * t.col(static_cast<Index>(c));
    // −t_c(ψ_b) ψ_a in rows of component c, −ψ_b t_c(ψ_a) in its columns.
    k.middleRows(o, m) -= (s.values * tc.transpose()).template cast<Scalar>();
    k.middleCols(o, m) -= (tc * s.values.transpose()).template cast<Scalar>();
    k.block(o, o, m, m) += mass.template cast<Scalar>();
  }
}

template <class Scalar>
void NitscheIntegrand<Scalar>::add_vector(const ShapeEvaluation& s, const IntegrationPoint& p,
                                          LocalVector<Scalar>& f) const {
  const Index m = s.size();
  const Eigen::MatrixXd t = flux_(s, p.normal);
  const double gamma = this->scaled(s);
  for (std::size_t c = 0; c < this->g_.size(); ++c) {
    if (!this->g_[c]) continue;
    const Scalar gc = p.weight * this->g_[c](p.x, p.normal);
    f -= gc * t.col(static_cast<Index>(c)).template cast<Scalar>();
    f.segment(static_cast<Index>(c) * m, m) += (gc * gamma) * s.values.template cast<Scalar>();
  }
}

template <class Scalar>
void PenaltyIntegrand<Scalar>::add_matrix(const ShapeEvaluation& s, const IntegrationPoint& p,
                                          LocalMatrix<Scalar>& k) const {
  const Index m = s.size();
  const Eigen::MatrixXd block = (p.weight * this->scaled(s)) * s.values * s.values.transpose();
  for (std::size_t c = 0; c < this->g_.size(); ++c) {
    const Index o = static_cast<Index>(c) * m;
    k.block(o, o, m, m) += block.template cast<Scalar>();
  }
}

template <class Scalar>
void PenaltyIntegrand<Scalar>::add_vector(const ShapeEvaluation& s, const IntegrationPoint& p,
                                          LocalVector<Scalar>& f) const {
  const Index m = s.size();
  const double w = p.weight * this->scaled(s);
  for (std::size_t c = 0; c < this->g_.size(); ++c)
    f.segment(static_cast<Index>(c) * m, m) += (w * this->g_[c](p.x, p.normal)) * s.values.template cast<Scalar>();
}

#define PUM_INSTANTIATE(Scalar)                \
  template class DiffusionIntegrand<Scalar>;   \
  template class ReactionIntegrand<Scalar>;    \
  template class LoadIntegrand<Scalar>;        \
  template class EssentialIntegrand<Scalar>;   \
  template class NitscheIntegrand<Scalar>;     \
  template class PenaltyIntegrand<Scalar>;
PUM_INSTANTIATE(double)
PUM_INSTANTIATE(std::complex<double>)
#undef PUM_INSTANTIATE

}  // namespace pum
