#include "physics/elasticity_form.hpp"

#include <array>
#include <sstream>

#include "physics/elasticity_terms.hpp"

namespace pum {

ElasticityForm::ElasticityForm(const ElasticMaterial& material) : material_(material) { material_.validate(); }

std::string ElasticityForm::name() const {
  std::ostringstream s;
  s << "elasticity(" << (material_.condition == PlaneCondition::strain ? "plane_strain" : "plane_stress")
    << ", E=" << material_.youngs_modulus << ", nu=" << material_.poisson_ratio << ")";
  return s.str();
}

MatrixClass ElasticityForm::matrix_class(EssentialMethod method) const {
  return method == EssentialMethod::lagrange ? MatrixClass::symmetric_indefinite : MatrixClass::spd;
}

Terms<double> ElasticityForm::gradient_terms() const {
  Terms<double> t;
  t.push_back(std::make_unique<ElasticStiffnessIntegrand>(material_.stiffness()));
  return t;
}

Terms<double> ElasticityForm::value_terms(const ComponentData<double>& body_force) const {
  Terms<double> t;
  t.push_back(std::make_unique<LoadIntegrand<double>>(body_force));
  return t;
}

Terms<double> ElasticityForm::neumann_terms(const ComponentData<double>& traction) const {
  Terms<double> t;
  t.push_back(std::make_unique<LoadIntegrand<double>>(traction));
  return t;
}

BoundaryFlux ElasticityForm::nitsche_flux(const ComponentData<double>& g) const {
  const std::array<bool, 2> prescribed{static_cast<bool>(g.at(0)), static_cast<bool>(g.at(1))};
  const Eigen::Matrix3d d = material_.stiffness();
  return [prescribed, d](const ShapeEvaluation& s, const Vec2& n) { return traction_flux(s, n, d, prescribed); };
}

Terms<double> ElasticityForm::penalty_terms(const ApproximationSpace& space, const ComponentData<double>& g,
                                            double alpha) const {
  Terms<double> t;
  t.push_back(std::make_unique<ElasticPenaltyIntegrand>(space, g, alpha, material_));
  return t;
}

EnergyWeights ElasticityForm::energy_weights() const {
  EnergyWeights w;
  w.strain_stiffness = material_.stiffness();
  return w;
}

}  // namespace pum
