#pragma once
// Shepard's partition of unity φ_i = w_i / Σ_j w_j (Fries & Matthies 2004, §4.2.5): MLS with the
// constant basis, consistency order 0, no moment matrix to factorise.
#include <memory>

#include "geometry/supports.hpp"
#include "pu/partition_of_unity.hpp"
#include "pu/weight_function.hpp"

namespace pum {

class Shepard final : public PartitionOfUnity {
 public:
  /// `supports`: N nodes, N radii ρ_i (length), one shape; the PU owns them and builds the rtree.
  /// `weight`: validated here (InputError "pu.weight.*"; singular needs circular supports).
  Shepard(Supports supports, WeightParams weight);

  /// Throws PartitionOfUnityError where no support holds x (or every weight underflows to 0).
  /// With the singular weight, within q^k ≤ ε of a node the Kronecker-delta limit is returned:
  /// values e_j, zero gradients (the limit for k ≥ 2) and zero Hessians (the limit for k ≥ 3).
  void evaluate(const Vec2& x, Derivatives what, PuEvaluation& out) const override;

  Index node_count() const override { return supports_->size(); }
  const Vec2& node(Index i) const override { return supports_->nodes.points[static_cast<std::size_t>(i)]; }
  Box support_box(Index i) const override { return supports_->bounding_box(i); }
  bool is_interpolating() const override { return weight_.params().kind == WeightKind::singular; }
  Derivatives smoothness() const override { return weight_smoothness(weight_.params()); }
  int consistency_order() const override { return 0; }
  std::string name() const override;

  const Supports& supports() const { return *supports_; }
  const WeightFunction& weight() const { return weight_; }
  const NeighbourSearch& search() const { return search_; }

 private:
  std::unique_ptr<const Supports> supports_;  // heap-held: search_ keeps a pointer to it
  NeighbourSearch search_;
  WeightFunction weight_;
};

}  // namespace pum
