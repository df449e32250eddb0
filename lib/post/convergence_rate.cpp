#include "post/convergence_rate.hpp"

#include <cmath>
#include <string>

#include "core/errors.hpp"

namespace pum {

namespace {

struct LineFit {
  double slope, intercept, r_squared;
};

// Ordinary least squares of log(y) on log(x) (on x itself with log_x false), with centred sums
// for accuracy.
LineFit fit_log_log(const std::vector<double>& x, const std::vector<double>& y,
                    const std::string& x_name, const std::string& y_name, bool log_x = true) {
  if (x.size() != y.size()) {
    throw InputError(y_name, "expected as many values as " + x_name + " (" + std::to_string(x.size()) +
                                 "), got " + std::to_string(y.size()));
  }
  if (x.size() < 2) {
    throw InputError(x_name, "a rate needs at least 2 refinements, got " + std::to_string(x.size()));
  }
  const std::size_t n = x.size();
  std::vector<double> lx(n), ly(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(x[i] > 0.0) || !std::isfinite(x[i])) {
      throw InputError(x_name + "[" + std::to_string(i) + "]", "expected a positive finite value, got " + std::to_string(x[i]));
    }
    if (!(y[i] > 0.0) || !std::isfinite(y[i])) {
      throw InputError(y_name + "[" + std::to_string(i) + "]", "expected a positive finite value, got " + std::to_string(y[i]));
    }
    lx[i] = log_x ? std::log(x[i]) : x[i];
    ly[i] = std::log(y[i]);
  }
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += lx[i];
    my += ly[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (lx[i] - mx) * (lx[i] - mx);
    sxy += (lx[i] - mx) * (ly[i] - my);
    syy += (ly[i] - my) * (ly[i] - my);
  }
  if (!(sxx > 0.0)) throw InputError(x_name, "all values are equal: no rate can be fitted");
  LineFit fit;
  fit.slope = sxy / sxx;
  fit.intercept = my - fit.slope * mx;
  // R² = 1 − SS_res/SS_tot with SS_res = syy − slope·sxy; constant errors fit perfectly.
  const double residual = std::max(0.0, syy - fit.slope * sxy);
  fit.r_squared = syy > 0.0 ? 1.0 - residual / syy : 1.0;
  return fit;
}

}  // namespace

RateFit fit_dof_rate(const std::vector<double>& dofs, const std::vector<double>& errors, int dimension) {
  if (dimension < 1 || dimension > 3) {
    throw InputError("dimension", "expected 1, 2 or 3, got " + std::to_string(dimension));
  }
  const LineFit line = fit_log_log(dofs, errors, "dofs", "errors");
  RateFit fit;
  fit.slope = line.slope;
  fit.rate_h = -dimension * line.slope;
  fit.intercept = line.intercept;
  fit.r_squared = line.r_squared;
  return fit;
}

double fit_rate(const std::vector<double>& h, const std::vector<double>& errors) {
  return fit_log_log(h, errors, "h", "errors").slope;
}

double fit_exponential_rate(const std::vector<double>& dofs, const std::vector<double>& errors) {
  std::vector<double> root(dofs.size());
  for (std::size_t i = 0; i < dofs.size(); ++i) root[i] = dofs[i] > 0.0 ? std::sqrt(dofs[i]) : dofs[i];
  return -fit_log_log(root, errors, "dofs", "errors", /*log_x=*/false).slope;
}

}  // namespace pum
