#include "space/approximation_space.hpp"

#include "core/errors.hpp"

namespace pum {

ApproximationSpace::ApproximationSpace(std::shared_ptr<const PartitionOfUnity> pu)
    : ApproximationSpace(pu, std::vector<std::shared_ptr<const LocalBasis>>(
                                 static_cast<std::size_t>(pu ? pu->node_count() : 0))) {}

ApproximationSpace::ApproximationSpace(std::shared_ptr<const PartitionOfUnity> pu,
                                       std::vector<std::shared_ptr<const LocalBasis>> node_bases)
    : pu_(std::move(pu)), bases_(std::move(node_bases)) {
  if (!pu_) throw InputError("pu", "an approximation space needs a partition of unity");
  if (static_cast<Index>(bases_.size()) != pu_->node_count())
    throw InputError("enrichment", "one local basis per PU node expected");
  const auto constant = std::make_shared<const ConstantBasis>();
  offsets_.assign(1, 0);
  scales_.reserve(bases_.size());
  for (Index i = 0; i < pu_->node_count(); ++i) {
    auto& b = bases_[static_cast<std::size_t>(i)];
    if (!b) b = constant;
    plain_ = plain_ && b->size() == 1 && dynamic_cast<const ConstantBasis*>(b.get()) != nullptr;
    offsets_.push_back(offsets_.back() + b->size());
    const Box box = pu_->support_box(i);
    scales_.push_back(0.5 * std::max(box.width(), box.height()));
  }
}

void ApproximationSpace::evaluate(const Vec2& x, Derivatives what, ShapeEvaluation& out) const {
  pu_->evaluate(x, what, out.pu);
  multiply_bases(x, what, out);
}

void ApproximationSpace::evaluate(const Vec2& x, Derivatives what, ShapeEvaluation& out,
                                  std::span<const Index> candidates) const {
  pu_->evaluate(x, what, out.pu, candidates);
  multiply_bases(x, what, out);
}

void ApproximationSpace::multiply_bases(const Vec2& x, Derivatives what, ShapeEvaluation& out) const {
  const PuEvaluation& p = out.pu;
  if (plain_) {  // ψ_i = φ_i: no copies of the basis {1}
    out.dofs.assign(p.nodes.begin(), p.nodes.end());
    out.values = p.values;
    if (wants(what, Derivatives::gradients)) out.gradients = p.gradients;
    if (wants(what, Derivatives::hessians)) out.hessians = p.hessians;
    return;
  }
  Index n = 0;
  for (Index node : p.nodes) n += node_dof_count(node);
  out.dofs.resize(static_cast<std::size_t>(n));
  out.values.resize(n);
  if (wants(what, Derivatives::gradients)) out.gradients.resize(n, 2);
  if (wants(what, Derivatives::hessians)) out.hessians.resize(n, 3);
  Index row = 0;
  for (Index a = 0; a < p.size(); ++a) {
    const Index node = p.nodes[static_cast<std::size_t>(a)];
    const LocalBasis& basis = *bases_[static_cast<std::size_t>(node)];
    basis.evaluate(x, pu_->node(node), node_scale(node), what, out.basis);
    const BasisEvaluation& L = out.basis;
    const double phi = p.values[a];
    for (int k = 0; k < basis.size(); ++k, ++row) {
      out.dofs[static_cast<std::size_t>(row)] = first_dof(node) + k;
      out.values[row] = phi * L.values[k];
      if (wants(what, Derivatives::gradients))
        out.gradients.row(row) = phi * L.gradients.row(k) + L.values[k] * p.gradients.row(a);
      if (wants(what, Derivatives::hessians)) {
        // (φL)_,kl = φ_,kl L + φ_,k L_,l + φ_,l L_,k + φ L_,kl
        const auto gp = p.gradients.row(a);
        const auto gl = L.gradients.row(k);
        out.hessians(row, 0) = p.hessians(a, 0) * L.values[k] + 2 * gp(0) * gl(0) + phi * L.hessians(k, 0);
        out.hessians(row, 1) = p.hessians(a, 1) * L.values[k] + gp(0) * gl(1) + gp(1) * gl(0) + phi * L.hessians(k, 1);
        out.hessians(row, 2) = p.hessians(a, 2) * L.values[k] + 2 * gp(1) * gl(1) + phi * L.hessians(k, 2);
      }
    }
  }
}

double ApproximationSpace::value(const Eigen::VectorXd& c, const ShapeEvaluation& s) const {
  double u = 0.0;
  for (Index a = 0; a < s.size(); ++a) u += s.values[a] * c[s.dofs[static_cast<std::size_t>(a)]];
  return u;
}

Vec2 ApproximationSpace::gradient(const Eigen::VectorXd& c, const ShapeEvaluation& s) const {
  Vec2 g = Vec2::Zero();
  for (Index a = 0; a < s.size(); ++a) g += s.gradients.row(a).transpose() * c[s.dofs[static_cast<std::size_t>(a)]];
  return g;
}

}  // namespace pum
