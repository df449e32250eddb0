#pragma once

namespace pum {

/// Element type of a structured finite-element mesh whose hat functions form the PU (§4.1).
enum class FeElement { p1_triangle, q1_quadrilateral };

}  // namespace pum
