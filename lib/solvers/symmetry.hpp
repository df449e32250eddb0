#pragma once
// max |A − Aᴴ| of a sparse matrix without forming Aᴴ or the difference: one pass over A's
// non-zeros with a cursor per column, n indices of memory. Forming K − Kᵀ cost 3.7 s of the
// condition estimate on 1.3·10⁷ non-zeros (docs/benchmarks.md, "The condition estimate's cost").
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include <Eigen/SparseCore>

#include "core/types.hpp"

namespace pum {

/// max_ij |A_ij − conj(A_ji)| (a missing entry counts as 0); 0 for an exactly symmetric
/// (Hermitian) A. A: square, column-major; compressed or not, inner indices sorted in each column
/// (every Eigen operation keeps them sorted).
template <class Scalar, class StorageIndex>
double max_asymmetry(const Eigen::SparseMatrix<Scalar, Eigen::ColMajor, StorageIndex>& A) {
  using std::abs;
  auto conjugate = [](const Scalar& v) {
    if constexpr (Eigen::NumTraits<Scalar>::IsComplex) return std::conj(v); else return v;
  };
  const Index n = A.cols();
  const StorageIndex* outer = A.outerIndexPtr();
  const StorageIndex* counts = A.innerNonZeroPtr();  // null when compressed
  const StorageIndex* row = A.innerIndexPtr();
  const Scalar* value = A.valuePtr();
  auto end = [&](Index j) { return counts ? Index(outer[j]) + Index(counts[j]) : Index(outer[j + 1]); };
  double asymmetry = 0.0;
  // cursor[i]: the next entry of column i below the diagonal not yet paired. Columns j are taken
  // in increasing order and the rows i < j of each in increasing order, so the partner A(j, i) of
  // A(i, j) is the next unpaired lower entry of column i, if it exists; lower entries skipped on
  // the way have no stored partner.
  std::vector<Index> cursor(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) {
    Index p = outer[i];
    while (p < end(i) && Index(row[p]) < i) ++p;
    if (p < end(i) && Index(row[p]) == i) {
      asymmetry = std::max(asymmetry, double(abs(value[p] - conjugate(value[p]))));
      ++p;
    }
    cursor[static_cast<std::size_t>(i)] = p;
  }
  for (Index j = 0; j < n; ++j)
    for (Index p = outer[j]; p < end(j) && Index(row[p]) < j; ++p) {
      const Index i = row[p];
      Index& q = cursor[static_cast<std::size_t>(i)];
      for (; q < end(i) && Index(row[q]) < j; ++q) asymmetry = std::max(asymmetry, double(abs(value[q])));
      if (q < end(i) && Index(row[q]) == j) {
        asymmetry = std::max(asymmetry, double(abs(value[p] - conjugate(value[q]))));
        ++q;
      } else {
        asymmetry = std::max(asymmetry, double(abs(value[p])));
      }
    }
  for (Index i = 0; i < n; ++i)
    for (Index q = cursor[static_cast<std::size_t>(i)]; q < end(i); ++q)
      asymmetry = std::max(asymmetry, double(abs(value[q])));
  return asymmetry;
}

}  // namespace pum
