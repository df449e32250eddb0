#pragma once
// What Shepard and MLS share (Fries & Matthies 2004, §4.2, §4.5): node supports with their
// rtree, one weight function, the neighbour search at a point (per point, or among the
// candidates of a cell), the optional support-modification criterion (§6.4) and the weights
// w_i(x) with their derivatives. A derived PU adds only its algebra on the weights: Shepard
// normalises them (§4.2.5), MLS solves the k × k system (§4.6).
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "geometry/supports.hpp"
#include "pu/distance_criterion.hpp"
#include "pu/partition_of_unity.hpp"
#include "pu/weight_function.hpp"

namespace pum {

class WeightedPartitionOfUnity : public PartitionOfUnity {
 public:
  /// Searches the supports that contain x (rtree), forms the weights and hands them to the
  /// derived PU. Thread-safe (thread_local scratch only).
  void evaluate(const Vec2& x, Derivatives what, PuEvaluation& out) const final;
  /// The same with the search restricted to `candidates` (candidates() of a box holding x): a
  /// filter of O(candidates.size()) instead of a tree query. Bit-identical to the per-point
  /// evaluate when the candidates hold every support that contains x; otherwise (x outside the
  /// box: the caller's error, not detected) the missing nodes are simply absent.
  void evaluate(const Vec2& x, Derivatives what, PuEvaluation& out,
                std::span<const Index> candidates) const final;
  /// The nodes whose support box intersects `box` (NeighbourSearch::find_intersecting), ascending.
  void candidates(const Box& box, std::vector<Index>& out) const final;

  Index node_count() const final { return supports_->size(); }
  const Vec2& node(Index i) const final { return supports_->nodes.points[static_cast<std::size_t>(i)]; }
  /// The box of the unmodified support (a distance criterion only shrinks supports).
  Box support_box(Index i) const final { return supports_->bounding_box(i); }
  /// The unmodified support: a circle or a box (SupportShape). Exact without a distance
  /// criterion; with one (which only shrinks supports) a superset.
  SupportGeometry support_geometry(Index i) const final;
  bool is_interpolating() const final { return weight_.params().kind == WeightKind::singular; }
  Derivatives smoothness() const final { return weight_smoothness(weight_.params()); }

  const Supports& supports() const { return *supports_; }
  const WeightFunction& weight() const { return weight_; }
  const NeighbourSearch& search() const { return search_; }
  /// The support-modification criterion, nullptr for the Euclidean distance (the fast path).
  const DistanceCriterion* distance_criterion() const { return criterion_.get(); }

 protected:
  /// `supports`: N nodes, N radii ρ_i (length), one shape; the PU owns them and builds the rtree.
  /// `weight`: validated (InputError "pu.weight.*"; singular needs circular supports).
  /// `criterion`: optional (nullptr: d_i = |x − x_i|); needs circular supports
  /// (InputError "pu.support"), since it replaces the one distance of a circular weight.
  WeightedPartitionOfUnity(Supports supports, WeightParams weight, std::shared_ptr<const DistanceCriterion> criterion);

  /// Throws PartitionOfUnityError unless n neighbours at x suffice for this PU (called after the
  /// search and the criterion, before the weights; out is already sized for n).
  virtual void check_neighbour_count(const Vec2& x, Index n) const = 0;
  /// The derived PU's algebra. On entry out.nodes holds the neighbours of x (ascending, n of
  /// them, accepted by check_neighbour_count), out.values the weights w_i(x) and, as `what`
  /// asks, out.gradients ∇w_i (n×2) and out.hessians ∇²w_i (n×3): the weights relative to the
  /// reference node (WeightFunction::evaluate_relative). Overwrites them with φ_i and its
  /// derivatives. Not called at a node of the singular weight (there the Kronecker delta is set).
  virtual void combine_weights(const Vec2& x, Derivatives what, PuEvaluation& out) const = 0;

  /// "weight=<kind>, support=<circle|rectangle>[, distance=<criterion>]", for name().
  std::string description() const;
  double radius(Index i) const { return supports_->radius[static_cast<std::size_t>(i)]; }

 private:
  // From out.nodes (the supports that contain x): applies the criterion, sizes out, checks the
  // count, sets the Kronecker delta or the weights and calls combine_weights.
  void evaluate_neighbours(const Vec2& x, Derivatives what, PuEvaluation& out) const;

  std::unique_ptr<const Supports> supports_;  // heap-held: search_ keeps a pointer to it
  NeighbourSearch search_;
  WeightFunction weight_;
  std::shared_ptr<const DistanceCriterion> criterion_;
};

}  // namespace pum
