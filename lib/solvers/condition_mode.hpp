#pragma once

namespace pum {

/// Which estimate of the scaled condition number a run computes (solvers/condition_estimate.hpp):
/// automatic = dense eigenvalues for small systems, Lanczos for large ones; none skips it.
enum class ConditionMode { automatic, dense, lanczos, none };

}  // namespace pum
