#pragma once
// ParaView output: the discrete solution sampled on a structured evaluation grid over the
// domain, as a VTK XML unstructured grid (.vtu) of quadrilaterals.
#include <string>

#include "geometry/domain.hpp"
#include "post/analytic_field.hpp"
#include "space/approximation_space.hpp"

namespace pum {

/// Samples u_h, ∇u_h, the exact u, ∇u and the error u − u_h at resolution_x × resolution_y grid
/// points of the domain's bounding box; grid points outside the domain are dropped, with the
/// quads that touch them. Points where the space cannot be evaluated get NaN-free zeros and a
/// flag field "valid" = 0. Returns the VTU document as text (the caller writes it atomically).
std::string solution_vtu(const ApproximationSpace& space, const Eigen::VectorXd& coefficients,
                         const Domain& domain, const AnalyticFieldParams* exact, Index resolution_x,
                         Index resolution_y);

}  // namespace pum
