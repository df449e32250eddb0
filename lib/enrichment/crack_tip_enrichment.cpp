#include "enrichment/crack_tip_enrichment.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace pum {

namespace {

constexpr double tip_radius = 1e-150;  // below: the tip itself (r^{a−2} would overflow)

/// g(θ), g'(θ), g''(θ) of one branch function f = r^a g(θ).
struct Angular {
  double g, dg, ddg;
};

Angular angular(BranchFunctions functions, int j, double theta) {
  if (functions == BranchFunctions::scalar) {
    const double lambda = j + 0.5;  // function j: r^{j+1/2} sin((j+1/2)θ)
    const double s = std::sin(lambda * theta), c = std::cos(lambda * theta);
    return {s, lambda * c, -lambda * lambda * s};
  }
  const double sh = std::sin(0.5 * theta), ch = std::cos(0.5 * theta);
  const double s = std::sin(theta), c = std::cos(theta);
  switch (j) {
    case 0: return {sh, 0.5 * ch, -0.25 * sh};
    case 1: return {ch, -0.5 * sh, -0.25 * ch};
    case 2: return {sh * s, 0.5 * ch * s + sh * c, -1.25 * sh * s + ch * c};
    default: return {ch * s, -0.5 * sh * s + ch * c, -1.25 * ch * s - sh * c};
  }
}

}  // namespace

TipCutoff::Value TipCutoff::operator()(double r) const {
  if (r <= inner) return {1.0, 0.0, 0.0};
  if (r >= outer) return {0.0, 0.0, 0.0};
  const double width = outer - inner, t = (r - inner) / width, u = 1.0 - t;
  return {1.0 - t * t * t * (10.0 - 15.0 * t + 6.0 * t * t), -30.0 * t * t * u * u / width,
          -60.0 * t * u * (1.0 - 2.0 * t) / (width * width)};
}

namespace {
bool valid(const TipCutoff& c) {
  return (c.inner == 0.0 && c.outer == 0.0) || (std::isfinite(c.outer) && c.inner >= 0.0 && c.inner < c.outer);
}
}  // namespace

std::string_view end_name(CrackEnd end) { return end == CrackEnd::start ? "start" : "end"; }
std::string_view functions_name(BranchFunctions functions) {
  return functions == BranchFunctions::scalar ? "scalar" : "elastic";
}

CrackTipBasis::CrackTipBasis(const CrackTip& tip, BranchFunctions functions, int terms, TipCutoff cutoff)
    : tip_(tip), functions_(functions), terms_(terms), cutoff_(cutoff) {
  if (!valid(cutoff)) throw std::invalid_argument("CrackTipBasis: the cut-off needs radii 0 <= inner < outer");
  if (functions == BranchFunctions::scalar && (terms < 1 || terms > max_terms))
    throw std::invalid_argument("CrackTipBasis: terms outside 1.." + std::to_string(max_terms));
  if (functions == BranchFunctions::elastic && terms != 1)
    throw std::invalid_argument("CrackTipBasis: the elastic functions have no further terms");
  if (!tip.point.allFinite() || !(std::abs(tip.direction.norm() - 1.0) < 1e-12))
    throw std::invalid_argument("CrackTipBasis: the tip needs a finite point and a unit direction");
  size_ = functions == BranchFunctions::scalar ? terms : 4;
}

