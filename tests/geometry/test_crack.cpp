// Crack geometry: level sets φ, ψ and the tip polar coordinates against closed forms (straight,
// rotated by 30°, kinked), the pieces inside circles, boxes and polygons at touching
// configurations, and the validation against a domain.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "geometry/crack.hpp"

using namespace pum;

namespace {
constexpr double pi = std::numbers::pi;

Vec2 rotate(const Vec2& x, double angle) {
  return Vec2(std::cos(angle) * x.x() - std::sin(angle) * x.y(), std::sin(angle) * x.x() + std::cos(angle) * x.y());
}

int error_point(const std::vector<std::vector<Vec2>>& polylines, const Domain& domain, int* crack = nullptr) {
  try {
    place_cracks(polylines, domain);
  } catch (const CrackError& e) {
    if (crack) *crack = e.crack;
    return e.point;
  }
  FAIL("no CrackError");
  return -2;
}
}  // namespace

TEST_CASE("crack: level sets and tip coordinates of a straight crack", "[geometry][crack]") {
  const Crack crack({{-1.0, 0.0}, {0.0, 0.0}}, {false, true});
  CHECK(crack.length() == 1.0);
  CHECK(crack.tip_ends() == std::vector<CrackEnd>{CrackEnd::end});
  const CrackTip tip = crack.frame(CrackEnd::end);
  CHECK(tip.point == Vec2(0.0, 0.0));
  CHECK(tip.direction == Vec2(1.0, 0.0));
  // φ is the signed distance, the half-plane side everywhere (also beyond both ends).
  for (const Vec2& x : {Vec2(-0.5, 0.3), Vec2(-0.5, -0.3), Vec2(0.4, 0.3), Vec2(0.4, -0.3), Vec2(-1.5, 0.2)}) {
    const double distance = x.x() > 0.0 ? x.norm() : (x.x() < -1.0 ? (x - Vec2(-1, 0)).norm() : std::abs(x.y()));
    CHECK(crack.signed_distance(x) == Approx(std::copysign(distance, x.y())).margin(1e-15));
    CHECK(crack.side(x) == (x.y() > 0 ? 1 : -1));
    const TipPolar p = tip.polar(x);
    CHECK(p.r == Approx(x.norm()).epsilon(1e-15));
    CHECK(p.theta == Approx(std::atan2(x.y(), x.x())).epsilon(1e-15));
    CHECK(tip.tangential_distance(x) == Approx(x.x()).margin(1e-15));
  }
  // On the crack: φ = 0 is the + side, θ = +π on both faces' line (also for y = −0).
  CHECK(crack.side(Vec2(-0.5, 0.0)) == 1);
  CHECK(crack.side(Vec2(-0.5, -0.0)) == 1);
  CHECK(tip.polar(Vec2(-0.5, 0.0)).theta == pi);
  CHECK(tip.polar(Vec2(-0.5, -0.0)).theta == pi);
  CHECK(tip.polar(Vec2(0.0, 0.0)).r == 0.0);
  CHECK(tip.polar(Vec2(0.0, 0.0)).theta == 0.0);
  CHECK(tip.polar(Vec2(-0.5, -1e-300)).theta == Approx(-pi));
}

