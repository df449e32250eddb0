#include "core/errors.hpp"

#include <cmath>
#include <sstream>

namespace pum {

namespace {
std::string describe(const std::string& message, const Vec2& point, Index neighbours, int order,
                     double rcond, double residual) {
  std::ostringstream s;
  s.precision(17);
  s << message << " at x = (" << point.x() << ", " << point.y() << "): " << neighbours
    << " neighbours, order " << order;
  // NaN marks a quantity the failing step never computed (the moment matrix was not factorised,
  // or the residual not evaluated): say nothing rather than print "nan".
  if (!std::isnan(rcond)) s << ", rcond(M) = " << rcond;
  if (!std::isnan(residual)) s << ", consistency residual = " << residual;
  return s.str();
}
}  // namespace

PartitionOfUnityError::PartitionOfUnityError(const std::string& message, Vec2 point_,
                                             Index neighbours_, int order_, double rcond_,
                                             double consistency_residual_)
    : NumericalError(describe(message, point_, neighbours_, order_, rcond_, consistency_residual_)),
      point(point_),
      neighbours(neighbours_),
      order(order_),
      rcond(rcond_),
      consistency_residual(consistency_residual_) {}

}  // namespace pum
