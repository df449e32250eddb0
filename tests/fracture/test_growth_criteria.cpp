// Growth criteria (fracture/growth_criteria.hpp): θ_c of the maximum hoop stress against its
// closed-form values, the energy-release criterion's pure mode II, K_eq, Paris' law and the
// increments of several tips.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "fracture/growth_criteria.hpp"
#include "post/fracture_references.hpp"

using namespace pum;

namespace {
double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }
}  // namespace

TEST_CASE("max hoop stress: pure mode I goes straight, exactly", "[fracture]") {
  CHECK(max_hoop_stress_angle(1.0, 0.0) == 0.0);
  CHECK(max_hoop_stress_angle(3.7e5, 0.0) == 0.0);
  CHECK(max_hoop_stress_angle(-1.0, 0.0) == 0.0);
  const GrowthDirection d = growth_direction(DirectionCriterion::max_hoop_stress, 2.5, 0.0);
  CHECK(d.theta == 0.0);
  CHECK(d.k_eq == 2.5);
}

TEST_CASE("max hoop stress: pure mode II kinks by -+70.53 degrees", "[fracture]") {
  // θ_c = 2·atan(−1/√2) = −70.528779…°, the root of sinθ·0 + (3cosθ − 1) = 0, cosθ = 1/3.
  const double exact = -2.0 * std::atan(1.0 / std::sqrt(2.0));
  CHECK(max_hoop_stress_angle(0.0, 1.0) == Approx(exact).epsilon(1e-14));
  CHECK(max_hoop_stress_angle(0.0, -1.0) == Approx(-exact).epsilon(1e-14));
  CHECK(std::cos(max_hoop_stress_angle(0.0, 2.0)) == Approx(1.0 / 3.0).epsilon(1e-14));
  CHECK(degrees(exact) == Approx(-70.5288).margin(1e-4));
}

TEST_CASE("max hoop stress: the inclined centre crack from the analytic K", "[fracture]") {
  // β = 20, 30, 45, 60° (issue 14): θ_c = −33.29°, −43.22°, −53.13°, −60.00°.
  const struct {
    double beta, theta;
  } cases[] = {{20, -33.2854}, {30, -43.2213}, {45, -53.1301}, {60, -60.0000}};
  for (const auto& c : cases) {
    const PlaneFactors k = inclined_centre_crack(1.0, 1.0, c.beta * std::numbers::pi / 180.0);
    const double theta = max_hoop_stress_angle(k.k_i, k.k_ii);
    CHECK(degrees(theta) == Approx(c.theta).margin(1e-4));
    // The defining equation K_I sinθ + K_II (3cosθ − 1) = 0 to rounding.
    CHECK(std::abs(k.k_i * std::sin(theta) + k.k_ii * (3.0 * std::cos(theta) - 1.0)) < 1e-14);
  }
  // β = 60°: tan β = √3 gives θ_c = −60° exactly.
  const PlaneFactors k = inclined_centre_crack(1.0, 1.0, std::numbers::pi / 3.0);
  CHECK(max_hoop_stress_angle(k.k_i, k.k_ii) == Approx(-std::numbers::pi / 3.0).epsilon(1e-13));
}

TEST_CASE("max hoop stress: the stable form agrees with the textbook form", "[fracture]") {
  for (const double ratio : {1e-3, 0.1, 1.0, 10.0, 1e3}) {
    const double k_i = 1.0, k_ii = ratio;
    const double textbook = 2.0 * std::atan((k_i - std::sqrt(k_i * k_i + 8.0 * k_ii * k_ii)) / (4.0 * k_ii));
    CHECK(max_hoop_stress_angle(k_i, k_ii) == Approx(textbook).epsilon(ratio < 0.1 ? 1e-9 : 1e-13));
  }
  // Small K_II: θ_c = −2K_II/K_I + O((K_II/K_I)³) with no cancellation (the textbook form loses
  // 10 % of its digits at K_II/K_I = 1e-8).
  CHECK(max_hoop_stress_angle(1.0, 1e-8) == Approx(-2e-8).epsilon(1e-12));
  CHECK(max_hoop_stress_angle(1.0, 1e-12) == Approx(-2e-12).epsilon(1e-12));
}

