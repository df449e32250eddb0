#include "pu/weighted_partition_of_unity.hpp"

#include "core/errors.hpp"

namespace pum {

WeightedPartitionOfUnity::WeightedPartitionOfUnity(Supports supports, WeightParams weight,
                                                   std::shared_ptr<const DistanceCriterion> criterion)
    : supports_(std::make_unique<const Supports>(std::move(supports))),
      search_(*supports_),
      weight_(weight, supports_->shape),
      criterion_(std::move(criterion)) {
  if (criterion_ && supports_->shape != SupportShape::circle)
    throw InputError("pu.support", "a distance criterion (" + criterion_->name() +
                                       ") needs circular supports: it replaces the one distance |x - x_i| "
                                       "of a circular weight, a rectangular support has two");
}

std::string WeightedPartitionOfUnity::description() const {
  std::string s = "weight=" + to_string(weight_.params().kind) +
                  ", support=" + (supports_->shape == SupportShape::circle ? "circle" : "rectangle");
  if (criterion_) s += ", distance=" + criterion_->name();
  return s;
}

void WeightedPartitionOfUnity::candidates(const Box& box, std::vector<Index>& out) const {
  search_.find_intersecting(box, out);
}

void WeightedPartitionOfUnity::evaluate(const Vec2& x, Derivatives what, PuEvaluation& out) const {
  search_.find(x, out.nodes);
  evaluate_neighbours(x, what, out);
}

void WeightedPartitionOfUnity::evaluate(const Vec2& x, Derivatives what, PuEvaluation& out,
                                        std::span<const Index> candidates) const {
  search_.find(x, candidates, out.nodes);
  evaluate_neighbours(x, what, out);
}

void WeightedPartitionOfUnity::evaluate_neighbours(const Vec2& x, Derivatives what, PuEvaluation& out) const {
  const bool grad = wants(what, Derivatives::gradients), hess = wants(what, Derivatives::hessians);

  // Fries & Matthies 2004, §6.4: the criterion replaces d_i = |x − x_i| or hides node i. Kept per
  // surviving neighbour: q_i = d_i/ρ_i with its derivatives for the modified distances, and for
  // every node with the singular weight, whose common factor c = q_m^k needs them in one form.
  struct Argument {
    WeightArgument q;
    bool euclidean = true;
  };
  thread_local std::vector<Argument> args;
  const bool singular = weight_.params().kind == WeightKind::singular;
  bool any_modified = false;  // false: the plain path below, bit for bit
  if (criterion_) {
    args.clear();
    std::size_t kept = 0;
    for (const Index i : out.nodes) {
      NodeDistance d;
      const DistanceStatus status = criterion_->distance(i, node(i), x, what, d);
      if (status == DistanceStatus::invisible) continue;
      Argument arg;
      if (status == DistanceStatus::modified) {
        const double inv_r = 1.0 / radius(i);
        arg.q = WeightArgument{d.value * inv_r, d.gradient * inv_r, d.hessian * inv_r};
        arg.euclidean = false;
        if (!(arg.q.value < 1.0)) continue;
        any_modified = true;
      } else if (singular) {
        arg.q = euclidean_argument(x - node(i), radius(i), what);
      }
      out.nodes[kept++] = i;
      args.push_back(arg);
    }
    out.nodes.resize(kept);
  }

  const Index n = out.size();
  out.values.resize(n);
  out.gradients.resize(grad ? n : 0, 2);
  out.hessians.resize(hess ? n : 0, 3);
  check_neighbour_count(x, n);
  if (n == 0) return;  // accepted by the derived PU (Shepard and MLS throw): nothing to weigh

  // Singular weight: on (or within q^k ≤ ε of) the nearest node, the Kronecker-delta limit.
  // Every other kind: the first neighbour, unused.
  WeightReference reference;
  if (any_modified) {
    if (singular)
      for (Index a = 1; a < n; ++a)
        if (args[static_cast<std::size_t>(a)].q.value < args[static_cast<std::size_t>(reference.local)].q.value)
          reference.local = a;
    reference.at_node = singular && weight_.is_at_node(args[static_cast<std::size_t>(reference.local)].q.value);
  } else {
    reference = weight_reference(weight_, *supports_, x, out.nodes);
  }
  if (reference.at_node) {
    out.set_kronecker_delta(reference.local);
    return;
  }

  for (Index a = 0; a < n; ++a) {
    const Index i = out.nodes[static_cast<std::size_t>(a)];
    // The offset form for the Euclidean distances (exact at x = x_i), unless the singular
    // weight's common factor comes from a modified distance.
    const bool offset_form = !any_modified || (!singular && args[static_cast<std::size_t>(a)].euclidean);
    const NodeWeight w =
        offset_form ? weight_.evaluate_relative(x - node(i), radius(i), reference.offset, reference.radius,
                                                a == reference.local, what)
                    : weight_.evaluate_relative(args[static_cast<std::size_t>(a)].q,
                                                args[static_cast<std::size_t>(reference.local)].q,
                                                a == reference.local, what);
    out.values(a) = w.value;
    if (grad) out.gradients.row(a) = w.gradient.transpose();
    if (hess) out.hessians.row(a) = w.hessian.transpose();
  }
  combine_weights(x, what, out);
}

SupportGeometry WeightedPartitionOfUnity::support_geometry(Index i) const {
  SupportGeometry g;
  g.box = support_box(i);
  if (supports_->shape == SupportShape::circle) {
    g.shape = SupportGeometry::Shape::circle;
    g.centre = node(i);
    g.radius = radius(i);
  }
  return g;
}

}  // namespace pum
