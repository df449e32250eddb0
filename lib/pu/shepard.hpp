#pragma once
// Shepard's partition of unity φ_i = w_i / Σ_j w_j (Fries & Matthies 2004, §4.2.5): MLS with the
// constant basis, consistency order 0, no moment matrix to factorise. Supports, search, weights
// and the distance criterion: WeightedPartitionOfUnity.
#include <memory>

#include "pu/weighted_partition_of_unity.hpp"

namespace pum {

class Shepard final : public WeightedPartitionOfUnity {
 public:
  /// `supports`: N nodes, N radii ρ_i (length), one shape; the PU owns them and builds the rtree.
  /// `weight`: validated here (InputError "pu.weight.*"; singular needs circular supports).
  /// `criterion`: optional support modification (§6.4; circular supports only, InputError
  /// "pu.support").
  ///
  /// evaluate() throws PartitionOfUnityError where no support holds x (or every weight
  /// underflows to 0). With the singular weight, within q^k ≤ ε of a node the Kronecker-delta
  /// limit is returned: values e_j, zero gradients (the limit for k ≥ 2) and zero Hessians (the
  /// limit for k ≥ 3).
  Shepard(Supports supports, WeightParams weight, std::shared_ptr<const DistanceCriterion> criterion = nullptr);

  int consistency_order() const override { return 0; }
  std::string name() const override;

 private:
  void check_neighbour_count(const Vec2& x, Index n) const override;
  void combine_weights(const Vec2& x, Derivatives what, PuEvaluation& out) const override;
};

}  // namespace pum