void CrackTipBasis::evaluate(const Vec2& x, const Vec2&, double, Derivatives what, BasisEvaluation& out) const {
  const bool grad = wants(what, Derivatives::gradients), hess = wants(what, Derivatives::hessians);
  out.values.setZero(size_);
  if (grad) out.gradients.setZero(size_, 2);
  if (hess) out.hessians.setZero(size_, 3);
  const TipPolar p = tip_.polar(x);
  const double r = p.r;
  if (r < tip_radius) return;
  const TipCutoff::Value chi = cutoff_.active() ? cutoff_(r) : TipCutoff::Value{1.0, 0.0, 0.0};
  if (chi.chi == 0.0) return;
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  const Vec2 e1 = tip_.direction, e2(-e1.y(), e1.x());
  for (int j = 0; j < size_; ++j) {
    const double a = functions_ == BranchFunctions::scalar ? j + 0.5 : 0.5;
    const Angular g = angular(functions_, j, p.theta);
    const double ra = std::pow(r, a);
    out.values[j] = ra * g.g;
    if (!grad) {
      out.values[j] *= chi.chi;
      continue;
    }
    // Polar derivatives of f = r^a g(θ), then the Cartesian ones in the tip frame (x1 along e1).
    const double fr = a * ra / r * g.g, ft = ra * g.dg;
    const double f1 = c * fr - s / r * ft, f2 = s * fr + c / r * ft;
    const Vec2 gf = f1 * e1 + f2 * e2;
    // (χf)' = χ∇f + f χ'(r) e_r, (χf)'' = χH_f + χ'(∇f e_rᵀ + e_r ∇fᵀ) + f (χ'' e_r e_rᵀ + χ'/r (I − e_r e_rᵀ)).
    const Vec2 er = (c * e1 + s * e2);
    const double f = out.values[j];
    out.values[j] = chi.chi * f;
    out.gradients.row(j) = (chi.chi * gf + f * chi.d1 * er).transpose();
    if (!hess) continue;
    const double frr = a * (a - 1.0) * ra / (r * r) * g.g, frt = a * ra / r * g.dg, ftt = ra * g.ddg;
    const double r2 = r * r;
    const double h11 = c * c * frr - 2.0 * c * s / r * frt + s * s / r2 * ftt + s * s / r * fr + 2.0 * c * s / r2 * ft;
    const double h22 = s * s * frr + 2.0 * c * s / r * frt + c * c / r2 * ftt + c * c / r * fr - 2.0 * c * s / r2 * ft;
    const double h12 = c * s * frr + (c * c - s * s) / r * frt - c * s / r2 * ftt - c * s / r * fr -
                       (c * c - s * s) / r2 * ft;
    // H = R Hl Rᵀ with R = [e1 e2].
    Eigen::Matrix2d R;
    R.col(0) = e1;
    R.col(1) = e2;
    Eigen::Matrix2d Hl;
    Hl << h11, h12, h12, h22;
    const Eigen::Matrix2d Hf = R * Hl * R.transpose();
    const Eigen::Matrix2d P = er * er.transpose();
    const Eigen::Matrix2d H = chi.chi * Hf + chi.d1 * (gf * er.transpose() + er * gf.transpose()) +
                              f * (chi.d2 * P + chi.d1 / r * (Eigen::Matrix2d::Identity() - P));
    out.hessians.row(j) << H(0, 0), H(0, 1), H(1, 1);
  }
}

std::string CrackTipBasis::name() const {
  std::string out = functions_ == BranchFunctions::elastic ? "crack_tip(elastic" : "crack_tip(scalar, terms=" + std::to_string(terms_);
  if (cutoff_.active()) {
    char radii[64];
    std::snprintf(radii, sizeof radii, ", cutoff=[%g, %g]", cutoff_.inner, cutoff_.outer);
    out += radii;
  }
  return out + ")";
}

CrackTipEnrichment::CrackTipEnrichment(int crack, CrackEnd end, const CrackTip& tip, BranchFunctions functions,
                                       int terms, TipCutoff cutoff)
    : crack_(crack), end_(end), tip_(tip), functions_(functions), terms_(terms), cutoff_(cutoff) {
  if (crack < 0) throw EnrichmentError("crack", crack, "a crack index >= 0");
  if (functions == BranchFunctions::scalar && (terms < 1 || terms > CrackTipBasis::max_terms))
    throw EnrichmentError("terms", terms, "an integer 1.." + std::to_string(CrackTipBasis::max_terms));
  if (functions == BranchFunctions::elastic && terms != 1)
    throw EnrichmentError("terms", terms, "1 for the elastic functions (they have no further terms)");
  if (!valid(cutoff)) throw EnrichmentError("cutoff_radii", cutoff.inner, "radii 0 <= r0 < r1 (finite)");
  basis_ = std::make_shared<CrackTipBasis>(tip_, functions_, terms_, cutoff_);
}

std::vector<EnrichmentParameter> CrackTipEnrichment::describe() const {
  std::vector<EnrichmentParameter> out{{"crack", crack_},
                                       {"tip", std::string(end_name(end_))},
                                       {"functions", std::string(functions_name(functions_))},
                                       {"terms", terms_}};
  if (cutoff_.active()) {
    out.push_back({"blending", std::string("cutoff")});
    out.push_back({"cutoff_radii", Vec2(cutoff_.inner, cutoff_.outer)});
  }
  return out;
}

}  // namespace pum
