#include "post/error_norms.hpp"

#include <array>
#include <cmath>

#include "core/errors.hpp"
#include "core/parallel.hpp"

namespace pum {

namespace {

constexpr Index cells_per_chunk = 32;

// e0, e1, u0, u1, uh0: ∫|e|², ∫|∇e|², ∫|u|², ∫|∇u|², ∫|u_h|² summed over the parts.
using Sums = std::array<double, 5>;

}  // namespace

ErrorNorms error_norms(const ApproximationSpace& space, const Eigen::MatrixXd& coefficients,
                       const std::vector<QuadratureCell>& cells, std::span<const AnalyticFieldParams> exact,
                       EnergyWeights weights) {
  if (coefficients.rows() < space.dof_count())
    throw InputError("coefficients", "expected one coefficient per DOF");
  const Index parts = coefficients.cols();
  if (!exact.empty() && static_cast<Index>(exact.size()) != parts)
    throw InputError("exact", "expected one exact field per scalar part (" + std::to_string(parts) + ")");
  const bool has_exact = !exact.empty();
  std::vector<Sums> partial(static_cast<std::size_t>(chunk_count(static_cast<Index>(cells.size()), cells_per_chunk)),
                            Sums{});
  for_each_chunk(static_cast<Index>(cells.size()), cells_per_chunk, [&](Index chunk, ChunkRange range) {
    Sums& sum = partial[static_cast<std::size_t>(chunk)];
    thread_local ShapeEvaluation s;
    for (Index k = range.begin; k < range.end; ++k)
      for (const QuadraturePoint& q : cells[static_cast<std::size_t>(k)].points) {
        space.evaluate(q.x, has_exact ? Derivatives::gradients : Derivatives::values, s);
        for (Index p = 0; p < parts; ++p) {
          const auto c = coefficients.col(p);
          double uh = 0.0;
          for (Index a = 0; a < s.size(); ++a) uh += s.values[a] * c[s.dofs[static_cast<std::size_t>(a)]];
          sum[4] += q.weight * uh * uh;
          if (!has_exact) continue;
          Vec2 guh = Vec2::Zero();
          for (Index a = 0; a < s.size(); ++a) guh += s.gradients.row(a).transpose() * c[s.dofs[static_cast<std::size_t>(a)]];
          const FieldValue u = evaluate(exact[static_cast<std::size_t>(p)], q.x);
          const double eh = u.value - uh;
          const Vec2 gh = u.gradient - guh;
          sum[0] += q.weight * eh * eh;
          sum[1] += q.weight * gh.squaredNorm();
          sum[2] += q.weight * u.value * u.value;
          sum[3] += q.weight * u.gradient.squaredNorm();
        }
      }
  });
  Sums total{};
  for (const Sums& s : partial)
    for (std::size_t k = 0; k < total.size(); ++k) total[k] += s[k];
  const auto [e0, e1, u0, u1, uh0] = total;
  ErrorNorms n;
  n.solution_l2 = std::sqrt(uh0);
  if (!has_exact) return n;
  n.l2_absolute = std::sqrt(e0);
  n.h1_absolute = std::sqrt(e1);
  n.energy_absolute = std::sqrt(weights.gradient * e1 + weights.value * e0);
  n.exact_l2 = std::sqrt(u0);
  n.exact_h1 = std::sqrt(u1);
  const double exact_energy = std::sqrt(weights.gradient * u1 + weights.value * u0);
  // A zero exact norm (u ≡ 0, or ∇u ≡ 0) has no relative error: report the absolute one.
  n.l2 = n.exact_l2 > 0 ? n.l2_absolute / n.exact_l2 : n.l2_absolute;
  n.h1 = n.exact_h1 > 0 ? n.h1_absolute / n.exact_h1 : n.h1_absolute;
  n.energy = exact_energy > 0 ? n.energy_absolute / exact_energy : n.energy_absolute;
  return n;
}

ErrorNorms error_norms(const ApproximationSpace& space, const Eigen::VectorXd& coefficients,
                       const std::vector<QuadratureCell>& cells, const AnalyticFieldParams& exact) {
  return error_norms(space, Eigen::MatrixXd(coefficients), cells, std::span<const AnalyticFieldParams>(&exact, 1));
}

}  // namespace pum
