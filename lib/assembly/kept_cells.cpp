#include "assembly/kept_cells.hpp"

#include <algorithm>
#include <boost/geometry/index/rtree.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "core/errors.hpp"
#include "core/parallel.hpp"
#include "geometry/domain_geometry.hpp"

namespace pum {

namespace {

namespace bgi = boost::geometry::index;

bool same_points(const QuadratureCell& a, const QuadratureCell& b) {
  if (a.points.size() != b.points.size() || a.region != b.region) return false;
  for (std::size_t k = 0; k < a.points.size(); ++k)
    if (a.points[k].x != b.points[k].x || a.points[k].weight != b.points[k].weight) return false;
  return true;
}

/// node i carries the basis {1} only: its one function is φ_i, at DOF first_dof(i).
std::vector<char> plain_nodes(const ApproximationSpace& space) {
  std::vector<char> plain(static_cast<std::size_t>(space.node_count()));
  for (Index i = 0; i < space.node_count(); ++i)
    plain[static_cast<std::size_t>(i)] =
        space.node_dof_count(i) == 1 && dynamic_cast<const ConstantBasis*>(space.node_basis(i).get()) != nullptr;
  return plain;
}

/// The support boxes of the nodes that are not plain, in a Boost.Geometry rtree: a box meets
/// none of them when every function non-zero in it is a plain φ_i (the support boxes contain the
/// supports, PartitionOfUnity::support_box), whether or not the PU has a cell-wise candidate
/// search. Boxes are closed: touching counts as meeting.
class EnrichedSupports {
 public:
  EnrichedSupports(const ApproximationSpace& space, const std::vector<char>& plain) {
    std::vector<BgBox> boxes;
    for (Index i = 0; i < space.node_count(); ++i)
      if (!plain[static_cast<std::size_t>(i)]) boxes.push_back(to_bg(space.pu().support_box(i)));
    tree_ = Tree(boxes.begin(), boxes.end());
  }
  bool meets(const Box& box) const { return tree_.qbegin(bgi::intersects(to_bg(box))) != tree_.qend(); }