TEST_CASE("crack: a crack rotated by 30 degrees", "[geometry][crack]") {
  const double a = pi / 6;
  const Vec2 start(0.1, -0.2), e(std::cos(a), std::sin(a));
  const Crack crack({start, start + 0.8 * e});
  const CrackTip end = crack.frame(CrackEnd::end), begin = crack.frame(CrackEnd::start);
  CHECK((end.direction - e).norm() < 1e-15);
  CHECK((begin.direction + e).norm() < 1e-15);
  for (const Vec2& local : {Vec2(0.3, 0.2), Vec2(-0.4, -0.1), Vec2(-0.7, 0.05), Vec2(0.5, -0.6)}) {
    const Vec2 x = end.point + rotate(local, a);
    const TipPolar p = end.polar(x);
    CHECK(p.r == Approx(local.norm()).epsilon(1e-14));
    CHECK(p.theta == Approx(std::atan2(local.y(), local.x())).epsilon(1e-14));
    CHECK(end.tangential_distance(x) == Approx(local.x()).epsilon(1e-13));
    // The normal level set is the signed distance to the segment: |e2-coordinate| beside it.
    if (local.x() < 0.0 && local.x() > -0.8) CHECK(crack.signed_distance(x) == Approx(local.y()).epsilon(1e-13));
    // The start's frame points the other way: θ measured from −e.
    const TipPolar q = begin.polar(x);
    const Vec2 from_start = rotate(x - start, -a);
    CHECK(q.theta == Approx(std::atan2(-from_start.y(), -from_start.x())).epsilon(1e-14));
  }
}

TEST_CASE("crack: the side of a kinked crack follows its nearest feature", "[geometry][crack]") {
  // (−1, 0) → (0, 0) → (1, 1): a kink of 45° at the origin.
  const Crack crack({{-1.0, 0.0}, {0.0, 0.0}, {1.0, 1.0}});
  CHECK(crack.length() == Approx(1.0 + std::sqrt(2.0)));
  CHECK(crack.side(Vec2(-0.5, 0.1)) == 1);
  CHECK(crack.side(Vec2(-0.5, -0.1)) == -1);
  CHECK(crack.side(Vec2(0.5, 0.6)) == 1);     // left of the second segment
  CHECK(crack.side(Vec2(0.5, 0.4)) == -1);
  CHECK(crack.signed_distance(Vec2(0.5, 0.4)) == Approx(-0.1 / std::sqrt(2.0)));
  // Nearest the kink from the convex side (below right): the pseudo-normal says below.
  CHECK(crack.side(Vec2(0.1, -0.3)) == -1);
  CHECK(crack.signed_distance(Vec2(0.1, -0.3)) == Approx(-std::hypot(0.1, 0.3)));
  // Behind the second segment's tip: the line of the last segment.
  CHECK(crack.side(Vec2(2.0, 2.2)) == 1);
  CHECK(crack.side(Vec2(2.0, 1.8)) == -1);
  const CrackTip tip = crack.frame(CrackEnd::end);
  CHECK((tip.direction - Vec2(1, 1).normalized()).norm() < 1e-15);
  // The tip frame is that of the last segment: θ = ±π along its backward line.
  CHECK(tip.polar(Vec2(0.5, 0.5)).theta == Approx(pi));
  CHECK(tip.polar(Vec2(0.5, 0.6)).theta == Approx(std::atan2(0.1, -0.9)).epsilon(1e-14));
  CHECK(tip.polar(Vec2(0.5, 0.4)).theta == Approx(std::atan2(-0.1, -1.1)).epsilon(1e-14));
  CHECK(tip.polar(Vec2(1.0, 1.2)).theta == Approx(pi / 4));
}

