#pragma once
// Crack-growth criteria of linear elastic fracture mechanics as pure functions of the stress
// intensity factors at a tip: the kink angle θ_c of the next increment (radians, measured in the
// tip's frame from its direction e1, positive towards e2 = e1 turned by +90°, geometry/crack.hpp),
// the equivalent factor K_eq that drives the growth, and Paris' fatigue law.
//
// Two direction criteria, so that the path's dependence on the criterion can be shown:
//  * maximum hoop stress (Erdogan & Sih 1963): the crack kinks where σ_θθ of the singular field
//    is largest, ∂σ_θθ/∂θ = 0, i.e. K_I sinθ + K_II (3cosθ − 1) = 0:
//      θ_c = 2·atan[(K_I − √(K_I² + 8K_II²)) / (4K_II)],  θ_c = 0 for K_II = 0;
//    K_eq = σ_θθ·√(2πr) at θ_c = cos(θ_c/2)·[K_I cos²(θ_c/2) − (3/2) K_II sinθ_c]. Evaluated in the
//    cancellation-free form θ_c = −2·atan[2K_II / (K_I + √(K_I² + 8K_II²))] (the same number for
//    K_I + √(…) > 0; the 8, not a 4 or 2, is what makes pure mode II give ∓70.53°).
//  * maximum energy release rate (Hussain, Pu & Underwood 1974): the kink whose factors
//      k_I(θ)  = g(θ)·[K_I cosθ − (3/2) K_II sinθ],
//      k_II(θ) = g(θ)·[K_II cosθ + (1/2) K_I sinθ],
//      g(θ) = 4/(3 + cos²θ) · ((1 − θ/π)/(1 + θ/π))^{θ/(2π)},
//    release the most energy, G(θ) ∝ k_I(θ)² + k_II(θ)², maximised over the opening kinks
//    (k_I(θ) ≥ 0; in pure mode II G is even in θ and only this picks the side) by a scan and
//    golden sections; K_eq = √(k_I² + k_II²) at that θ (so G = K_eq²/E'). The sign of the K_II
//    terms is that of the tip frame here (K_II > 0 kinks to θ < 0, as for the hoop stress).
//    Pure mode II gives −75.23° against the hoop stress's −70.53°; the inclined centre crack
//    β = 20°..60° kinks 2.7°..4.7° more. (The first-order factors of the singular field ahead of
//    the kink, ½cos(θ/2)[…], would give back the hoop-stress angle exactly: Nuismer 1975.) It
//    needs no extra solves. The local-symmetry criterion (K_II = 0 at the new tip) is the growth
//    loop's: inner solves per step (fracture/crack_growth.hpp, GrowthSpec::symmetry_iterations).
#include <vector>

namespace pum {

/// local_symmetry: K_II = 0 at the new tip by inner solves (the growth loop, GrowthSpec::
/// symmetry_iterations); its first guess and K_eq are the maximum hoop stress's.
enum class DirectionCriterion { max_hoop_stress, max_energy_release_rate, local_symmetry };

/// θ_c of the maximum hoop stress criterion (radians, in (−π, π)); exactly 0 for K_II = 0.
/// Mode I compression (K_I ≤ 0 with K_II = 0) also gives 0.
double max_hoop_stress_angle(double k_i, double k_ii);

/// Hussain, Pu & Underwood's factors k_I(θ), k_II(θ) of a kink of angle θ, |θ| < π (file comment).
struct KinkFactors {
  double k_i = 0.0;
  double k_ii = 0.0;
};
KinkFactors kink_factors(double k_i, double k_ii, double theta);

/// θ of the maximum energy release rate with kink_factors (radians, |θ| < π), to about 1e-7 rad (G is flat at its maximum);
/// exactly 0 for K_II = 0, K_I ≥ 0.
double max_energy_release_rate_angle(double k_i, double k_ii);

/// The direction criterion's angle and equivalent factor at one tip.
struct GrowthDirection {
  double theta = 0.0;  ///< kink angle, radians, in the tip's frame
  double k_eq = 0.0;   ///< equivalent mode-I factor (same units as K)
};
GrowthDirection growth_direction(DirectionCriterion criterion, double k_i, double k_ii);

/// Paris' law da/dN = C·ΔK^m (C > 0, m > 0; ΔK in the units of K, a in length units).
struct ParisLaw {
  double c = 0.0;
  double m = 0.0;
  double rate(double delta_k) const;
};

/// Increments of several tips that grow together: the fastest tip (largest `rates`, da/dN or
/// any rate ≥ 0) grows by `da`, every other by da·rate/max rate. All rates 0: all zero.
std::vector<double> scaled_increments(const std::vector<double>& rates, double da);

}  // namespace pum
