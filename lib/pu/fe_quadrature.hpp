#pragma once
// Integration on the mesh of an FE-hat PU: one cell per element, so that every kink of the hats
// lies on a cell edge and the rule integrates the products of enriched functions exactly.
#include <vector>

#include "pu/fe_hats.hpp"
#include "quadrature/quadrature_point.hpp"

namespace pum {

/// One cell per element of `fe`: triangle_quadrature for P1, quadrilateral_quadrature for Q1,
/// exact for polynomials of degree `degree` (1..30, InputError "integration.degree") in x, y.
std::vector<QuadratureCell> element_quadrature(const FiniteElementHats& fe, int degree);

}  // namespace pum
