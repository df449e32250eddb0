// The elastic material and the elasticity integrands on their own: Hooke's law against the
// closed forms, von Mises of simple states, and the local matrices' symmetry and null space.
#include <catch2/catch.hpp>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "physics/elasticity_form.hpp"
#include "physics/elasticity_terms.hpp"
#include "pu/fe_hats.hpp"

using namespace pum;

TEST_CASE("elastic material: Hooke's law in plane strain and plane stress", "[physics][elasticity]") {
  ElasticMaterial strain_model{2.0, 0.25, PlaneCondition::strain};
  ElasticMaterial stress_model{2.0, 0.25, PlaneCondition::stress};
  // Plane strain: D = E/((1+ν)(1−2ν)) [[1−ν, ν, 0], [ν, 1−ν, 0], [0, 0, (1−2ν)/2]].
  const double a = 2.0 / (1.25 * 0.5);
  Eigen::Matrix3d expected;
  expected << a * 0.75, a * 0.25, 0, a * 0.25, a * 0.75, 0, 0, 0, a * 0.25;
  CHECK((strain_model.stiffness() - expected).norm() < 1e-14);
  // Plane stress: D = E/(1−ν²) [[1, ν, 0], [ν, 1, 0], [0, 0, (1−ν)/2]].
  const double b = 2.0 / (1.0 - 0.0625);
  expected << b, b * 0.25, 0, b * 0.25, b, 0, 0, 0, b * 0.375;
  CHECK((stress_model.stiffness() - expected).norm() < 1e-14);
  // The Nitsche scale is D's largest eigenvalue.
  for (const ElasticMaterial& m : {strain_model, stress_model}) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m.stiffness());
    CHECK(m.stiffness_scale() == Approx(eig.eigenvalues().maxCoeff()).epsilon(1e-14));
  }
  CHECK(strain_model.kolosov() == Approx(2.0));
  CHECK(stress_model.kolosov() == Approx(2.75 / 1.25));
  // Uniaxial σxx = s: von Mises |s| in plane stress; plane strain adds σzz = ν s.
  const Voigt uniaxial(3.0, 0.0, 0.0);
  CHECK(stress_model.von_mises(uniaxial) == Approx(3.0).epsilon(1e-15));
  CHECK(strain_model.von_mises(uniaxial) == Approx(3.0 * std::sqrt(1.0 - 0.25 + 0.0625)).epsilon(1e-15));
  // Pure shear τ: √3 τ in both models.
  CHECK(strain_model.von_mises(Voigt(0.0, 0.0, 2.0)) == Approx(2.0 * std::sqrt(3.0)).epsilon(1e-15));
}

TEST_CASE("elastic material: E and ν out of range are input errors", "[physics][elasticity]") {
  for (const double nu : {0.5, -1.0, 0.7, std::nan("")})
    for (const PlaneCondition model : {PlaneCondition::strain, PlaneCondition::stress})
      CHECK_THROWS_AS((ElasticMaterial{1.0, nu, model}.validate()), InputError);
  CHECK_THROWS_AS((ElasticMaterial{0.0, 0.3, PlaneCondition::strain}.validate()), InputError);
  CHECK_THROWS_AS((ElasticMaterial{-1.0, 0.3, PlaneCondition::strain}.validate()), InputError);
  CHECK_NOTHROW((ElasticMaterial{1.0, 0.4999, PlaneCondition::strain}.validate()));
  CHECK_NOTHROW((ElasticMaterial{1.0, -0.999, PlaneCondition::stress}.validate()));
}

// At an interior point of FE P1 hats: the local stiffness is symmetric positive semi-definite
// with the three rigid-body motions (two translations, the rotation) in its null space.
TEST_CASE("elastic stiffness: symmetric, rigid-body motions in the null space", "[physics][elasticity]") {
  const auto pu = std::make_shared<FiniteElementHats>(Box{}, 4, 4, FeElement::q1_quadrilateral);
  const ApproximationSpace space(pu);
  ShapeEvaluation s;
  const Vec2 x(0.37, 0.41);
  space.evaluate(x, Derivatives::gradients, s);
  const Index m = s.size();
  const ElasticMaterial material{3.0, 0.2, PlaneCondition::stress};
  LocalMatrix<double> k = LocalMatrix<double>::Zero(2 * m, 2 * m);
  ElasticStiffnessIntegrand(material.stiffness()).add_matrix(s, IntegrationPoint{x, 1.0}, k);
  CHECK((k - k.transpose()).norm() < 1e-14 * k.norm());
  // Nodal values of the rigid motions (the hats reproduce linears).
  Eigen::MatrixXd rigid(2 * m, 3);
  for (Index a = 0; a < m; ++a) {
    const Vec2 xa = pu->node(s.dofs[static_cast<std::size_t>(a)]);
    rigid.row(a) << 1.0, 0.0, -xa.y();
    rigid.row(m + a) << 0.0, 1.0, xa.x();
  }
  CHECK((k * rigid).norm() < 1e-13 * k.norm());
  // A uniform strain's energy density: ε·Dε.
  Eigen::VectorXd stretch(2 * m);
  for (Index a = 0; a < m; ++a) {
    const Vec2 xa = pu->node(s.dofs[static_cast<std::size_t>(a)]);
    stretch[a] = 0.1 * xa.x() + 0.3 * xa.y();
    stretch[m + a] = -0.2 * xa.y();
  }
  const Voigt eps(0.1, -0.2, 0.3);
  CHECK(stretch.dot(k * stretch) == Approx(eps.dot(material.stiffness() * eps)).epsilon(1e-13));
}
