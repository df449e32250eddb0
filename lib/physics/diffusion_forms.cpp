#include "physics/diffusion_forms.hpp"

#include <sstream>

#include "core/errors.hpp"

namespace pum {

namespace {

/// A term list of one integrand.
template <class Scalar, class Term, class... Args>
Terms<Scalar> one(Args&&... args) {
  Terms<Scalar> t;
  t.push_back(std::make_unique<Term>(std::forward<Args>(args)...));
  return t;
}

}  // namespace

template <class Scalar>
Terms<Scalar> DiffusionForm<Scalar>::gradient_terms() const {
  return one<Scalar, DiffusionIntegrand<Scalar>>(components_);
}

template <class Scalar>
Terms<Scalar> DiffusionForm<Scalar>::value_terms(const ComponentData<Scalar>& source) const {
  return one<Scalar, LoadIntegrand<Scalar>>(source);
}

template <class Scalar>
Terms<Scalar> DiffusionForm<Scalar>::neumann_terms(const ComponentData<Scalar>& flux) const {
  return one<Scalar, LoadIntegrand<Scalar>>(flux);
}

template <class Scalar>
BoundaryFlux DiffusionForm<Scalar>::nitsche_flux(const ComponentData<Scalar>&) const {
  const int components = components_;
  return [components](const ShapeEvaluation& s, const Vec2& n) { return normal_derivative_flux(s, n, components); };
}

template <class Scalar>
Terms<Scalar> DiffusionForm<Scalar>::penalty_terms(const ApproximationSpace& space, const ComponentData<Scalar>& g,
                                                   double alpha) const {
  return one<Scalar, PenaltyIntegrand<Scalar>>(space, g, alpha);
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
