#include <catch2/catch.hpp>
#include <random>

#include "core/errors.hpp"
#include "geometry/supports.hpp"

using namespace pum;

TEST_CASE("neighbour search agrees with a brute-force scan", "[geometry]") {
  const auto shape = GENERATE(SupportShape::circle, SupportShape::rectangle);
  Supports s{perturbed_grid(Box{}, 15, 12, 0.4, 7), {}, shape};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> r(0.05, 0.3), u(-0.1, 1.1);
  for (Index i = 0; i < s.size(); ++i) s.radius.push_back(r(rng));
  NeighbourSearch search(s);
  std::vector<Index> found;
  for (int k = 0; k < 500; ++k) {
    const Vec2 x(u(rng), u(rng));
    search.find(x, found);
    std::vector<Index> brute;
    for (Index i = 0; i < s.size(); ++i)
      if (s.contains(i, x)) brute.push_back(i);
    REQUIRE(found == brute);
  }
}

TEST_CASE("dilatation from the m-th neighbour on a regular grid", "[geometry]") {
  const NodeCloud grid = regular_grid(Box{}, 11, 11);
  const auto rho = dilatation_from_neighbour(grid, 2.0, 1);
  for (double v : rho) CHECK(v == Approx(0.2).epsilon(1e-12));
  // Interior nodes: the 5th nearest neighbour is a diagonal one at h·√2.
  const auto rho5 = nth_neighbour_distance(grid, 5);
  CHECK(rho5[5 * 11 + 5] == Approx(0.1 * std::sqrt(2.0)).epsilon(1e-12));
}

TEST_CASE("node generators", "[geometry]") {
  const Box box{Vec2(-1, 2), Vec2(3, 4)};
  const NodeCloud p = perturbed_grid(box, 9, 5, 0.4, 11);
  REQUIRE(p.size() == 45);
  for (const Vec2& x : p.points) CHECK(box.contains(x));
  CHECK(p.points[0] == box.lo);
  CHECK(p.points[44] == box.hi);
  const NodeCloud h = halton_points(box, 100, 8);
  REQUIRE(h.size() == 100 + 32);
  for (const Vec2& x : h.points) CHECK(box.contains(x));
  CHECK_THROWS_AS(perturbed_grid(box, 3, 3, 0.6, 1), InputError);
  CHECK_THROWS_AS(read_nodes_csv("/nonexistent.csv"), InputError);
}
