#pragma once
// Boost.Geometry view of a Domain, for the modules that clip against it (quadrature, cracks).
// Kept out of domain.hpp so that only the files that clip pay for the Boost headers.
// Boost 1.74's rescale policy (used by bg::intersection) trips GCC 12's -Wmaybe-uninitialized
// on a variable that is always set before use; silence it for the Boost headers only.
// Boost.Math (pulled in by Boost.Geometry) includes a deprecated Boost header and says so.
#ifndef BOOST_ALLOW_DEPRECATED_HEADERS
#define BOOST_ALLOW_DEPRECATED_HEADERS
#endif
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#pragma GCC diagnostic pop

#include "geometry/domain.hpp"

namespace pum {

namespace bg = boost::geometry;

using BgPoint = bg::model::d2::point_xy<double>;
/// Outer ring counter-clockwise, holes clockwise, closed (last point repeats the first):
/// the domain lies to the left of every ring, as in Domain::segments().
using BgPolygon = bg::model::polygon<BgPoint, /*ClockWise=*/false, /*Closed=*/true>;
using BgMultiPolygon = bg::model::multi_polygon<BgPolygon>;
using BgBox = bg::model::box<BgPoint>;

struct DomainGeometry {
  BgPolygon polygon;  ///< corrected with bg::correct and checked with bg::is_valid
};

inline BgPoint to_bg(const Vec2& p) { return BgPoint(p.x(), p.y()); }
inline Vec2 to_vec(const BgPoint& p) { return Vec2(p.x(), p.y()); }
inline BgBox to_bg(const Box& b) { return BgBox(to_bg(b.lo), to_bg(b.hi)); }

/// out = a ∩ b. Boost 1.74's bg::intersection rescales its input to an integer grid
/// (BOOST_GEOMETRY_USE_RESCALING, to be dropped in later Boost versions), which moves the
/// intersection points by ~1e-8 relative and so spoils exact integration over clipped cells.
/// This calls the same dispatch without rescaling: intersection points exact to rounding.
inline void intersect(const BgPolygon& a, const BgPolygon& b, BgMultiPolygon& out) {
  out.clear();
  bg::strategy::relate::services::default_strategy<BgPolygon, BgPolygon>::type strategy;
  bg::detail::no_rescale_policy no_rescaling;
  bg::dispatch::intersection<BgPolygon, BgPolygon>::apply(a, b, no_rescaling, out, strategy);
}

}  // namespace pum