TEST_CASE("K_eq of the hoop stress is sigma_theta_theta at theta_c", "[fracture]") {
  // Pure mode II, cosθ_c = 1/3: K_eq = −(3/2)·cos(θ_c/2)·sinθ_c·K_II = (2/√3)·K_II ≈ 1.1547 K_II.
  const GrowthDirection d = growth_direction(DirectionCriterion::max_hoop_stress, 0.0, 1.0);
  CHECK(d.k_eq == Approx(2.0 / std::sqrt(3.0)).epsilon(1e-13));
}

TEST_CASE("max energy release rate (Hussain, Pu & Underwood)", "[fracture]") {
  CHECK(max_energy_release_rate_angle(1.0, 0.0) == 0.0);
  // Pure mode II: −75.23° (against −70.53° for the hoop stress); symmetric in the sign of K_II.
  const double mode_ii = max_energy_release_rate_angle(0.0, 1.0);
  CHECK(degrees(mode_ii) == Approx(-75.231).margin(2e-3));
  CHECK(max_energy_release_rate_angle(0.0, -1.0) == Approx(-mode_ii).margin(1e-7));
  // Straight ahead the factors are the crack's own: k(0) = (K_I, K_II), K_eq = √(K_I² + K_II²) there.
  const KinkFactors k0 = kink_factors(0.7, 0.2, 0.0);
  CHECK(k0.k_i == Approx(0.7).epsilon(1e-15));
  CHECK(k0.k_ii == Approx(0.2).epsilon(1e-15));
  // A maximum: G at the angle beats G a little to either side; and K_eq ≥ the straight value.
  const double theta = max_energy_release_rate_angle(0.7, 0.2);
  const auto g = [](double t) {
    const KinkFactors k = kink_factors(0.7, 0.2, t);
    return k.k_i * k.k_i + k.k_ii * k.k_ii;
  };
  CHECK(g(theta) >= g(theta + 1e-4));
  CHECK(g(theta) >= g(theta - 1e-4));
  const GrowthDirection d = growth_direction(DirectionCriterion::max_energy_release_rate, 0.7, 0.2);
  CHECK(d.k_eq * d.k_eq == Approx(g(theta)).epsilon(1e-13));
  CHECK(d.k_eq > std::hypot(0.7, 0.2));
  // The inclined cases kink further than the hoop stress: β = 20° −35.99°, 45° −57.33°.
  const PlaneFactors k20 = inclined_centre_crack(1.0, 1.0, 20.0 * std::numbers::pi / 180.0);
  CHECK(degrees(max_energy_release_rate_angle(k20.k_i, k20.k_ii)) == Approx(-35.986).margin(2e-3));
  const PlaneFactors k45 = inclined_centre_crack(1.0, 1.0, std::numbers::pi / 4.0);
  CHECK(degrees(max_energy_release_rate_angle(k45.k_i, k45.k_ii)) == Approx(-57.330).margin(2e-3));
}

TEST_CASE("Paris law and the increments of several tips", "[fracture]") {
  const ParisLaw paris{1e-3, 3.0};
  CHECK(paris.rate(2.0) == Approx(8e-3).epsilon(1e-15));
  CHECK(paris.rate(0.0) == 0.0);
  CHECK(paris.rate(-1.0) == 0.0);
  const std::vector<double> da = scaled_increments({paris.rate(1.0), paris.rate(2.0), 0.0}, 0.01);
  CHECK(da[1] == Approx(0.01).epsilon(1e-15));
  CHECK(da[0] == Approx(0.01 / 8.0).epsilon(1e-15));
  CHECK(da[2] == 0.0);
  // Equal rates (quasi-static): every tip by Δa.
  const std::vector<double> same = scaled_increments({1.0, 1.0}, 0.02);
  CHECK(same[0] == 0.02);
  CHECK(same[1] == 0.02);
  CHECK(scaled_increments({0.0, 0.0}, 0.02) == std::vector<double>{0.0, 0.0});
}
