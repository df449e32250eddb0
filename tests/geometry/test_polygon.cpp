// Ring areas about a local origin, point–segment projection and ring cleaning.
#include <catch2/catch.hpp>

#include <cmath>

#include "geometry/polygon.hpp"

using namespace pum;

namespace {

std::vector<Vec2> shifted(std::vector<Vec2> ring, const Vec2& offset, double scale = 1.0) {
  for (Vec2& v : ring) v = scale * v + offset;
  return ring;
}

}  // namespace

TEST_CASE("signed ring area: orientation, local origin, far-off rings keep their digits", "[geometry][polygon]") {
  const std::vector<Vec2> l_shape = {{-1, -1}, {0, -1}, {0, 0}, {1, 0}, {1, 1}, {-1, 1}};
  CHECK(signed_area(l_shape) == 3.0);
  std::vector<Vec2> reversed(l_shape.rbegin(), l_shape.rend());
  CHECK(signed_area(reversed) == -3.0);
  // Any origin gives the same area (exactly here: small integers).
  CHECK(signed_area(l_shape, Vec2(0.0, 0.0)) == 3.0);
  CHECK(signed_area(l_shape, Vec2(5.0, -7.0)) == 3.0);
  CHECK(signed_area(std::vector<Vec2>{{0, 0}, {1, 1}}) == 0.0);
  CHECK(signed_area(std::vector<Vec2>{}) == 0.0);

  // A ring of size 2^-20 ≈ 1e-6 at 1e8 from the origin, its vertices exact doubles: about a
  // vertex the area is exact, about (0, 0) the terms are ~1e16 and the area 3·2^-40 drowns.
  // Scaled by 2^-20 and 2^20 (≈ 1e-6, 1e6) as well, which keeps every vertex exact.
  for (const double scale : {std::ldexp(1.0, -20), 1.0, std::ldexp(1.0, 20)}) {
    const Vec2 far(1e8 * scale, -3e7 * scale);
    const auto ring = shifted(l_shape, far, std::ldexp(1.0, -20) * scale);
    const double want = 3.0 * std::ldexp(1.0, -40) * scale * scale;
    INFO("scale " << scale);
    CHECK(signed_area(ring) == want);
    CHECK(signed_area(ring, ring[2]) == want);
    CHECK(std::abs(signed_area(ring, Vec2(0.0, 0.0)) - want) > 1e-3 * want);  // why the local origin
  }
}

TEST_CASE("point-segment projection", "[geometry][polygon]") {
  const Vec2 a(1.0, 1.0), b(3.0, 1.0);
  SegmentProjection p = project_to_segment(Vec2(2.5, 4.0), a, b);
  CHECK(p.t == 0.75);
  CHECK(p.point == Vec2(2.5, 1.0));
  CHECK(p.distance == 3.0);
  // Beyond the ends: clamped to the end point.
  p = project_to_segment(Vec2(-2.0, 5.0), a, b);
  CHECK(p.t == 0.0);
  CHECK(p.point == a);
  CHECK(p.distance == 5.0);
  p = project_to_segment(Vec2(6.0, -3.0), a, b);
  CHECK(p.t == 1.0);
  CHECK(p.point == b);
  CHECK(p.distance == 5.0);
  // On the segment: distance 0. A degenerate segment: its point.
  CHECK(project_to_segment(Vec2(1.5, 1.0), a, b).distance == 0.0);
  p = project_to_segment(Vec2(4.0, 5.0), a, a);
  CHECK(p.t == 0.0);
  CHECK(p.distance == 5.0);
  // Oblique and scaled: the residual is orthogonal to the segment.
  for (const double scale : {1e-6, 1.0, 1e6}) {
    const Vec2 c = scale * Vec2(0.3, -0.2), d = scale * Vec2(1.7, 0.9), x = scale * Vec2(0.4, 1.1);
    p = project_to_segment(x, c, d);
    CHECK(std::abs((x - p.point).dot(d - c)) <= 1e-14 * scale * scale);
    CHECK((p.point - (c + p.t * (d - c))).norm() <= 1e-15 * scale);
  }
}

TEST_CASE("ring cleaning: repeats, closing vertex, collinear vertices, orientation", "[geometry][polygon]") {
  const std::vector<Vec2> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  // Exact repeats and the closing duplicate.
  CHECK(clean_ring({{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 1}, {0, 0}}) == square);
  // Collinear vertices are kept unless asked for (domain edges are named by index).
  const std::vector<Vec2> with_midpoints = {{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0.5, 1}, {0, 1}, {0, 0.5}};
  CHECK(clean_ring(with_midpoints).size() == 7);
  RingCleaning collinear;
  collinear.drop_collinear = true;
  CHECK(clean_ring(with_midpoints, collinear) == square);
  // Within a relative tolerance, at any scale and distance from the origin.
  RingCleaning loose;
  loose.tolerance = 1e-10;
  loose.drop_collinear = true;
  for (const double scale : {1e-6, 1.0, 1e6}) {
    const Vec2 offset(1e3 * scale, 2e3 * scale);
    const auto noisy = shifted({{0, 0}, {1, 1e-13}, {1 + 1e-13, 0}, {1, 1}, {0.5, 1 - 1e-12}, {0, 1}, {1e-14, 0}}, offset, scale);
    const auto clean = clean_ring(noisy, loose);
    INFO("scale " << scale);
    CHECK(clean.size() == 4);
    CHECK(std::abs(std::abs(signed_area(clean)) - scale * scale) <= 1e-9 * scale * scale);
  }
  // Orientation.
  RingCleaning ccw;
  ccw.orientation = RingOrientation::counter_clockwise;
  const std::vector<Vec2> clockwise(square.rbegin(), square.rend());
  CHECK(signed_area(clean_ring(clockwise, ccw)) > 0.0);
  CHECK(clean_ring(square, ccw) == square);
  RingCleaning cw;
  cw.orientation = RingOrientation::clockwise;
  CHECK(clean_ring(square, cw) == clockwise);
  // Too few vertices left: returned as they are, the caller decides.
  CHECK(clean_ring({{0, 0}, {0, 0}, {1, 1}}).size() == 2);
  CHECK(clean_ring({{0, 0}, {1, 0}, {2, 0}}, collinear).size() < 3);
}
