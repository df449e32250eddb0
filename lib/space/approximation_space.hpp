#pragma once
// The approximation space: a partition of unity times per-node local bases,
//   u_h(x) = Σ_i φ_i(x) Σ_k L_ik(x) c_ik      (Fries & Matthies 2004, §5.7, eq. for PUM),
// with the global DOF numbering (node-major: node i's k functions are consecutive).
#include <memory>
#include <span>
#include <vector>

#include "enrichment/local_basis.hpp"
#include "pu/partition_of_unity.hpp"

namespace pum {

/// The non-zero global shape functions ψ_ik = φ_i L_ik at a point. Shapes: n = dofs.size();
/// values n, gradients n×2, hessians n×3. `pu` and `basis` are scratch reused across calls.
struct ShapeEvaluation {
  std::vector<Index> dofs;
  Eigen::VectorXd values;
  Eigen::MatrixX2d gradients;
  Eigen::MatrixX3d hessians;
  PuEvaluation pu;
  BasisEvaluation basis;
  Index size() const { return static_cast<Index>(dofs.size()); }
};

class ApproximationSpace {
 public:
  /// The PU itself: one DOF per node, local basis {1}.
  explicit ApproximationSpace(std::shared_ptr<const PartitionOfUnity> pu);
  /// node_bases[i] is node i's basis (nullptr: {1}); several nodes may share one basis object.
  ApproximationSpace(std::shared_ptr<const PartitionOfUnity> pu,
                     std::vector<std::shared_ptr<const LocalBasis>> node_bases);

  Index dof_count() const { return offsets_.back(); }
  Index node_count() const { return pu_->node_count(); }
  Index first_dof(Index node) const { return offsets_[static_cast<std::size_t>(node)]; }
  Index node_dof_count(Index node) const {
    return offsets_[static_cast<std::size_t>(node) + 1] - offsets_[static_cast<std::size_t>(node)];
  }
  const PartitionOfUnity& pu() const { return *pu_; }
  std::shared_ptr<const PartitionOfUnity> pu_pointer() const { return pu_; }
  /// Node i's local basis ({1} for a node given none).
  const std::shared_ptr<const LocalBasis>& node_basis(Index node) const { return bases_[static_cast<std::size_t>(node)]; }
  /// The length scale handed to node i's basis: half the larger side of its support box.
  double node_scale(Index node) const { return scales_[static_cast<std::size_t>(node)]; }
  /// True when every node carries the basis {1} (the space is the PU).
  bool is_plain_pu() const { return plain_; }

  /// Evaluates every shape function that is non-zero at x (product rule on φ_i L_ik).
  /// Throws what the PU throws (PartitionOfUnityError).
  void evaluate(const Vec2& x, Derivatives what, ShapeEvaluation& out) const;
  /// The same with the PU's cell-wise neighbour search: `candidates` from pu().candidates(box)
  /// of a box that holds x (PartitionOfUnity::evaluate with candidates: same DOFs, same numbers).
  void evaluate(const Vec2& x, Derivatives what, ShapeEvaluation& out, std::span<const Index> candidates) const;

  /// u_h(x), ∇u_h(x) for a coefficient vector c (dof_count()).
  double value(const Eigen::VectorXd& c, const ShapeEvaluation& s) const;
  Vec2 gradient(const Eigen::VectorXd& c, const ShapeEvaluation& s) const;

 private:
  // ψ_ik = φ_i L_ik from the PU evaluation already in out.pu.
  void multiply_bases(const Vec2& x, Derivatives what, ShapeEvaluation& out) const;

  std::shared_ptr<const PartitionOfUnity> pu_;
  std::vector<std::shared_ptr<const LocalBasis>> bases_;
  std::vector<Index> offsets_;
  std::vector<double> scales_;
  bool plain_ = true;
};

}  // namespace pum
