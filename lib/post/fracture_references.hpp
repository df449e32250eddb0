#pragma once
// Reference stress intensity factors of the plane fracture benchmarks (issue 12, benchmarks 3
// and 4), for studies and tests to compare K_I, K_II against.
#include "post/stress_intensity.hpp"

namespace pum {

/// Tada's fit for the single edge crack of depth a in a plate of width W under uniform tension σ
/// far from the crack (Tada, Paris & Irwin, The Stress Analysis of Cracks Handbook, 2.10):
///   F(r) = 1.12 − 0.231 r + 10.55 r² − 21.72 r³ + 30.39 r⁴,  r = a/W,
/// within 0.5 % of the exact value for r ≤ 0.6 (a plate long enough that the ends do not matter:
/// height/W ≥ 2 in the benchmark). Throws InputError("a_over_w") outside (0, 0.6].
double tada_edge_crack_factor(double a_over_w);

/// K_I = σ√(πa)·F(a/W) of that edge crack. InputError("a_over_w") as above.
double edge_crack_k_i(double sigma, double a, double width);

/// The centre crack of half-length a at angle β (radians) from the x-axis in an infinite plate
/// under σ_yy = σ: K_I = σ√(πa)·cos²β, K_II = σ√(πa)·sinβ·cosβ, at both tips in their own
/// right-handed frames (geometry/crack.hpp; the π rotation maps the problem onto itself). A plate
/// of 40a × 40a differs by about 0.15 %.
PlaneFactors inclined_centre_crack(double sigma, double a, double beta);

}  // namespace pum