TEST_CASE("crack: θ of a kinked crack is cut along the crack, not along the backward ray", "[geometry][crack]") {
  // Tip (1, 1), last segment from the kink (0, 0); beyond the kink the crack runs to (−1, 0),
  // on the + side of the backward ray y = x.
  const Crack crack({{-1.0, 0.0}, {0.0, 0.0}, {1.0, 1.0}}, {false, true});
  const CrackTip tip = crack.frame(CrackEnd::end);
  REQUIRE(tip.beyond.size() == 2);
  // Across the backward ray beyond the kink (between ray and crack): continuous, θ < −π above it.
  const double above = tip.polar(Vec2(-0.5, -0.45)).theta, below = tip.polar(Vec2(-0.5, -0.55)).theta;
  CHECK(above < -pi);
  CHECK(std::abs(above - below) < 0.1);
  CHECK(tip.polar(Vec2(-0.5, -0.5)).theta == Approx(-pi));
  // Across the crack beyond the kink: the jump 2π.
  const double over = tip.polar(Vec2(-0.5, 0.01)).theta, under = tip.polar(Vec2(-0.5, -0.01)).theta;
  CHECK(over - under == Approx(2 * pi).epsilon(0.01));
  // Between tip and kink nothing changes; a straight crack never shifts θ.
  CHECK(tip.polar(Vec2(0.5, 0.4)).theta == Approx(std::atan2(-0.1, -1.1)).epsilon(1e-14));
  const CrackTip straight = Crack({{-1.0, 0.0}, {1.0, 1.0}}).frame(CrackEnd::end);
  CHECK(straight.beyond.empty());
  // Continuity on a circle around the tip: consecutive samples differ little except across the crack.
  int jumps = 0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    const auto point = [&](int j) -> Vec2 {
      const double a = 2 * pi * j / n;
      return Vec2(1.0, 1.0) + 1.8 * Vec2(std::cos(a), std::sin(a));
    };
    if (std::abs(tip.polar(point(k)).theta - tip.polar(point(k + 1)).theta) > 0.1) ++jumps;
  }
  CHECK(jumps == 1);  // the circle of radius 1.8 crosses the crack once (on its first segment)
}

TEST_CASE("crack: segment intersection at touching configurations", "[geometry][crack]") {
  CHECK(segments_intersect({0, 0}, {1, 0}, {0.5, 0}, {0.5, 1}));   // T: an end on the other
  CHECK(segments_intersect({0, 0}, {1, 0}, {1, 0}, {2, 1}));       // end to end
  CHECK(segments_intersect({0, 0}, {1, 0}, {0.5, 0}, {2, 0}));     // collinear overlap
  CHECK_FALSE(segments_intersect({0, 0}, {1, 0}, {1.5, 0}, {2, 0}));  // collinear apart
  CHECK_FALSE(segments_intersect({0, 0}, {1, 0}, {0.5, 0.25}, {0.5, 1}));
  CHECK(segments_intersect({0, 0}, {1, 1}, {0, 1}, {1, 0}));        // crossing
  CHECK_FALSE(segments_intersect({0, 0}, {1, 1}, {1, 0}, {2, 0.5}));
}

