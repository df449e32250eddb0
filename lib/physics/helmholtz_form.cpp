#include "physics/helmholtz_form.hpp"

#include <cmath>
#include <sstream>

namespace pum {

using Complex = std::complex<double>;

HelmholtzForm::HelmholtzForm(double k) : DiffusionForm(1), k_(k) {
  if (!(k > 0.0) || !std::isfinite(k))
    throw InputError("pde.k", "expected a positive finite wave number, got " + std::to_string(k));
}

std::string HelmholtzForm::name() const {
  std::ostringstream s;
  s << "helmholtz(k=" << k_ << ")";
  return s.str();
}

Terms<Complex> HelmholtzForm::value_terms(const ComponentData<Complex>& source) const {
  Terms<Complex> t = DiffusionForm::value_terms(source);
  t.push_back(std::make_unique<ReactionIntegrand<Complex>>(1, Complex(-k_ * k_, 0.0)));
  return t;
}

Terms<Complex> HelmholtzForm::impedance_terms(const ComponentData<Complex>& g) const {
  Terms<Complex> t;
  // The boundary mass term: a ReactionIntegrand evaluated on boundary points.
  t.push_back(std::make_unique<ReactionIntegrand<Complex>>(1, Complex(0.0, -k_)));
  t.push_back(std::make_unique<LoadIntegrand<Complex>>(g));
  return t;
}

}  // namespace pum
