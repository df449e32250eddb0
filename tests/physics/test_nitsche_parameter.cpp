// The Nitsche parameter from the space (physics/nitsche_parameter.hpp): the estimate makes the
// Nitsche matrix positive definite, scales like 1/h and with the material, and is invariant
// under scaling the domain.
#include <catch2/catch.hpp>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "assembly/assembler.hpp"
#include "physics/diffusion_forms.hpp"
#include "physics/elasticity_form.hpp"
#include "physics/nitsche_parameter.hpp"
#include "pu/fe_hats.hpp"
#include "quadrature/boundary_quadrature.hpp"

using namespace pum;

namespace {

struct Estimated {
  NitscheEstimate estimate;
  double smallest_eigenvalue = 0.0;  ///< of K = A + Nitsche(γ), Jacobi-scaled
};

/// Q1 hats on n × n cells of `box`; the form's stiffness and its Nitsche terms on the whole boundary.
template <class Form>
Estimated estimate_on(const Form& form, const Box& box, Index n) {
  const auto pu = std::make_shared<FiniteElementHats>(box, n, n, FeElement::q1_quadrilateral);
  const ApproximationSpace space(pu);
  const Domain domain = Domain::rectangle(box);
  std::vector<Index> all(domain.segments().size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = static_cast<Index>(k);
  // One piece per element edge: the hats' traces kink at the nodes.
  const std::vector<BoundaryQuadraturePoint> points = boundary_quadrature(domain, all, 3, n);
  const int C = form.components();
  Assembler<double> assembler(space, C);
  const Terms<double> stiffness = form.gradient_terms();
  std::vector<const Integrand<double>*> terms;
  for (const auto& t : stiffness) terms.push_back(t.get());
  assembler.integrate(pu->element_quadrature(3), terms);
  const SystemMatrix<double> a = assembler.matrix();
  ComponentData<double> g(static_cast<std::size_t>(C), [](const Vec2&, const Vec2&) { return 0.0; });
  Estimated e;
  e.estimate = estimate_nitsche_parameter(space, C, a, {{&points, form.nitsche_flux(g)}}, form.essential_scale());
  const Terms<double> nitsche = form.nitsche_terms(space, g, NitscheParameter{0.0, e.estimate.node_gamma});
  std::vector<const Integrand<double>*> boundary;
  for (const auto& t : nitsche) boundary.push_back(t.get());
  assembler.integrate(points, boundary);
  const Eigen::MatrixXd k = Eigen::MatrixXd(assembler.matrix());
  const Eigen::VectorXd d = k.diagonal().cwiseSqrt().cwiseInverse();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(d.asDiagonal() * k * d.asDiagonal(), Eigen::EigenvaluesOnly);
  e.smallest_eigenvalue = eig.eigenvalues().minCoeff();
  return e;
}

}  // namespace

TEST_CASE("nitsche parameter: coercive, ∝ 1/h, invariant under scaling the domain", "[physics][nitsche]") {
  const PoissonForm poisson;
  const Estimated coarse = estimate_on(poisson, Box{}, 4);
  const Estimated fine = estimate_on(poisson, Box{}, 8);
  // The boundary nodes and the row inside: its hats vanish on Γ, their normal derivatives do not.
  CHECK(coarse.estimate.patches == 4 * 4 + 4 * 2);
  CHECK(fine.estimate.patches == 4 * 8 + 4 * 6);
  CHECK(coarse.smallest_eigenvalue > 1e-3);
  CHECK(fine.smallest_eigenvalue > 1e-3);
  // The same local configurations at every h: the equivalent dimensionless β (γ ρ) is the same.
  CHECK(fine.estimate.beta_max == Approx(coarse.estimate.beta_max).epsilon(1e-10));
  CHECK(fine.estimate.beta_min == Approx(coarse.estimate.beta_min).epsilon(1e-10));
  CHECK(coarse.estimate.beta_max < 20.0);  // the table it replaces had 40
  for (const double scale : {1e-6, 1e6}) {
    const Estimated scaled = estimate_on(poisson, Box{Vec2(0.0, 0.0), Vec2(scale, scale)}, 4);
    CHECK(scaled.estimate.beta_max == Approx(coarse.estimate.beta_max).epsilon(1e-9));
    CHECK(scaled.estimate.beta_min == Approx(coarse.estimate.beta_min).epsilon(1e-9));
  }
}

TEST_CASE("nitsche parameter: elasticity's traction, linear in the material", "[physics][nitsche][elasticity]") {
  const ElasticityForm soft(ElasticMaterial{1.0, 0.3, PlaneCondition::strain});
  const ElasticityForm stiff(ElasticMaterial{1000.0, 0.3, PlaneCondition::strain});
  const Estimated a = estimate_on(soft, Box{}, 4), b = estimate_on(stiff, Box{}, 4);
  CHECK(a.smallest_eigenvalue > 1e-4);
  // β is reported per unit of the material scale 2(λ + μ): the same for E = 1 and E = 1000.
  CHECK(b.estimate.beta_max == Approx(a.estimate.beta_max).epsilon(1e-10));
  CHECK(std::abs((*b.estimate.node_gamma)[0] - 1000.0 * (*a.estimate.node_gamma)[0]) <=
        1e-10 * (*b.estimate.node_gamma)[0]);
  // Nearly incompressible plane strain: still coercive (a table scaled by E alone was not).
  const ElasticityForm rubber(ElasticMaterial{1.0, 0.499, PlaneCondition::strain});
  CHECK(estimate_on(rubber, Box{}, 4).smallest_eigenvalue > 0.0);
}
