#include "enrichment/composite_basis.hpp"

#include "core/errors.hpp"

namespace pum {

CompositeBasis::CompositeBasis(std::vector<std::shared_ptr<const LocalBasis>> parts) {
  if (parts.empty()) throw InputError("enrichment", "a composite basis needs at least one part");
  for (std::size_t p = 0; p < parts.size(); ++p) {
    if (!parts[p]) throw InputError("enrichment", "part " + std::to_string(p) + " of a composite basis is null");
    if (const auto* composite = dynamic_cast<const CompositeBasis*>(parts[p].get())) {
      // Its parts are flat already (this constructor made them so): one level suffices.
      parts_.insert(parts_.end(), composite->parts_.begin(), composite->parts_.end());
    } else {
      if (parts[p]->size() < 1)
        throw InputError("enrichment", "part " + std::to_string(p) + " (" + parts[p]->name() + ") has no functions");
      parts_.push_back(std::move(parts[p]));
    }
  }
  offsets_.reserve(parts_.size() + 1);
  offsets_.push_back(0);
  for (const auto& part : parts_) offsets_.push_back(offsets_.back() + part->size());
  size_ = offsets_.back();
}

void CompositeBasis::evaluate(const Vec2& x, const Vec2& centre, double scale, Derivatives what,
                              BasisEvaluation& out) const {
  if (parts_.size() == 1) {  // nothing to concatenate
    parts_[0]->evaluate(x, centre, scale, what, out);
    return;
  }
  // LocalBasis::evaluate resizes its output to the part's size, so a part cannot write into a block
  // of `out`; it writes into a scratch that is copied. The scratch must not be a member (evaluate
  // is const and called concurrently from several threads), and one thread_local scratch shared by
  // all parts would be resized, i.e. reallocated, between parts of different sizes on every call.
  // Hence one thread_local scratch per part size k: scratch[k] only ever holds k rows, so after the
  // first evaluation of each size on a thread nothing is allocated. A composite evaluated from
  // inside a part (a user basis wrapping one; parts are never composites themselves) would reuse
  // the scratch its caller is writing: such nested calls use a local scratch instead.
  thread_local std::vector<BasisEvaluation> scratch;
  thread_local int depth = 0;
  struct DepthGuard {
    int& d;
    explicit DepthGuard(int& d) : d(d) { ++d; }
    ~DepthGuard() { --d; }
  };
  const bool nested = depth > 0;
  const DepthGuard guard(depth);
  BasisEvaluation local;  // empty unless nested: no allocation
  const bool grad = wants(what, Derivatives::gradients), hess = wants(what, Derivatives::hessians);
  out.values.resize(size_);
  if (grad) out.gradients.resize(size_, 2);
  if (hess) out.hessians.resize(size_, 3);
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    const Index k = offsets_[p + 1] - offsets_[p], first = offsets_[p];
    if (!nested && scratch.size() <= static_cast<std::size_t>(k)) scratch.resize(static_cast<std::size_t>(k) + 1);
    BasisEvaluation& s = nested ? local : scratch[static_cast<std::size_t>(k)];
    parts_[p]->evaluate(x, centre, scale, what, s);
    out.values.segment(first, k) = s.values;
    if (grad) out.gradients.middleRows(first, k) = s.gradients;
    if (hess) out.hessians.middleRows(first, k) = s.hessians;
  }
}

std::string CompositeBasis::name() const {
  std::string out;
  for (std::size_t p = 0; p < parts_.size(); ++p) out += (p == 0 ? "" : " + ") + parts_[p]->name();
  return out;
}

}  // namespace pum