TEST_CASE("crack: pieces inside circles, boxes and polygons", "[geometry][crack]") {
  const Crack edge({{-1.0, 0.0}, {0.0, 0.0}}, {false, true});
  SECTION("circle") {
    // Cut through: a piece from rim to rim.
    auto p = edge.pieces_in_circle({-0.5, 0.1}, 0.2);
    REQUIRE(p.size() == 1);
    CHECK(p[0].from == Approx(0.5 - std::sqrt(0.03)));
    CHECK(p[0].to == Approx(0.5 + std::sqrt(0.03)));
    CHECK(edge.splits(p));
    // Tangent: no piece.
    CHECK(edge.pieces_in_circle({-0.5, 0.2}, 0.2).empty());
    // Holding the tip: a piece ending at the tip does not split.
    p = edge.pieces_in_circle({0.05, 0.0}, 0.2);
    REQUIRE(p.size() == 1);
    CHECK(p[0].to_crack_end);
    CHECK_FALSE(edge.splits(p));
    // The tip exactly on the rim: the crack crosses the disc from rim to rim.
    CHECK(edge.splits(edge.pieces_in_circle({-0.2, 0.0}, 0.2)));
    CHECK(edge.pieces_in_circle({0.2, 0.0}, 0.2).empty());  // touches the crack at its tip only
    // The start on ∂Ω is not a tip: a disc around it is split (the edge crack from the boundary).
    p = edge.pieces_in_circle({-1.0, 0.05}, 0.2);
    REQUIRE(p.size() == 1);
    CHECK(p[0].from_crack_end);
    CHECK(edge.splits(p));
    // An interior crack with two tips inside a disc: no split.
    const Crack inner({{-0.1, 0.0}, {0.1, 0.0}});
    CHECK_FALSE(inner.splits(inner.pieces_in_circle({0.0, 0.0}, 0.5)));
  }
  SECTION("box") {
    CHECK(edge.splits(edge.pieces_in_box(Box{{-0.6, -0.1}, {-0.4, 0.1}})));
    // The crack along the box's edge: not inside.
    CHECK(edge.pieces_in_box(Box{{-0.6, 0.0}, {-0.4, 0.2}}).empty());
    CHECK(edge.pieces_in_box(Box{{-0.6, -0.2}, {-0.4, 0.0}}).empty());
    // Through a corner only: not inside.
    const Crack diagonal({{-1.0, -1.0}, {1.0, 1.0}});
    CHECK(diagonal.pieces_in_box(Box{{0.5, -0.5}, {1.0, 0.5}}).empty());
    // The tip on the box's edge splits it; the tip inside does not.
    CHECK(edge.splits(edge.pieces_in_box(Box{{-0.2, -0.1}, {0.0, 0.1}})));
    CHECK_FALSE(edge.splits(edge.pieces_in_box(Box{{-0.2, -0.1}, {0.1, 0.1}})));
  }
  SECTION("polygon, kinks and non-convex regions") {
    // A kinked crack through a square: one piece across the kink, from rim to rim.
    const Crack kinked({{-1.0, 0.0}, {0.0, 0.0}, {1.0, 1.0}});
    const std::vector<Vec2> square{{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
    auto p = kinked.pieces_in_polygon(square);
    REQUIRE(p.size() == 1);
    CHECK(p[0].from == Approx(0.5));
    CHECK(p[0].to == Approx(1.0 + 0.5 * std::sqrt(2.0)));
    CHECK(kinked.splits(p));
    // The same square as a box gives the same piece.
    const auto b = kinked.pieces_in_box(Box{{-0.5, -0.5}, {0.5, 0.5}});
    REQUIRE(b.size() == 1);
    CHECK(b[0].from == Approx(p[0].from));
    CHECK(b[0].to == Approx(p[0].to));
    // Clockwise input works alike.
    const std::vector<Vec2> clockwise(square.rbegin(), square.rend());
    CHECK(kinked.splits(kinked.pieces_in_polygon(clockwise)));
    // A U-shaped (non-convex) polygon: a straight crack crossing both arms gives two pieces.
    const std::vector<Vec2> u{{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
    const Crack across({{-1.0, 1.5}, {4.0, 1.5}});
    p = across.pieces_in_polygon(u);
    REQUIRE(p.size() == 2);
    CHECK(p[0].from == Approx(1.0));
    CHECK(p[0].to == Approx(2.0));
    CHECK(p[1].from == Approx(3.0));
    CHECK(p[1].to == Approx(4.0));
    // Along the notch's bottom edge y = 1 (boundary between x = 1 and 2, inside elsewhere).
    const Crack along({{-1.0, 1.0}, {4.0, 1.0}});
    p = along.pieces_in_polygon(u);
    REQUIRE(p.size() == 2);
    CHECK(p[0].to == Approx(2.0));
    CHECK(p[1].from == Approx(3.0));
    // A crack along an edge of the P1 hexagon of node (0, 0) with h = 0.2: not inside.
    const std::vector<Vec2> hexagon{{0.2, 0}, {0.2, 0.2}, {0, 0.2}, {-0.2, 0}, {-0.2, -0.2}, {0, -0.2}};
    const Crack edge_of_hexagon({{-1.0, 0.2}, {0.1, 0.2}});
    CHECK(edge_of_hexagon.pieces_in_polygon(hexagon).empty());
    // Through the node: split; ending at the node (the tip): not split.
    const Crack through({{-1.0, 0.0}, {1.0, 0.0}}, {false, false});
    CHECK(through.splits(through.pieces_in_polygon(hexagon)));
    p = edge.pieces_in_polygon(hexagon);
    REQUIRE(p.size() == 1);
    CHECK(p[0].from == Approx(0.8));
    CHECK(p[0].to == Approx(1.0));
    CHECK(p[0].to_crack_end);
    CHECK_FALSE(edge.splits(p));
    // The hexagon of node (−0.2, 0): the tip is its vertex, the crack crosses it from rim to rim;
    // that of node (0.2, 0) only touches the tip.
    std::vector<Vec2> behind = hexagon, ahead = hexagon;
    for (Vec2& v : behind) v.x() -= 0.2;
    for (Vec2& v : ahead) v.x() += 0.2;
    CHECK(edge.splits(edge.pieces_in_polygon(behind)));
    CHECK(edge.pieces_in_polygon(ahead).empty());
  }
}

TEST_CASE("crack: validation of the polyline", "[geometry][crack]") {
  const auto point_of = [](std::vector<Vec2> points) {
    try {
      Crack c(std::move(points));
    } catch (const CrackError& e) {
      return e.point;
    }
    return -2;
  };
  CHECK(point_of({{0, 0}}) == -1);
  CHECK(point_of({{0, 0}, {1, 0}, {1, 0}}) == 2);                      // zero-length segment
  CHECK(point_of({{0, 0}, {1, 0}, {0.5, 0}}) == 1);                    // folds back
  CHECK(point_of({{0, 0}, {1, 0}, {1, 1}, {0.5, -1}}) == -1);          // crosses itself
  CHECK(point_of({{0, 0}, {1, 0}, {1, 1}, {0, 0}}) == -1);             // closed loop
  CHECK(point_of({{0, 0}, {1, 0}, {1, 1}, {0.5, 0}}) == -1);           // touches itself
  CHECK(point_of({{0, 0}, {1, 0}, {1, 1}}) == -2);                     // a proper kink
}

TEST_CASE("crack: placement in a domain", "[geometry][crack]") {
  const Domain square = Domain::rectangle(Box{{-1, -1}, {1, 1}});
  // Edge crack: the start on ∂Ω is not a tip.
  auto cracks = place_cracks({{{-1, 0}, {0, 0}}}, square);
  REQUIRE(cracks.size() == 1);
  CHECK_FALSE(cracks[0].is_tip(CrackEnd::start));
  CHECK(cracks[0].is_tip(CrackEnd::end));
  // Interior crack: two tips; a crack through Ω: none.
  CHECK(place_cracks({{{-0.5, 0}, {0.5, 0}}}, square)[0].tip_ends().size() == 2);
  CHECK(place_cracks({{{-1, 0}, {1, 0}}}, square)[0].tip_ends().empty());
  // Several cracks.
  CHECK(place_cracks({{{-1, 0.5}, {0, 0.5}}, {{0.2, -0.5}, {0.8, -0.5}, {0.8, -0.2}}}, square).size() == 2);
  // An end outside Ω.
  CHECK(error_point({{{-1.5, 0}, {0, 0}}}, square) == 0);
  // An inner point on ∂Ω.
  CHECK(error_point({{{0, 0}, {1, 0}, {0.5, 0.5}}}, square) == 1);
  // A segment crossing ∂Ω between two points of a non-convex domain.
  const Domain l = Domain::polygon({{-1, -1}, {0, -1}, {0, 0}, {1, 0}, {1, 1}, {-1, 1}});
  CHECK(error_point({{{-0.5, -0.5}, {0.5, 0.5}}}, l) == -1);
  // Along a boundary edge.
  CHECK(error_point({{{-1, -0.5}, {-1, 0.5}}}, square) == -1);
  // Crossing and touching cracks (junctions).
  int crack = -1;
  CHECK(error_point({{{-0.5, 0}, {0.5, 0}}, {{0, -0.5}, {0, 0.5}}}, square, &crack) == -1);
  CHECK(crack == 1);
  CHECK(error_point({{{-0.5, 0}, {0.5, 0}}, {{0, 0}, {0, 0.5}}}, square, &crack) == -1);
  // An edge crack ending at a corner of Ω: fine.
  CHECK(place_cracks({{{-1, -1}, {0, 0}}}, square)[0].tip_ends() == std::vector<CrackEnd>{CrackEnd::end});
}
