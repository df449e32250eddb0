#include "physics/diffusion_forms.hpp"

#include <sstream>

#include "core/errors.hpp"

namespace pum {

template <class Scalar>
Terms<Scalar> DiffusionForm<Scalar>::gradient_terms() const {
  Terms<Scalar> t;
  t.push_back(std::make_unique<DiffusionIntegrand<Scalar>>(components_));
  return t;
}

template <class Scalar>
Terms<Scalar> DiffusionForm<Scalar>::value_terms(const ComponentData<Scalar>& source) const {
  Terms<Scalar> t;
  t.push_back(std::make_unique<LoadIntegrand<Scalar>>(source));
  return t;
}

template <class Scalar>
Terms<Scalar> DiffusionForm<Scalar>::neumann_terms(const ComponentData<Scalar>& flux) const {
  Terms<Scalar> t;
  t.push_back(std::make_unique<LoadIntegrand<Scalar>>(flux));
  return t;
}

template <class Scalar>
Terms<Scalar> DiffusionForm<Scalar>::nitsche_terms(const ApproximationSpace& space, const ComponentData<Scalar>& g,
                                                   double beta) const {
  Terms<Scalar> t;
  t.push_back(std::make_unique<NitscheIntegrand<Scalar>>(space, g, beta));
  return t;
}

template <class Scalar>
Terms<Scalar> DiffusionForm<Scalar>::penalty_terms(const ApproximationSpace& space, const ComponentData<Scalar>& g,
                                                   double alpha) const {
  Terms<Scalar> t;
  t.push_back(std::make_unique<PenaltyIntegrand<Scalar>>(space, g, alpha));
  return t;
}

template class DiffusionForm<double>;
template class DiffusionForm<std::complex<double>>;

PoissonForm::PoissonForm(int components) : DiffusionForm<double>(components) {
  if (components < 1 || components > 2)
    throw InputError("pde.components", "expected 1 or 2, got " + std::to_string(components));
}

std::string PoissonForm::name() const {
  return components() == 1 ? "poisson" : "poisson(components=" + std::to_string(components()) + ")";
}

MatrixClass PoissonForm::matrix_class(EssentialMethod method) const {
  // Multipliers make a saddle point; Nitsche is SPD only for β above the coercivity bound, which
  // the solver's CHOLMOD → LU fallback and its warning cover.
  return method == EssentialMethod::lagrange ? MatrixClass::symmetric_indefinite : MatrixClass::spd;
}

ReactionDiffusionForm::ReactionDiffusionForm(std::complex<double> c) : DiffusionForm(1), c_(c) {
  if (!std::isfinite(c.real()) || !std::isfinite(c.imag())) throw InputError("pde.reaction", "expected a finite value");
}

std::string ReactionDiffusionForm::name() const {
  std::ostringstream s;
  s << "reaction_diffusion(c=" << c_.real() << (c_.imag() < 0 ? "-" : "+") << std::abs(c_.imag()) << "i)";
  return s.str();
}

MatrixClass ReactionDiffusionForm::matrix_class(EssentialMethod) const { return MatrixClass::complex_symmetric; }

Terms<std::complex<double>> ReactionDiffusionForm::value_terms(
    const ComponentData<std::complex<double>>& source) const {
  Terms<std::complex<double>> t = DiffusionForm::value_terms(source);
  t.push_back(std::make_unique<ReactionIntegrand<std::complex<double>>>(1, c_));
  return t;
}

}  // namespace pum
