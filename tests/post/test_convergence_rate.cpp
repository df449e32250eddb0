#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "core/errors.hpp"
#include "post/convergence_rate.hpp"

using namespace pum;

TEST_CASE("Rates of exact power laws are recovered to round-off", "[post]") {
  const std::vector<double> dofs = {81, 289, 1089, 4225, 16641};
  for (double rate : {1.0, 2.0, 3.5}) {
    std::vector<double> errors;
    for (double n : dofs) errors.push_back(0.7 * std::pow(n, -rate / 2.0));
    const RateFit fit = fit_dof_rate(dofs, errors);
    CHECK(std::abs(fit.slope + rate / 2.0) <= 1e-12);
    CHECK(std::abs(fit.rate_h - rate) <= 1e-12);
    CHECK(std::abs(fit.intercept - std::log(0.7)) <= 1e-12);
    CHECK(std::abs(fit.r_squared - 1.0) <= 1e-12);
    const RateFit three_d = fit_dof_rate(dofs, errors, 3);
    CHECK(std::abs(three_d.rate_h - 1.5 * rate) <= 1e-12);

    std::vector<double> h, errors_h;
    for (int k = 0; k < 5; ++k) {
      h.push_back(std::pow(0.5, k));
      errors_h.push_back(3.0 * std::pow(h.back(), rate));
    }
    CHECK(std::abs(fit_rate(h, errors_h) - rate) <= 1e-12);
  }
  // Two points: the line through them.
  CHECK(std::abs(fit_rate({0.1, 0.05}, {1e-2, 2.5e-3}) - 2.0) <= 1e-12);
}

TEST_CASE("Noisy rates stay close and R² drops below 1", "[post]") {
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> noise(-0.05, 0.05);  // ±5 % multiplicative noise
  std::vector<double> h, errors;
  for (int k = 0; k < 8; ++k) {
    h.push_back(std::pow(0.5, k));
    errors.push_back(std::pow(h.back(), 2.0) * (1.0 + noise(generator)));
  }
  const double rate = fit_rate(h, errors);
  // log-noise ≤ 0.05 over a log-range of 7 ln 2: the slope moves by less than 0.05.
  CHECK(std::abs(rate - 2.0) <= 0.05);
  CHECK(rate != 2.0);
  std::vector<double> dofs;
  for (double hk : h) dofs.push_back(1.0 / (hk * hk));
  const RateFit fit = fit_dof_rate(dofs, errors);
  CHECK(std::abs(fit.rate_h - rate) <= 1e-12);  // the same data, expressed in DOFs
  CHECK(fit.r_squared < 1.0);
  CHECK(fit.r_squared > 0.999);
}

TEST_CASE("Rate fits reject data that cannot define a rate", "[post]") {
  auto path_of = [](auto&& call) {
    try {
      call();
    } catch (const InputError& e) {
      return e.path();
    }
    return std::string("no exception");
  };
  CHECK(path_of([] { fit_rate({0.1}, {1e-2}); }) == "h");
  CHECK(path_of([] { fit_rate({0.1, 0.05}, {1e-2}); }) == "errors");
  CHECK(path_of([] { fit_rate({0.1, 0.05}, {1e-2, 0.0}); }) == "errors[1]");
  CHECK(path_of([] { fit_rate({0.1, -0.05}, {1e-2, 1e-3}); }) == "h[1]");
  CHECK(path_of([] { fit_rate({0.1, 0.1}, {1e-2, 1e-3}); }) == "h");
  CHECK(path_of([] { fit_dof_rate({10, 40}, {1e-2, std::nan("")}); }) == "errors[1]");
  CHECK(path_of([] { fit_dof_rate({10, 40}, {1e-2, 1e-3}, 0); }) == "dimension");
  // Constant errors are a valid (zero-rate) fit.
  const RateFit flat = fit_dof_rate({10, 40, 160}, {1e-3, 1e-3, 1e-3});
  CHECK(flat.slope == 0.0);
  CHECK(flat.r_squared == 1.0);
}

TEST_CASE("Exponential rates b of error = C exp(-b sqrt(dofs)) are recovered to round-off", "[post]") {
  for (const double b : {0.05, 0.3, 1.2}) {
    std::vector<double> dofs, errors;
    for (const double n : {75.0, 150.0, 250.0, 375.0, 525.0, 700.0}) {
      dofs.push_back(n);
      errors.push_back(3.0 * std::exp(-b * std::sqrt(n)));
    }
    INFO("b = " << b);
    CHECK(std::abs(fit_exponential_rate(dofs, errors) - b) <= 1e-12 * std::max(1.0, b));
  }
  // An algebraic law is not a straight line against √dofs: the fitted b drifts with the range.
  const double early = fit_exponential_rate({100, 400}, {1e-2, 2.5e-3});
  const double late = fit_exponential_rate({1600, 6400}, {6.25e-4, 1.5625e-4});
  CHECK(early > 2.0 * late);
  CHECK_THROWS_AS(fit_exponential_rate({100}, {1e-2}), InputError);
  CHECK_THROWS_AS(fit_exponential_rate({100, -4}, {1e-2, 1e-3}), InputError);
}
