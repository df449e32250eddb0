#include <catch2/catch.hpp>
#include <complex>
#include <random>

#include "solvers/symmetry.hpp"
#include "solvers/test_matrices.hpp"

using namespace pum;
using namespace pum::test;

namespace {
// max |A − Aᴴ| formed explicitly: the reference for max_asymmetry.
template <class Scalar>
double explicit_asymmetry(const Eigen::SparseMatrix<Scalar>& A) {
  const Eigen::SparseMatrix<Scalar> difference = A - Eigen::SparseMatrix<Scalar>(A.adjoint());
  double m = 0.0;
  for (Index j = 0; j < difference.outerSize(); ++j)
    for (typename Eigen::SparseMatrix<Scalar>::InnerIterator it(difference, j); it; ++it)
      m = std::max(m, std::abs(it.value()));
  return m;
}
}  // namespace

TEST_CASE("max_asymmetry equals max|A − Aᴴ| formed explicitly", "[solvers]") {
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::uniform_int_distribution<int> index(0, 59);
  // Exactly symmetric, with explicitly stored zeros and a missing diagonal.
  SparseMatrix symmetric = laplacian_2d(12);
  symmetric.coeffRef(3, 40) = symmetric.coeffRef(40, 3) = 0.0;
  CHECK(max_asymmetry(symmetric) == 0.0);
  for (int trial = 0; trial < 20; ++trial) {
    INFO("trial " << trial);
    // A symmetric random pattern, then some entries perturbed, some partners missing (a
    // structurally unsymmetric pattern), in compressed and uncompressed storage.
    Triplets t;
    for (int k = 0; k < 300; ++k) {
      const int i = index(generator), j = index(generator);
      const double v = value(generator);
      t.emplace_back(i, j, v);
      if (k % 7 != 0) t.emplace_back(j, i, k % 5 == 0 ? v + 1e-3 * value(generator) : v);
    }
    SparseMatrix A = from_triplets(60, 60, t);
    const double expected = explicit_asymmetry(A);
    CHECK(max_asymmetry(A) == expected);
    A.uncompress();
    CHECK(max_asymmetry(A) == expected);
    // The symmetric part is symmetric to round-off of the sum.
    const SparseMatrix sym = 0.5 * (SparseMatrix(A) + SparseMatrix(SparseMatrix(A).transpose()));
    CHECK(max_asymmetry(sym) <= 1e-15);
  }
  // Complex: Hermitian has zero asymmetry, complex symmetric (Aᵀ = A ≠ Aᴴ) does not.
  const ComplexSparseMatrix helmholtz = helmholtz_2d_impedance(6, 3.0);
  CHECK(max_asymmetry(helmholtz) == explicit_asymmetry(helmholtz));
  CHECK(max_asymmetry(helmholtz) > 0.0);
  const ComplexSparseMatrix hermitian = ComplexSparseMatrix(helmholtz.adjoint()) + helmholtz;
  CHECK(max_asymmetry(hermitian) == explicit_asymmetry(hermitian));
  CHECK(max_asymmetry(hermitian) <= 1e-14);
}
