#pragma once
// solution.vtu: the solution sampled on a regular grid over the domain (ParaView).
#include <span>
#include <string>

#include "geometry/crack.hpp"
#include "geometry/domain.hpp"
#include "post/plane_elasticity.hpp"
#include "post/analytic_field.hpp"
#include "space/approximation_space.hpp"

namespace pum {

/// The discrete solution (and the exact one, if given) on resolution_x × resolution_y grid points
/// of the bounding box that lie in the domain, as quads. `coefficients`: dofs × parts;
/// `suffixes`: one per part, appended to the field names (one part: {""} gives u_h, grad_u_h,
/// u_exact, grad_u_exact, error; two: e.g. {"_0", "_1"} or {"_re", "_im"}); `exact`: one field per
/// part or empty. A point where the space cannot be evaluated gets 0 and valid = 0. Sampled on
/// thread_count() threads in chunks of grid rows (the same file for any thread count).
/// InputError("output.resolution") below 2 × 2. `material` (plane elasticity, two parts u_x, u_y):
/// also the vector "displacement" and, from u_h, "sigma_xx", "sigma_yy", "sigma_xy" and
/// "von_mises" (σzz by the plane model).
/// `cracks`: a grid quad that a crack meets is replaced by its two halves on either side of the
/// line of the crack segment nearest its centre (VTK polygons), each with points of its own, so
/// that the points on the crack appear twice, once per face, with the values of that face (the
/// jump shows instead of being smeared over the quad). A quad holding a kink or a second crack is
/// cut by one segment only.
std::string solution_vtu(const ApproximationSpace& space, const Eigen::MatrixXd& coefficients,
                         std::span<const std::string> suffixes, const Domain& domain,
                         std::span<const AnalyticFieldParams> exact, Index resolution_x, Index resolution_y,
                         const ElasticMaterial* material = nullptr, std::span<const Crack> cracks = {});

}  // namespace pum
