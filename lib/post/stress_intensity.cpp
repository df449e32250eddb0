#include "post/stress_intensity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "core/errors.hpp"
#include "core/parallel.hpp"
#include "geometry/polygon.hpp"
#include "quadrature/gauss_legendre.hpp"

namespace pum {
namespace {

void validate(const InteractionIntegralOptions& o) {
  if (o.radii.empty()) throw InputError("radii", "expected at least one ring radius");
  for (const double r : o.radii)
    if (!(r > 0.0) || !std::isfinite(r))
      throw InputError("radii", "expected finite radii > 0, got " + std::to_string(r));
  if (!(o.inner_fraction > 0.0 && o.inner_fraction < 1.0))
    throw InputError("inner_fraction", "expected a number in (0, 1), got " + std::to_string(o.inner_fraction));
  if (!(o.shear_modulus > 0.0) || !std::isfinite(o.shear_modulus))
    throw InputError("shear_modulus", "expected a finite number > 0, got " + std::to_string(o.shear_modulus));
  if (o.radial_points < 1 || o.radial_points > 64)
    throw InputError("radial_points", "expected an integer 1..64, got " + std::to_string(o.radial_points));
  if (o.angular_points < 2 || o.angular_points > 4096)
    throw InputError("angular_points", "expected an integer 2..4096, got " + std::to_string(o.angular_points));
}

/// One point of a ring rule in the tip frame: position, weight r·dr·dθ, and ∇q (global).
struct RingPoint {
  Vec2 x;
  double weight;
  Vec2 grad_q;
};

/// q(r) = 1 − s²(3 − 2s), s = (r − r_in)/(r_out − r_in): C¹, 1 at r_in, 0 at r_out.
std::vector<RingPoint> ring_rule(const CrackTipFrame& tip, double r_in, double r_out, int nr, int nt) {
  const GaussRule1D radial = gauss_legendre(nr);
  const GaussRule1D angular = gauss_legendre(nt);
  const Vec2 e1 = tip.direction;
  const Vec2 e2(-e1.y(), e1.x());
  const double half_width = 0.5 * (r_out - r_in);
  std::vector<RingPoint> points;
  points.reserve(static_cast<std::size_t>(nr) * static_cast<std::size_t>(nt));
  for (Index a = 0; a < radial.size(); ++a) {
    const double s = 0.5 * (radial.nodes[static_cast<std::size_t>(a)] + 1.0);
    const double r = r_in + s * (r_out - r_in);
    const double dq_dr = -6.0 * s * (1.0 - s) / (r_out - r_in);
    for (Index b = 0; b < angular.size(); ++b) {
      const double theta = std::numbers::pi * angular.nodes[static_cast<std::size_t>(b)];
      const Vec2 radial_dir = std::cos(theta) * e1 + std::sin(theta) * e2;
      const double w = radial.weights[static_cast<std::size_t>(a)] * half_width *
                       angular.weights[static_cast<std::size_t>(b)] * std::numbers::pi * r;
      points.push_back({tip.point + r * radial_dir, w, dq_dr * radial_dir});
    }
  }
  return points;
}

/// I_w over one ring from the gradients of u at its points (global coordinates).
double ring_integral(const std::vector<RingPoint>& points, const std::vector<Vec2>& grad_u, const CrackTipFrame& tip) {
  double sum = 0.0, compensation = 0.0;  // Kahan: thousands of terms of both signs
  for (std::size_t p = 0; p < points.size(); ++p) {
    const Vec2& gu = grad_u[p];
    const Vec2 gw = mode_iii_auxiliary_gradient(points[p].x, tip);
    const Vec2& gq = points[p].grad_q;
    const double term = (gu.dot(gq) * gw.dot(tip.direction) + gw.dot(gq) * gu.dot(tip.direction) -
                         gu.dot(gw) * gq.dot(tip.direction)) *
                        points[p].weight;
    const double y = term - compensation;
    const double t = sum + y;
    compensation = (t - sum) - y;
    sum = t;
  }
  return sum;
}

/// The points of `cells` inside the ring, with the same q: the domain rule of the discretisation
/// (cut along the crack, element-wise for FE hats), so the kinks of u_h lie on cell edges.
std::vector<RingPoint> ring_points_of(const std::vector<QuadratureCell>& cells, const CrackTipFrame& tip, double r_in,
                                      double r_out) {
  std::vector<RingPoint> points;
  for (const QuadratureCell& cell : cells) {
    const Vec2 nearest = cell.bounds.lo.cwiseMax(tip.point.cwiseMin(cell.bounds.hi));
    if ((nearest - tip.point).norm() >= r_out) continue;
    for (const QuadraturePoint& q : cell.points) {
      const Vec2 d = q.x - tip.point;
      const double r = d.norm();
      if (!(r > r_in && r < r_out)) continue;
      const double s = (r - r_in) / (r_out - r_in);
      points.push_back({q.x, q.weight, (-6.0 * s * (1.0 - s) / (r_out - r_in)) * (d / r)});
    }
  }
  return points;
}

TipIntensity intensity_from(const std::function<void(const std::vector<RingPoint>&, std::vector<Vec2>&)>& gradients,
                            const CrackTipFrame& tip_in, const InteractionIntegralOptions& options,
                            const std::vector<QuadratureCell>* cells = nullptr) {
  validate(options);
  CrackTipFrame tip = tip_in;
  if (!tip.point.allFinite() || !(tip.direction.norm() > 0.0) || !tip.direction.allFinite())
    throw InputError("tip", "expected a finite tip point and a non-zero direction");
  tip.direction.normalize();
  TipIntensity out;
  out.tip = tip;
  std::vector<Vec2> grad_u;
  for (const double r_out : options.radii) {
    const double r_in = options.inner_fraction * r_out;
    const std::vector<RingPoint> points = cells ? ring_points_of(*cells, tip, r_in, r_out)
                                                : ring_rule(tip, r_in, r_out, options.radial_points, options.angular_points);
    grad_u.assign(points.size(), Vec2::Zero());
    gradients(points, grad_u);
    for (std::size_t p = 0; p < points.size(); ++p)
      if (!grad_u[p].allFinite()) {
        std::ostringstream s;
        s << "the gradient of the solution is not finite at (" << points[p].x.x() << ", " << points[p].x.y()
          << "), a point of the interaction-integral ring " << r_in << " < r < " << r_out << " about the tip ("
          << tip.point.x() << ", " << tip.point.y() << ")";
        throw NumericalError(s.str());
      }
    out.rings.push_back({r_in, r_out, options.shear_modulus * ring_integral(points, grad_u, tip)});
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, sum = 0.0;
  for (const RingIntensity& ring : out.rings) {
    lo = std::min(lo, ring.k);
    hi = std::max(hi, ring.k);
    sum += ring.k;
  }
  out.k = sum / static_cast<double>(out.rings.size());
  out.spread = out.k != 0.0 ? (hi - lo) / std::abs(out.k) : (hi - lo);
  return out;
}

}  // namespace

Vec2 mode_iii_auxiliary_gradient(const Vec2& x, const CrackTipFrame& tip) {
  const Vec2 e1 = tip.direction.normalized();
  const Vec2 e2(-e1.y(), e1.x());
  const Vec2 d = x - tip.point;
  const double x1 = d.dot(e1), x2 = d.dot(e2);
  const double r = std::hypot(x1, x2);
  if (!(r > 0.0)) return Vec2::Zero();
  const double theta = std::atan2(x2, x1);
  // σ_31 = −sin(θ/2)/√(2πr), σ_32 = cos(θ/2)/√(2πr) for K_III = 1, μ = 1.
  const double a = 1.0 / std::sqrt(2.0 * std::numbers::pi * r);
  const double g1 = -a * std::sin(0.5 * theta), g2 = a * std::cos(0.5 * theta);
  return g1 * e1 + g2 * e2;
}

TipIntensity mode_iii_intensity(const std::function<Vec2(const Vec2&)>& gradient, const CrackTipFrame& tip,
                                const InteractionIntegralOptions& options) {
  return intensity_from(
      [&](const std::vector<RingPoint>& points, std::vector<Vec2>& grad_u) {
        for (std::size_t p = 0; p < points.size(); ++p) grad_u[p] = gradient(points[p].x);
      },
      tip, options);
}

TipIntensity mode_iii_intensity(const ApproximationSpace& space, const Eigen::VectorXd& coefficients,
                                const CrackTipFrame& tip, const InteractionIntegralOptions& options,
                                const std::vector<QuadratureCell>* cells) {
  return intensity_from(
      [&](const std::vector<RingPoint>& points, std::vector<Vec2>& grad_u) {
        for_each_chunk(static_cast<Index>(points.size()), 256, [&](Index, ChunkRange range) {
          ShapeEvaluation s;
          for (Index p = range.begin; p < range.end; ++p) {
            space.evaluate(points[static_cast<std::size_t>(p)].x, Derivatives::gradients, s);
            grad_u[static_cast<std::size_t>(p)] = space.gradient(coefficients, s);
          }
        });
      },
      tip, options, cells);
}

double ring_clearance(const CrackTipFrame& tip, const Domain& domain, double straight_length,
                      const std::vector<std::vector<Vec2>>& others) {
  double d = straight_length;
  for (const BoundarySegment& seg : domain.segments()) d = std::min(d, project_to_segment(tip.point, seg.a, seg.b).distance);
  for (const std::vector<Vec2>& line : others)
    for (std::size_t k = 0; k + 1 < line.size(); ++k)
      d = std::min(d, project_to_segment(tip.point, line[k], line[k + 1]).distance);
  if (!(d > 0.0) || !std::isfinite(d))
    throw InputError("cracks", "a crack tip lies on the boundary or on another crack: no ring for its stress intensity");
  return d;
}

std::vector<double> default_ring_radii(double clearance) {
  return {0.3 * clearance, 0.45 * clearance, 0.6 * clearance, 0.75 * clearance};
}

}  // namespace pum
