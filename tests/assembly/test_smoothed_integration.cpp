// Smoothing cells of stabilized conforming nodal integration (SCNI) on natural-neighbour PUs:
// they tile the domain, their smoothed gradients reproduce linear fields exactly, and the
// discrete divergence identity Σ_L A_L ∇̃ψ_I(x_L) = ∮_∂Ω ψ_I n ds holds.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "assembly/assembler.hpp"
#include "core/parallel.hpp"
#include "assembly/smoothed_integration.hpp"
#include "core/errors.hpp"
#include "geometry/node_cloud.hpp"
#include "pu/natural_neighbour.hpp"

using namespace pum;

namespace {

/// Records, for every smoothing cell it sees, the deviation of Σ_a ∇̃ψ_a x_aᵀ from I and of
/// Σ_a ∇̃ψ_a from 0, and accumulates Σ_L A_L ∇̃ψ_I(x_L) per DOF (plain PU: DOF = node).
class Recorder final : public RealIntegrand {
 public:
  Recorder(const PartitionOfUnity& pu, Index dofs) : pu_(pu), divergence(dofs, 2) { divergence.setZero(); }
  bool has_vector() const override { return true; }
  void add_vector(const ShapeEvaluation& s, const IntegrationPoint& p, LocalVector<double>&) const override {
    Eigen::Matrix2d linear = Eigen::Matrix2d::Zero();
    Vec2 constant = Vec2::Zero();
    for (Index a = 0; a < s.size(); ++a) {
      const Vec2 g = s.gradients.row(a).transpose();
      linear += g * pu_.node(s.dofs[static_cast<std::size_t>(a)]).transpose();
      constant += g;
      divergence.row(s.dofs[static_cast<std::size_t>(a)]) += p.weight * g.transpose();
    }
    linear_error = std::max(linear_error, (linear - Eigen::Matrix2d::Identity()).cwiseAbs().maxCoeff());
    constant_error = std::max(constant_error, constant.cwiseAbs().maxCoeff());
    ++cells;
  }

  const PartitionOfUnity& pu_;
  mutable Eigen::MatrixX2d divergence;
  mutable double linear_error = 0.0, constant_error = 0.0;
  mutable Index cells = 0;
};

NodeCloud node_set(const std::string& kind, const Box& box) {
  if (kind == "grid") return regular_grid(box, 9, 5);
  if (kind == "perturbed") return perturbed_grid(box, 11, 7, 0.4, 3);
  return halton_points(box, 120, 8);
}

}  // namespace

TEST_CASE("SCNI smoothing cells tile the domain and smooth linear fields exactly", "[assembly][scni]") {
  const std::string nodes = GENERATE("grid", "perturbed", "halton");
  const auto kind = GENERATE(NaturalNeighbourKind::sibson, NaturalNeighbourKind::laplace);
  const bool subcells = GENERATE(false, true);
  INFO(nodes << (kind == NaturalNeighbourKind::sibson ? " sibson" : " laplace") << (subcells ? ", sub-cells" : ""));
  const Box box{Vec2(-1.0, 0.5), Vec2(1.0, 1.5)};
  const Domain domain = Domain::rectangle(box);
  const auto pu = std::make_shared<NaturalNeighbour>(node_set(nodes, box), kind);
  const ApproximationSpace space(pu);
  const std::vector<SmoothingCell> cells = voronoi_smoothing_cells(*pu, domain, 2, 4, subcells);

  if (!subcells) REQUIRE(static_cast<Index>(cells.size()) == pu->node_count());
  if (subcells) REQUIRE(static_cast<Index>(cells.size()) > 3 * pu->node_count());
  CHECK(std::abs(total_area(cells) - domain.area()) <= 1e-12 * domain.area());
  double fan_area = 0.0;
  for (const SmoothingCell& c : cells) {
    CHECK(c.area > 0.0);
    double w = 0.0;
    for (const QuadraturePoint& q : c.interior.points) w += q.weight;
    CHECK(std::abs(w - c.area) <= 1e-14 * domain.area());
    fan_area += w;
    for (const BoundaryQuadraturePoint& q : c.edge_points) CHECK(domain.contains(q.x));
  }
  CHECK(std::abs(fan_area - domain.area()) <= 1e-12 * domain.area());

  Assembler<double> assembler(space, 1);
  const Recorder recorder(*pu, space.dof_count());
  const RealIntegrand* terms[] = {&recorder};
  const int threads = thread_count();
  set_thread_count(1);  // the recorder keeps state: one thread
  assembler.integrate_smoothed(cells, terms);
  set_thread_count(threads);
  CHECK(recorder.cells == static_cast<Index>(cells.size()));
  INFO("linear " << recorder.linear_error << ", constant " << recorder.constant_error);
  CHECK(recorder.linear_error < 1e-12);
  CHECK(recorder.constant_error < 1e-12);
  // ψ_I vanishes on ∂Ω for an interior node I, so its cell-weighted smoothed gradients cancel.
  double interior_divergence = 0.0;
  for (Index i = 0; i < pu->node_count(); ++i) {
    const Vec2& x = pu->node(i);
    const bool on_boundary = std::min({x.x() - box.lo.x(), box.hi.x() - x.x(), x.y() - box.lo.y(), box.hi.y() - x.y()}) < 1e-12;
    if (!on_boundary) interior_divergence = std::max(interior_divergence, recorder.divergence.row(i).cwiseAbs().maxCoeff());
  }
  CHECK(interior_divergence < 1e-13);
}

TEST_CASE("SCNI cells of a grid are the squares around the nodes", "[assembly][scni]") {
  const Box box{Vec2(0.0, 0.0), Vec2(1.0, 1.0)};
  const auto pu = std::make_shared<NaturalNeighbour>(regular_grid(box, 5, 5), NaturalNeighbourKind::sibson);
  const std::vector<SmoothingCell> cells = voronoi_smoothing_cells(*pu, Domain::rectangle(box), 2, 2);
  const double h = 0.25;
  CHECK(cells[12].area == Approx(h * h).epsilon(1e-13));     // interior node (2, 2)
  CHECK(cells[12].polygon.size() == 4);                       // cocircular vertices merged
  CHECK(cells[1].area == Approx(h * h / 2).epsilon(1e-13));   // edge node (1, 0)
  CHECK(cells[0].area == Approx(h * h / 4).epsilon(1e-13));   // corner
  CHECK(cells[0].edge_points.size() == 2 * cells[0].polygon.size());
}

TEST_CASE("SCNI rejects bad rule sizes", "[assembly][scni]") {
  const Box box{Vec2(0.0, 0.0), Vec2(1.0, 1.0)};
  const NaturalNeighbour pu(regular_grid(box, 3, 3), NaturalNeighbourKind::laplace);
  CHECK_THROWS_AS(voronoi_smoothing_cells(pu, Domain::rectangle(box), 0, 2), InputError);
  CHECK_THROWS_AS(voronoi_smoothing_cells(pu, Domain::rectangle(box), 2, 0), InputError);
}
