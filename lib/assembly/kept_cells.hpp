#pragma once
// The domain contribution of the plain cells, kept from one configuration to the next.
//
// Crack growth with growth.reuse (problem/build_problem.hpp, ReusableParts) keeps the PU and the
// uncut element rules over the steps; only the enrichment about the tips and the crack cut change.
// A cell on which every shape function is a plain PU function φ_i (no support box of a node with
// another basis meets it: not enriched, so not cut by a crack nor in a tip zone, and not cut by
// the crack rule) contributes the same block in every step: the same points, the same φ_i (the
// PU is the same object), only at other DOF numbers. The uncut cells are grouped into blocks of
// 32 neighbours (Morton order of their centres); each block keeps the sum of its plain cells'
// contributions in the numbering of the PU itself (unknown c·nodes + i for node i, component c),
// integrated again only when a cell of the block joins or leaves the plain set. Each step
// integrates the cells that are not plain and adds the blocks' sums, mapped to the step's DOFs
// (node i's first DOF, space/approximation_space.hpp: node-major, so the map is monotone and
// keeps the triplets' order), as lists of the assembler's final sparse build.
//
// While the assembler sums the Gram matrix for the dependency check (Assembler::collect_gram),
// the blocks keep their part of it too: the plain × plain entries Σ w φ_i φ_j of their cells, in
// the PU's numbering, mapped and appended like the matrix's lists. A plain function's products
// with an enriched one live on cells that meet the enriched node's support box, never kept, so
// the Gram matrix the check receives is the full sum's up to the order of the sums.
//
// A block's sum depends only on which of its cells are plain in this configuration, never on
// the steps before: a run restarted from a step assembles the same system to the bit. The
// system equals a full assembly up to the order of the sums (1e-16 relative on
// tests/io/test_kept_cells.cpp's plate).
//
// Valid while the weak form, its data and the components stay those the sums were built with: the
// growth loop parses the same problem with new polylines only. Real systems only.
#include <memory>
#include <span>
#include <vector>

#include "assembly/assembler.hpp"

namespace pum {

struct KeptCells {
  /// Set by build_problem for each configuration: the uncut rule (ReusableParts::cells) and,
  /// per entry of the configuration's Discretisation::cells, the index of the uncut cell it is
  /// (−1 for the crack's pieces and the re-integrated tip cells).
  const std::vector<QuadratureCell>* uncut = nullptr;
  std::vector<Index> origin;

  /// One block of the uncut cells: its cells, which of them its sum holds, the sum.
  struct Block {
    std::vector<Index> cells;
    std::vector<char> in_sum;
    bool built = false;
    std::vector<Eigen::Triplet<double, int>> matrix;  ///< sorted by column, then row
    std::vector<Eigen::Triplet<double, int>> gram;    ///< the same, node numbering (when KeptCells::gram)
    std::vector<std::pair<Index, double>> rhs;
    Index points = 0;
  };
  std::vector<Block> blocks;
  int components = 0;
  bool gram = false;  ///< the blocks hold their Gram part
  std::shared_ptr<const ApproximationSpace> plain;  ///< the PU's own space the sums are assembled in

  // What the last assembly did (tests and costs): cells taken from the blocks' sums, blocks
  // integrated again, and cells integrated for the step itself (not plain, or not uncut).
  Index kept = 0, rebuilt_blocks = 0, integrated = 0;
  double evaluation_seconds = 0.0;  ///< of the blocks integrated again (Assembler::evaluation_seconds)
};

/// assembler.integrate(cells, terms), with the plain cells' part taken from `kept` (updated).
/// `cells` must be the configuration's domain rule that kept.origin describes; the assembler's
/// space is the configuration's space on the PU kept.uncut was made for.
void integrate_with_kept_cells(Assembler<double>& assembler, KeptCells& kept, const std::vector<QuadratureCell>& cells,
                               std::span<const Integrand<double>* const> terms);

/// Which uncut cell each of `cells` is: cut_cells_by_cracks keeps the order and moves the cells
/// it does not touch unchanged, so a walk matching outlines, then points, finds them (−1: none).
std::vector<Index> uncut_origin(const std::vector<QuadratureCell>& cells, const std::vector<QuadratureCell>& uncut);

}  // namespace pum
