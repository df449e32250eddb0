#pragma once
// A node's local basis made of several parts, concatenated in order (Fries & Matthies 2004, §5.7:
// the local approximation space V_i may combine polynomials with "a priori knowledge" functions).
// Example: PolynomialBasis(2, monomial) followed by CornerSingularBasis(c, θ0, ω, false) gives
//   L_i = {1, ξ, η, ξ², ξη, η², g}:
// the standard p-enrichment near a re-entrant corner plus its singular function. Function k of
// part p is function part_offset(p) + k of the composite; each part sees the same x, centre and
// scale, so a node-relative part (polynomials) and a global part (corner function) mix freely.
#include <memory>
#include <string>
#include <vector>

#include "enrichment/local_basis.hpp"

namespace pum {

class CompositeBasis final : public LocalBasis {
 public:
  /// `parts`: ≥ 1 bases, none null and none of size 0 (InputError "enrichment"). A part that is
  /// itself a CompositeBasis is replaced by its parts, so parts() is always flat.
  explicit CompositeBasis(std::vector<std::shared_ptr<const LocalBasis>> parts);

  /// Σ of the part sizes.
  int size() const override { return size_; }
  /// Values (size()), gradients (size()×2), Hessians (size()×3) of all parts, block p in rows
  /// part_offset(p) .. part_offset(p) + part(p).size() − 1. Thread-safe; after the first calls on
  /// a thread it allocates nothing beyond resizing `out` (see the .cpp for the scratch).
  void evaluate(const Vec2& x, const Vec2& centre, double scale, Derivatives what,
                BasisEvaluation& out) const override;
  /// The part names joined with " + ", e.g.
  /// "polynomial(degree=2, family=monomial, constant=true) + corner_singular(exponent=0.666667, constant=false)".
  std::string name() const override;

  int part_count() const { return static_cast<int>(parts_.size()); }
  /// Part p, 0 ≤ p < part_count() (std::out_of_range otherwise).
  const LocalBasis& part(int p) const { return *parts_.at(static_cast<std::size_t>(p)); }
  /// Index of the first function of part p in the composite (0 for p = 0), 0 ≤ p < part_count().
  int part_offset(int p) const { return offsets_.at(static_cast<std::size_t>(p)); }
  const std::vector<std::shared_ptr<const LocalBasis>>& parts() const { return parts_; }

 private:
  std::vector<std::shared_ptr<const LocalBasis>> parts_;
  std::vector<int> offsets_;  ///< part_count() + 1 entries, offsets_.back() = size_
  int size_ = 0;
};

}  // namespace pum
