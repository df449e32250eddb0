#pragma once
// Convergence rates fitted over a refinement sequence: the one place studies get their rates.
#include <vector>

namespace pum {

/// Least-squares line log(error) = intercept + slope · log(dofs).
struct RateFit {
  double slope = 0.0;      ///< d log(error) / d log(dofs); negative when converging
  double rate_h = 0.0;     ///< −dimension · slope: the rate in h, since h ~ DOF^(−1/dimension)
  double intercept = 0.0;  ///< log(error) at dofs = 1 (natural logarithm)
  double r_squared = 1.0;  ///< coefficient of determination of the fit (1 for exact power laws)
};

/// Fits error ~ C · dofs^slope. dofs, errors: equal length ≥ 2, all positive and finite, at
/// least two distinct dofs. dimension: of the domain (2 for pum), relates DOFs to h.
/// Throws InputError("dofs" | "errors" | "dimension", ...) otherwise.
RateFit fit_dof_rate(const std::vector<double>& dofs, const std::vector<double>& errors,
                     int dimension = 2);

/// Fitted rate p in error ~ C · h^p (the least-squares slope of log(error) against log(h)).
/// h, errors: equal length ≥ 2, positive and finite, at least two distinct h.
/// Throws InputError("h" | "errors", ...) otherwise.
double fit_rate(const std::vector<double>& h, const std::vector<double>& errors);

/// Fitted b in error ~ C · exp(−b √dofs): the exponential convergence of p-enrichment in 2D
/// (Babuška & Guo: exp(−b N^{1/3}) for singular solutions, exp(−b N^{1/2}) for analytic ones),
/// a straight line on a semilog plot against √DOFs. b = −the least-squares slope of log(error)
/// against √dofs. Same requirements and errors as fit_dof_rate.
double fit_exponential_rate(const std::vector<double>& dofs, const std::vector<double>& errors);

}  // namespace pum
