// Per-node orthonormalisation by the SVD of the local Gram matrix (issue 10): the new functions of
// a node are orthonormal (scaled to ‖φ_i‖) and orthogonal to φ_i over its support, the span is
// kept when nothing is dropped, and plane waves that are nearly dependent on small supports
// (k·h ≪ 1, Q = 32) lose the directions below the threshold.
#include <catch2/catch.hpp>
#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "enrichment/enrichment_plan.hpp"
#include "enrichment/plane_wave_enrichment.hpp"
#include "enrichment/space_fit.hpp"
#include "pu/fe_hats.hpp"
#include "space/linear_dependency.hpp"
#include "space/local_orthonormalisation.hpp"

using namespace pum;

namespace {

ApproximationSpace wave_space(Index cells, int q, double k, double theta0) {
  auto pu = std::make_shared<FiniteElementHats>(Box{{0.0, 0.0}, {1.0, 1.0}}, cells, cells, FeElement::q1_quadrilateral);
  std::vector<Enrichment> plan{{std::make_shared<PlaneWaveEnrichment>(q, k, theta0), {}}};
  for (Index i = 0; i < pu->node_count(); ++i) plan[0].nodes.push_back(i);
  return ApproximationSpace(pu, build_node_bases(pu->node_count(), plan, ApproximationForm::pum, 1));
}

/// The Gram matrix of node i's functions over `cells`.
Eigen::MatrixXd node_gram(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells, Index i) {
  Eigen::VectorXd norms;
  const SparseMatrix b = weighted_evaluation_matrix(space, cells, norms);
  const Index first = space.first_dof(i), n = space.node_dof_count(i);
  const Eigen::MatrixXd block = Eigen::MatrixXd(b).middleCols(first, n);
  return block.transpose() * block;
}

std::vector<Vec2> sample_points(int n) {
  std::vector<Vec2> x;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) x.emplace_back((a + 0.5) / n, (b + 0.5) / n);
  return x;
}

}  // namespace

TEST_CASE("orthonormalisation: orthonormal blocks, the span kept when nothing is dropped",
          "[space][orthonormalisation]") {
  const double k = 10.0, theta0 = 0.3;
  const ApproximationSpace space = wave_space(2, 8, k, theta0);
  const std::vector<QuadratureCell> cells = space.pu().element_quadrature(20);
  OrthonormalisationReport report;
  const auto ortho = orthonormalise_node_bases(space, cells, {1e-8}, &report);
  CHECK(report.nodes == 9);
  CHECK(report.dropped == 0);
  CHECK(report.functions_after == space.dof_count());
  CHECK(report.smallest_kept > 1e-8);
  for (Index i : {Index{0}, Index{4}}) {
    const Eigen::MatrixXd g = node_gram(*ortho, cells, i);
    const double pu_norm2 = g(0, 0);
    const Index n = g.rows();
    Eigen::MatrixXd expected = pu_norm2 * Eigen::MatrixXd::Identity(n, n);
    INFO("node " << i << ": ‖G − ‖φ_i‖² I‖/‖φ_i‖² = " << (g - expected).norm() / pu_norm2);
    CHECK((g - expected).norm() / pu_norm2 < 1e-10);
  }
  // A wave in a basis direction is in both spaces.
  const Vec2 d(std::cos(theta0), std::sin(theta0));
  const auto wave = [&](const Vec2& x) { return std::cos(k * d.dot(x)); };
  CHECK(test::fit_residual(space, sample_points(30), wave) < 1e-10);
  CHECK(test::fit_residual(*ortho, sample_points(30), wave) < 1e-10);
}

TEST_CASE("orthonormalisation: nearly dependent waves (k·h ≪ 1, Q = 32) are truncated",
          "[space][orthonormalisation]") {
  // k·h = 0.25: the 32 waves of a node agree with the first few circular harmonics only, so most
  // relative singular values are below 1e-8 and are dropped; what is kept still holds a wave off
  // the basis directions to the accuracy of its truncation.
  const double k = 1.0;
  const ApproximationSpace space = wave_space(4, 32, k, 0.0);
  const std::vector<QuadratureCell> cells = space.pu().element_quadrature(20);
  OrthonormalisationReport report;
  const auto ortho = orthonormalise_node_bases(space, cells, {1e-8}, &report);
  INFO("dropped " << report.dropped << " of " << report.functions_before << ", smallest kept "
                  << report.smallest_kept << ", largest dropped " << report.largest_dropped);
  CHECK(report.dropped > 25 * 10);
  CHECK(report.nodes_with_drops == 25);
  CHECK(report.largest_dropped <= 1e-8);
  CHECK(report.smallest_kept > 1e-8);
  const double angle = std::numbers::pi / 7;
  const Vec2 d(std::cos(angle), std::sin(angle));
  CHECK(test::fit_residual(*ortho, sample_points(30), [&](const Vec2& x) { return std::sin(k * d.dot(x)); }) < 1e-6);
  CHECK_THROWS_AS(orthonormalise_node_bases(space, cells, {0.0}), InputError);
  CHECK_THROWS_AS(orthonormalise_node_bases(space, cells, {1.0}), InputError);
}
