// add_sparse (assembly/assembler.hpp): a += b in place when b's pattern lies in a's, by a merge
// otherwise; both give Eigen's a + b to the bit.
#include <catch2/catch.hpp>

#include <random>

#include "assembly/assembler.hpp"

using namespace pum;

namespace {

SystemMatrix<double> random_matrix(Index n, double density, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pick(0.0, 1.0);
  std::vector<Eigen::Triplet<double, int>> t;
  for (int c = 0; c < n; ++c)
    for (int r = 0; r < n; ++r)
      if (pick(rng) < density) t.emplace_back(r, c, u(rng));
  SystemMatrix<double> m(n, n);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

}  // namespace

TEST_CASE("add_sparse: in place and by merge, Eigen's a + b to the bit", "[assembly]") {
  std::mt19937 rng(7);
  const SystemMatrix<double> a = random_matrix(40, 0.3, rng);
  // b inside a's pattern (a's entries scaled) and b with entries of its own.
  const SystemMatrix<double> inside = 0.5 * a;
  const SystemMatrix<double> outside = random_matrix(40, 0.2, rng);
  for (const SystemMatrix<double>* b : {&inside, &outside}) {
    SystemMatrix<double> sum = a;
    add_sparse(sum, *b);
    const SystemMatrix<double> expected = a + *b;
    REQUIRE(sum.nonZeros() == expected.nonZeros());
    CHECK(SystemMatrix<double>(sum - expected).norm() == 0.0);
  }
  CHECK(outside.nonZeros() > 0);
}