 private:
  using Tree = bgi::rtree<BgBox, bgi::rstar<16>>;
  Tree tree_;
};

constexpr std::size_t cells_per_block = 32;

/// m's entries, sorted by column, then row.
std::vector<Eigen::Triplet<double, int>> sorted_triplets(const SystemMatrix<double>& m) {
  std::vector<Eigen::Triplet<double, int>> t;
  t.reserve(static_cast<std::size_t>(m.nonZeros()));
  for (Index col = 0; col < m.outerSize(); ++col)
    for (SystemMatrix<double>::InnerIterator it(m, col); it; ++it)
      t.emplace_back(static_cast<int>(it.row()), static_cast<int>(col), it.value());
  return t;
}

/// `list` in the configuration's numbering `to` (−1: not plain, an error).
std::vector<Eigen::Triplet<double, int>> mapped(const std::vector<Eigen::Triplet<double, int>>& list,
                                                const std::vector<int>& to) {
  std::vector<Eigen::Triplet<double, int>> out;
  out.reserve(list.size());
  for (const auto& t : list) {
    const int row = to[static_cast<std::size_t>(t.row())], col = to[static_cast<std::size_t>(t.col())];
    if (row < 0 || col < 0) throw NumericalError("integrate_with_kept_cells: a kept cell has a function that is not plain");
    out.emplace_back(row, col, t.value());
  }
  return out;
}

/// The box around the cells' bounds (a zero box at the origin for no cells).
Box cells_extent(const std::vector<QuadratureCell>& cells) {
  if (cells.empty()) return Box{Vec2::Zero(), Vec2::Zero()};
  Box extent{cells.front().bounds.lo, cells.front().bounds.hi};
  for (const QuadratureCell& cell : cells) {
    extent.lo = extent.lo.cwiseMin(cell.bounds.lo);
    extent.hi = extent.hi.cwiseMax(cell.bounds.hi);
  }
  return extent;
}

/// Blocks of neighbouring cells: Morton order of the centres on a 2^16 grid over their extent.
std::vector<KeptCells::Block> make_blocks(const std::vector<QuadratureCell>& cells) {
  const Box extent = cells_extent(cells);
  const auto spread = [](std::uint64_t v) {  // bits b → 2b
    v &= 0xffff;
    v = (v | (v << 8)) & 0x00ff00ff;
    v = (v | (v << 4)) & 0x0f0f0f0f;
    v = (v | (v << 2)) & 0x33333333;
    return (v | (v << 1)) & 0x55555555;
  };
  const auto grid = [](double v, double lo, double width) {
    return static_cast<std::uint64_t>(std::clamp(width > 0.0 ? (v - lo) / width : 0.0, 0.0, 1.0) * 65535.0);
  };
  std::vector<std::pair<std::uint64_t, Index>> order(cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const Vec2 c = 0.5 * (cells[k].bounds.lo + cells[k].bounds.hi);
    order[k] = {spread(grid(c.x(), extent.lo.x(), extent.width())) |
                    (spread(grid(c.y(), extent.lo.y(), extent.height())) << 1),
                static_cast<Index>(k)};
  }
  std::sort(order.begin(), order.end());
  std::vector<KeptCells::Block> blocks((cells.size() + cells_per_block - 1) / cells_per_block);
  for (std::size_t k = 0; k < order.size(); ++k) blocks[k / cells_per_block].cells.push_back(order[k].second);
  for (KeptCells::Block& b : blocks) b.in_sum.assign(b.cells.size(), 0);
  return blocks;
}

/// The block's sum again, over its cells marked in `in_step` (indexed by uncut cell).
void rebuild(KeptCells::Block& b, const KeptCells& kept, const std::vector<char>& in_step,
             std::span<const Integrand<double>* const> terms, double& evaluation_seconds) {
  std::vector<Index> members;
  for (std::size_t k = 0; k < b.cells.size(); ++k) {
    b.in_sum[k] = in_step[static_cast<std::size_t>(b.cells[k])];
    if (b.in_sum[k]) members.push_back(b.cells[k]);
  }
  b.built = true;
  b.matrix.clear();
  b.gram.clear();
  b.rhs.clear();
  b.points = 0;
  if (members.empty()) return;
  Assembler<double> part(*kept.plain, kept.components);
  part.collect_gram(kept.gram);
  part.integrate(*kept.uncut, members, terms);
  b.matrix = sorted_triplets(part.take_matrix());
  if (kept.gram) b.gram = sorted_triplets(part.take_gram());
  for (Index u = 0; u < part.rhs().size(); ++u)
    if (part.rhs()[u] != 0.0) b.rhs.emplace_back(u, part.rhs()[u]);
  b.points = part.points();
  evaluation_seconds += part.evaluation_seconds();
}

}  // namespace

std::vector<Index> uncut_origin(const std::vector<QuadratureCell>& cells, const std::vector<QuadratureCell>& uncut) {
  std::vector<Index> origin(cells.size(), -1);
  std::size_t u = 0;
  for (std::size_t j = 0; j < cells.size() && u < uncut.size(); ++j) {
    if (cells[j].outline.empty()) continue;  // a piece of a cut cell
    std::size_t v = u;
    while (v < uncut.size() && uncut[v].outline != cells[j].outline) ++v;
    if (v == uncut.size()) continue;  // not from this rule
    if (same_points(cells[j], uncut[v])) origin[j] = static_cast<Index>(v);
    u = v + 1;
  }
  return origin;
}

void integrate_with_kept_cells(Assembler<double>& assembler, KeptCells& kept, const std::vector<QuadratureCell>& cells,
                               std::span<const Integrand<double>* const> terms) {
  const ApproximationSpace& space = assembler.space();
  if (!kept.uncut || kept.origin.size() != cells.size())
    throw NumericalError("integrate_with_kept_cells: the kept cells do not describe this rule (" +
                         std::to_string(kept.origin.size()) + " origins for " + std::to_string(cells.size()) +
                         " cells)");
  const std::vector<QuadratureCell>& uncut = *kept.uncut;
  const int C = assembler.components();
  const Index nodes = space.node_count();
  if (uncut.empty()) {
    assembler.integrate(cells, terms);
    return;
  }
  std::size_t in_blocks = 0;
  for (const KeptCells::Block& b : kept.blocks) in_blocks += b.cells.size();
  if (!kept.plain || kept.plain->pu_pointer() != space.pu_pointer() || kept.components != C ||
      in_blocks != uncut.size() || (assembler.collecting_gram() && !kept.gram)) {
    kept.plain = std::make_shared<const ApproximationSpace>(space.pu_pointer());
    kept.components = C;
    kept.gram = assembler.collecting_gram();
    kept.blocks = make_blocks(uncut);
  }
  // The plain cells of this configuration; the others are integrated for it.
  const std::vector<char> plain = plain_nodes(space);
  const EnrichedSupports enriched(space, plain);
  std::vector<char> in_step(uncut.size(), 0);
  std::vector<Index> rest;
  for (std::size_t j = 0; j < cells.size(); ++j) {
    const Index u = kept.origin[j];
    if (u >= 0 && !enriched.meets(cells[j].bounds)) in_step[static_cast<std::size_t>(u)] = 1;
    else rest.push_back(static_cast<Index>(j));
  }
  std::vector<std::size_t> changed;
  for (std::size_t k = 0; k < kept.blocks.size(); ++k) {
    const KeptCells::Block& b = kept.blocks[k];
    bool same = b.built;
    for (std::size_t c = 0; c < b.cells.size() && same; ++c) same = b.in_sum[c] == in_step[static_cast<std::size_t>(b.cells[c])];
    if (!same) changed.push_back(k);
  }
  // One block per task: each block's own assembly then runs on its thread alone (its loops are
  // one chunk, its sparse build a nested region), instead of a parallel region per block.
  std::vector<double> seconds(changed.size(), 0.0);
  for_each_chunk(static_cast<Index>(changed.size()), 1, [&](Index k, ChunkRange) {
    rebuild(kept.blocks[changed[static_cast<std::size_t>(k)]], kept, in_step, terms, seconds[static_cast<std::size_t>(k)]);
  });
  kept.evaluation_seconds = 0.0;
  for (const double t : seconds) kept.evaluation_seconds += t;
  kept.rebuilt_blocks = static_cast<Index>(changed.size());
  kept.kept = static_cast<Index>(cells.size() - rest.size());
  kept.integrated = static_cast<Index>(rest.size());

  assembler.integrate(cells, rest, terms);
  // The blocks' sums in the configuration's numbering (c·dofs + first_dof(i)), in block order.
  const Index n = space.dof_count();
  std::vector<int> to(static_cast<std::size_t>(C * nodes), -1);
  for (int c = 0; c < C; ++c)
    for (Index i = 0; i < nodes; ++i)
      if (plain[static_cast<std::size_t>(i)]) to[static_cast<std::size_t>(c * nodes + i)] = static_cast<int>(c * n + space.first_dof(i));
  // The Gram part: one function per plain node, node i's φ_i at DOF first_dof(i) (component 0's map).
  const std::vector<int> to_gram(to.begin(), to.begin() + nodes);
  for (const KeptCells::Block& b : kept.blocks) {
    for (const auto& [u, v] : b.rhs) assembler.add_rhs(to[static_cast<std::size_t>(u)], v);
    assembler.add_sorted(mapped(b.matrix, to), b.points,
                         assembler.collecting_gram() ? mapped(b.gram, to_gram) : std::vector<Eigen::Triplet<double, int>>{});
  }
}

}  // namespace pum
