#include "post/error_norms.hpp"

#include <array>
#include <cmath>

#include "core/errors.hpp"
#include "core/parallel.hpp"

namespace pum {

namespace {

constexpr Index cells_per_chunk = 32;

// e0, e1, u0, u1, uh0: ∫|e|², ∫|∇e|², ∫|u|², ∫|∇u|², ∫|u_h|² summed over the parts; then, with
// a strain stiffness D, ∫ ε(e)ᵀDε(e) and ∫ ε(u)ᵀDε(u).
using Sums = std::array<double, 7>;

/// The Voigt strain (xx, yy, 2xy) of a displacement with the component gradients g[0], g[1].
Eigen::Vector3d voigt_strain(const Vec2 (&g)[2]) { return {g[0].x(), g[1].y(), g[0].y() + g[1].x()}; }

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
  const bool elastic = has_exact && weights.strain_stiffness.has_value();
  if (elastic && parts != 2)
    throw InputError("exact", "a strain-energy norm needs the two displacement components, got " + std::to_string(parts));
  std::vector<Sums> partial(static_cast<std::size_t>(chunk_count(static_cast<Index>(cells.size()), cells_per_chunk)),
                            Sums{});
  for_each_chunk(static_cast<Index>(cells.size()), cells_per_chunk, [&](Index chunk, ChunkRange range) {
    Sums& sum = partial[static_cast<std::size_t>(chunk)];
    thread_local ShapeEvaluation s;
    for (Index k = range.begin; k < range.end; ++k)
      for (const QuadraturePoint& q : cells[static_cast<std::size_t>(k)].points) {
        space.evaluate(q.x, has_exact ? Derivatives::gradients : Derivatives::values, s);
        Vec2 grad_error[2], grad_exact[2];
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
          if (elastic) grad_error[p] = gh, grad_exact[p] = u.gradient;
        }
        if (elastic) {
          const Eigen::Matrix3d& d = *weights.strain_stiffness;
          const Eigen::Vector3d ee = voigt_strain(grad_error), eu = voigt_strain(grad_exact);
          sum[5] += q.weight * ee.dot(d * ee);
          sum[6] += q.weight * eu.dot(d * eu);
        }
      }
  });
  Sums total{};
  for (const Sums& s : partial)
    for (std::size_t k = 0; k < total.size(); ++k) total[k] += s[k];
  const auto [e0, e1, u0, u1, uh0, strain_error, strain_exact] = total;
  ErrorNorms n;
  n.solution_l2 = std::sqrt(uh0);
  if (!has_exact) return n;
  n.l2_absolute = std::sqrt(e0);
  n.h1_absolute = std::sqrt(e1);
  n.energy_absolute = elastic ? std::sqrt(strain_error) : std::sqrt(weights.gradient * e1 + weights.value * e0);
  n.exact_l2 = std::sqrt(u0);
  n.exact_h1 = std::sqrt(u1);
  const double exact_energy = elastic ? std::sqrt(strain_exact) : std::sqrt(weights.gradient * u1 + weights.value * u0);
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
