#include "physics/nitsche_parameter.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "core/parallel.hpp"

namespace pum {

namespace {

/// One boundary point: its unknowns (component-blocked) and √w · flux, (C·m) × C.
struct FluxSample {
  std::vector<Index> unknowns;
  Eigen::MatrixXd flux;
  std::vector<Index> nodes;
};

double real_part(double v) { return v; }
double real_part(const std::complex<double>& v) { return v.real(); }

/// λ_max of B v = λ A v on one patch (see the header).
template <class Scalar>
double patch_eigenvalue(const SystemMatrix<Scalar>& stiffness, const std::vector<const FluxSample*>& samples,
                        Index& size) {
  std::vector<Index> u;
  Index columns = 0;
  for (const FluxSample* s : samples) {
    u.insert(u.end(), s->unknowns.begin(), s->unknowns.end());
    columns += s->flux.cols();
  }
  std::sort(u.begin(), u.end());
  u.erase(std::unique(u.begin(), u.end()), u.end());
  const Index n = static_cast<Index>(u.size());
  size = n;
  const auto local = [&u](Index global) {
    const auto it = std::lower_bound(u.begin(), u.end(), global);
    return it != u.end() && *it == global ? static_cast<Index>(it - u.begin()) : Index(-1);
  };
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (Index j = 0; j < n; ++j)
    for (typename SystemMatrix<Scalar>::InnerIterator it(stiffness, u[static_cast<std::size_t>(j)]); it; ++it) {
      const Index i = local(it.row());
      if (i >= 0) a(i, j) = real_part(it.value());
    }
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(n, columns);
  Index col = 0;
  for (const FluxSample* s : samples) {
    for (std::size_t r = 0; r < s->unknowns.size(); ++r)
      t.row(local(s->unknowns[r])).segment(col, s->flux.cols()) = s->flux.row(static_cast<Index>(r));
    col += s->flux.cols();
  }
  // Jacobi scaling; a function without energy (zero diagonal) has no flux either.
  Eigen::VectorXd d = a.diagonal();
  const double largest = d.maxCoeff();
  if (!(largest > 0.0)) return 0.0;
  for (Index i = 0; i < n; ++i) d[i] = d[i] > 1e-300 * largest ? 1.0 / std::sqrt(d[i]) : 0.0;
  a = d.asDiagonal() * (0.5 * (a + a.transpose())) * d.asDiagonal();
  t = d.asDiagonal() * t;
  // δ: see the header. Round-off can leave eigenvalues of −1e-16·n: δ is raised until the
  // factorisation exists.
  Eigen::LLT<Eigen::MatrixXd> llt;
  for (double delta = 1e-13;; delta *= 100.0) {
    Eigen::MatrixXd shifted = a;
    shifted.diagonal().array() += delta;
    llt.compute(shifted);
    if (llt.info() == Eigen::Success) break;
    if (delta > 1e-3) return std::numeric_limits<double>::infinity();
  }
  const Eigen::MatrixXd x = llt.matrixL().solve(t);
  const Eigen::MatrixXd g = x.rows() < x.cols() ? Eigen::MatrixXd(x * x.transpose()) : Eigen::MatrixXd(x.transpose() * x);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(g, Eigen::EigenvaluesOnly);
  return eig.eigenvalues().maxCoeff();
}

}  // namespace

template <class Scalar>
NitscheEstimate estimate_nitsche_parameter(const ApproximationSpace& space, int components,
                                           const SystemMatrix<Scalar>& stiffness,
                                           const std::vector<NitscheBoundaryPart>& parts, double essential_scale,
                                           double safety, double beta_floor) {
  // The flux of every unknown at every point, in parallel over chunks of points.
  std::vector<std::pair<const BoundaryQuadraturePoint*, const BoundaryFlux*>> points;
  for (const NitscheBoundaryPart& p : parts)
    for (const BoundaryQuadraturePoint& q : *p.points) points.emplace_back(&q, &p.flux);
  const Index dofs = space.dof_count();
  std::vector<FluxSample> samples(points.size());
  // Consecutive points lie along a segment: one candidate query of the PU per chunk, as the
  // assembler's boundary groups.
  constexpr Index chunk = 8;
  for_each_chunk(static_cast<Index>(points.size()), chunk, [&](Index, ChunkRange r) {
    ShapeEvaluation s;
    Box box{points[static_cast<std::size_t>(r.begin)].first->x, points[static_cast<std::size_t>(r.begin)].first->x};
    for (Index k = r.begin; k < r.end; ++k) {
      box.lo = box.lo.cwiseMin(points[static_cast<std::size_t>(k)].first->x);
      box.hi = box.hi.cwiseMax(points[static_cast<std::size_t>(k)].first->x);
    }
    std::vector<Index> candidates;
    space.pu().candidates(box, candidates);
    for (Index k = r.begin; k < r.end; ++k) {
      const BoundaryQuadraturePoint& q = *points[static_cast<std::size_t>(k)].first;
      if (candidates.empty()) space.evaluate(q.x, Derivatives::gradients, s);
      else space.evaluate(q.x, Derivatives::gradients, s, candidates);
      FluxSample& out = samples[static_cast<std::size_t>(k)];
      out.flux = std::sqrt(q.weight) * (*points[static_cast<std::size_t>(k)].second)(s, q.normal);
      for (int c = 0; c < components; ++c)
        for (Index dof : s.dofs) out.unknowns.push_back(c * dofs + dof);
      out.nodes = s.pu.nodes;
    }
  });
  // Patch i: the points where φ_i is non-zero.
  std::vector<std::vector<const FluxSample*>> patch(static_cast<std::size_t>(space.node_count()));
  for (const FluxSample& s : samples)
    for (Index node : s.nodes) patch[static_cast<std::size_t>(node)].push_back(&s);
  std::vector<Index> nodes;
  for (Index i = 0; i < space.node_count(); ++i)
    if (!patch[static_cast<std::size_t>(i)].empty()) nodes.push_back(i);
  auto gamma = std::make_shared<std::vector<double>>(static_cast<std::size_t>(space.node_count()), 0.0);
  std::vector<Index> sizes(nodes.size(), 0);
  for_each_chunk(static_cast<Index>(nodes.size()), 1, [&](Index k, ChunkRange) {
    const Index i = nodes[static_cast<std::size_t>(k)];
    const double lambda = patch_eigenvalue(stiffness, patch[static_cast<std::size_t>(i)], sizes[static_cast<std::size_t>(k)]);
    (*gamma)[static_cast<std::size_t>(i)] =
        std::max(safety * 2.0 * lambda, beta_floor * essential_scale / space.node_scale(i));
  });
  NitscheEstimate e;
  e.patches = static_cast<Index>(nodes.size());
  e.beta_min = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const Index i = nodes[k];
    const double beta = (*gamma)[static_cast<std::size_t>(i)] * space.node_scale(i) / essential_scale;
    e.beta_min = std::min(e.beta_min, beta);
    e.beta_max = std::max(e.beta_max, beta);
    e.largest_patch = std::max(e.largest_patch, sizes[k]);
  }
  if (nodes.empty()) e.beta_min = 0.0;
  e.node_gamma = std::move(gamma);
  return e;
}

template NitscheEstimate estimate_nitsche_parameter<double>(const ApproximationSpace&, int, const SystemMatrix<double>&,
                                                            const std::vector<NitscheBoundaryPart>&, double, double, double);
template NitscheEstimate estimate_nitsche_parameter<std::complex<double>>(
    const ApproximationSpace&, int, const SystemMatrix<std::complex<double>>&, const std::vector<NitscheBoundaryPart>&,
    double, double, double);

}  // namespace pum
