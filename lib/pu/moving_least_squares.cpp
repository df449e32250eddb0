#include "pu/moving_least_squares.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.hpp"

namespace pum {

namespace {

constexpr int max_basis = 10;  // k for n = 3
using KVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, max_basis, 1>;
using KMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, max_basis, max_basis>;
using KMat6 = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, max_basis, 6>;

// Complete monomial basis of degree ≤ n in (ξ, η), ordered by degree, then by falling power of ξ:
// 1, ξ, η, ξ², ξη, η², ξ³, ξ²η, ξη², η³.
template <typename Column>
void monomials(int order, double xi, double eta, Column&& p) {
  p(0) = 1.0;
  if (order < 1) return;
  p(1) = xi;
  p(2) = eta;
  if (order < 2) return;
  p(3) = xi * xi;
  p(4) = xi * eta;
  p(5) = eta * eta;
  if (order < 3) return;
  p(6) = xi * xi * xi;
  p(7) = xi * xi * eta;
  p(8) = xi * eta * eta;
  p(9) = eta * eta * eta;
}

// Per-thread scratch, so that evaluate() is const, thread-safe and allocation-free after warm-up.
struct Scratch {
  Eigen::MatrixXd P;   // k × n: p(ξ_i) column by column
  Eigen::MatrixXd Pw;  // k × n: P scaled column-wise by one weight derivative
  Eigen::VectorXd w;   // n
  Eigen::MatrixX2d dw;  // n × 2
  Eigen::MatrixX3d d2w;  // n × 3
  Eigen::MatrixXd T;   // n × 6: Pᵀ [γ γ_x γ_y γ_xx γ_xy γ_yy]
};

}  // namespace

MovingLeastSquares::MovingLeastSquares(Supports supports, WeightParams weight, int order, MlsTolerances tol,
                                       std::shared_ptr<const DistanceCriterion> criterion)
    : WeightedPartitionOfUnity(std::move(supports), weight, std::move(criterion)), order_(order), tol_(tol) {
  if (order < 0 || order > 3)
    throw InputError("pu.order", "MLS order must be 0, 1, 2 or 3 in 2D, got " + std::to_string(order));
  if (!(tol.min_rcond >= 0.0 && tol.min_rcond < 1.0))
    throw InputError("pu.mls.min_rcond", "expected a value in [0, 1)");
  if (!(tol.max_consistency_residual > 0.0))
    throw InputError("pu.mls.max_consistency_residual", "expected a positive value");
}

std::string MovingLeastSquares::name() const {
  return "mls(order=" + std::to_string(order_) + ", " + description() + ")";
}

void MovingLeastSquares::check_neighbour_count(const Vec2& x, Index n) const {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const int k = basis_size(order_);
  if (n < k)
    throw PartitionOfUnityError("MLS: fewer neighbours than the basis size " + std::to_string(k), x, n,
                                order_, nan, nan);
}

void MovingLeastSquares::combine_weights(const Vec2& x, Derivatives what, PuEvaluation& out) const {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const int k = basis_size(order_);
  const Index n = out.size();
  const bool grad = wants(what, Derivatives::gradients), hess = wants(what, Derivatives::hessians);

  // The weights arrive in `out`, which is overwritten with φ below: keep them in the scratch.
  thread_local Scratch sc;
  sc.P.resize(k, n);
  sc.Pw.resize(k, n);
  sc.w = out.values;
  sc.dw = out.gradients;
  sc.d2w = out.hessians;

  // Fries & Matthies 2004, §4.6: basis shifted to the evaluation point and scaled by the mean
  // dilatation, p((x_i − x)/s). Any fixed affine change of basis gives the same φ, so with the
  // centre frozen at x the derivatives follow eqs. 4.2–4.3 with p_,k = e_k / s.
  double s = 0.0;
  for (Index a = 0; a < n; ++a) s += radius(out.nodes[static_cast<std::size_t>(a)]);
  s /= double(n);
  const double inv_s = 1.0 / s;
  for (Index a = 0; a < n; ++a) {
    const Vec2 d = x - node(out.nodes[static_cast<std::size_t>(a)]);
    monomials(order_, -d.x() * inv_s, -d.y() * inv_s, sc.P.col(a));
  }

  auto moment = [&](const auto& weights) {
    sc.Pw.noalias() = sc.P * weights.asDiagonal();
    KMat m(k, k);
    m.noalias() = sc.Pw * sc.P.transpose();
    return m;
  };
  const KMat M = moment(sc.w);

  // Jacobi equilibration D M D: Cholesky's accuracy depends on κ(D M D) (van der Sluis), which is
  // also what the rcond check sees; it makes the check independent of the basis scaling.
  KVec dinv(k);
  for (int r = 0; r < k; ++r) {
    if (!(M(r, r) > 0.0) || !std::isfinite(M(r, r)))
      throw PartitionOfUnityError("MLS: the moment matrix has a zero or non-finite diagonal", x, n,
                                  order_, 0.0, nan);
    dinv(r) = 1.0 / std::sqrt(M(r, r));
  }
  const KMat Me = dinv.asDiagonal() * M * dinv.asDiagonal();
  const Eigen::LLT<KMat> llt(Me);
  if (llt.info() != Eigen::Success)
    throw PartitionOfUnityError("MLS: the moment matrix is not positive definite", x, n, order_, 0.0, nan);
  const double rcond = llt.rcond();
  if (!(rcond >= tol_.min_rcond))
    throw PartitionOfUnityError("MLS: the moment matrix is ill-conditioned", x, n, order_, rcond, nan);
  // M⁻¹ v = D (D M D)⁻¹ D v, with the one factorisation reused for every right-hand side.
  // One step of fixed-precision iterative refinement drives the residual M y − v, which is what
  // the partition of unity and of nullity measure, to the rounding level even for n = 3.
  auto solve = [&](const KVec& v) -> KVec {
    KVec y = dinv.cwiseProduct(llt.solve(dinv.cwiseProduct(v)));
    const KVec r = v - M * y;
    y += dinv.cwiseProduct(llt.solve(dinv.cwiseProduct(r)));
    return y;
  };

  // Belytschko's form of eqs. 4.2–4.3: γ = M⁻¹p, γ_,k = M⁻¹(p_,k − M_,k γ),
  // γ_,kl = M⁻¹(p_,kl − M_,k γ_,l − M_,l γ_,k − M_,kl γ); φ_i = γᵀ p_i w_i and its product rule.
  KMat6 G = KMat6::Zero(k, 6);
  KVec e0 = KVec::Zero(k);
  e0(0) = 1.0;
  G.col(0) = solve(e0);
  KVec px = KVec::Zero(k), py = KVec::Zero(k), pxx = KVec::Zero(k), pxy = KVec::Zero(k), pyy = KVec::Zero(k);
  KMat Mx, My;
  if (grad) {
    if (order_ >= 1) {
      px(1) = inv_s;
      py(2) = inv_s;
    }
    Mx = moment(sc.dw.col(0));
    My = moment(sc.dw.col(1));
    G.col(1) = solve(px - Mx * G.col(0));
    G.col(2) = solve(py - My * G.col(0));
  }
  if (hess) {
    if (order_ >= 2) {
      pxx(3) = 2.0 * inv_s * inv_s;
      pxy(4) = inv_s * inv_s;
      pyy(5) = 2.0 * inv_s * inv_s;
    }
    const KMat Mxx = moment(sc.d2w.col(0)), Mxy = moment(sc.d2w.col(1)), Myy = moment(sc.d2w.col(2));
    G.col(3) = solve(pxx - 2.0 * Mx * G.col(1) - Mxx * G.col(0));
    G.col(4) = solve(pxy - Mx * G.col(2) - My * G.col(1) - Mxy * G.col(0));
    G.col(5) = solve(pyy - 2.0 * My * G.col(2) - Myy * G.col(0));
  }
  const int cols = hess ? 6 : (grad ? 3 : 1);
  sc.T.resize(n, cols);
  sc.T.noalias() = sc.P.transpose() * G.leftCols(cols);

  out.values = sc.T.col(0).cwiseProduct(sc.w);
  if (grad) {
    out.gradients.col(0) = sc.T.col(1).cwiseProduct(sc.w) + sc.T.col(0).cwiseProduct(sc.dw.col(0));
    out.gradients.col(1) = sc.T.col(2).cwiseProduct(sc.w) + sc.T.col(0).cwiseProduct(sc.dw.col(1));
  }
  if (hess) {
    out.hessians.col(0) = sc.T.col(3).cwiseProduct(sc.w) + 2.0 * sc.T.col(1).cwiseProduct(sc.dw.col(0)) +
                          sc.T.col(0).cwiseProduct(sc.d2w.col(0));
    out.hessians.col(1) = sc.T.col(4).cwiseProduct(sc.w) + sc.T.col(1).cwiseProduct(sc.dw.col(1)) +
                          sc.T.col(2).cwiseProduct(sc.dw.col(0)) + sc.T.col(0).cwiseProduct(sc.d2w.col(1));
    out.hessians.col(2) = sc.T.col(5).cwiseProduct(sc.w) + 2.0 * sc.T.col(2).cwiseProduct(sc.dw.col(1)) +
                          sc.T.col(0).cwiseProduct(sc.d2w.col(2));
  }

  // Consistency check (§4.6, eqs. 2.2–2.3): Σ φ_i p(ξ_i) = p(0), Σ φ_i,l p(ξ_i) = p_,l, ...
  // The derivative conditions are measured relative to the size of their terms, Σ_i |φ_i,l|
  // (at least 1/s, resp. 1/s²), so that steep but accurate derivatives near a singular node pass.
  double residual = (sc.P * out.values - e0).cwiseAbs().maxCoeff();
  auto check = [&](const auto& dphi, const KVec& dp, double floor) {
    const double scale = std::max(floor, dphi.cwiseAbs().sum());
    residual = std::max(residual, (sc.P * dphi - dp).cwiseAbs().maxCoeff() / scale);
  };
  if (grad) {
    check(out.gradients.col(0), px, inv_s);
    check(out.gradients.col(1), py, inv_s);
  }
  if (hess) {
    check(out.hessians.col(0), pxx, inv_s * inv_s);
    check(out.hessians.col(1), pxy, inv_s * inv_s);
    check(out.hessians.col(2), pyy, inv_s * inv_s);
  }
  if (!(residual <= tol_.max_consistency_residual))
    throw PartitionOfUnityError("MLS: the consistency conditions are violated", x, n, order_, rcond, residual);
}

}  // namespace pum
