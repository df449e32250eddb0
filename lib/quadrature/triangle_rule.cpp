#include "quadrature/triangle_rule.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <memory>

#include "core/errors.hpp"
#include "quadrature/gauss_legendre.hpp"

namespace pum {

namespace {

// A symmetric rule as orbits of the symmetry group S3 of the triangle; weights sum to 1.
//   S3:   the centroid (1/3, 1/3, 1/3)            parameters {w}
//   S21:  (a, a, 1 − 2a) and its 3 permutations    parameters {w, a}
//   S111: (a, b, 1 − a − b) and its 6 permutations parameters {w, a, b}
struct Orbits {
  std::vector<double> s3;
  std::vector<std::array<double, 2>> s21;
  std::vector<std::array<double, 3>> s111;
};

TriangleRule expand(const Orbits& o, int degree, std::string source) {
  TriangleRule r;
  r.degree = degree;
  r.source = std::move(source);
  for (double w : o.s3) {
    r.barycentric.push_back({1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0});
    r.weights.push_back(w);
  }
  for (const auto& [w, a] : o.s21) {
    const double c = 1.0 - 2.0 * a;
    for (const auto& p : {std::array<double, 3>{a, a, c}, {a, c, a}, {c, a, a}}) {
      r.barycentric.push_back(p);
      r.weights.push_back(w);
    }
  }
  for (const auto& [w, a, b] : o.s111) {
    const double c = 1.0 - a - b;
    for (const auto& p : {std::array<double, 3>{a, b, c}, {a, c, b}, {b, a, c}, {b, c, a}, {c, a, b},
                          {c, b, a}}) {
      r.barycentric.push_back(p);
      r.weights.push_back(w);
    }
  }
  return r;
}

// Mean of x^i y^j over the reference triangle (0,0), (1,0), (0,1): 2 i! j! / (i + j + 2)!.
double reference_mean(int i, int j) {
  double v = 2.0;
  for (int k = 1; k <= i; ++k) v *= k;
  for (int k = 1; k <= j; ++k) v *= k;
  for (int k = 1; k <= i + j + 2; ++k) v /= k;
  return v;
}

// Relative moment residuals Σ w x^i y^j / mean(i, j) − 1 for i + j ≤ degree, with x = λ1, y = λ2
// (relative, so that the small high-order moments count as much as the large low-order ones).
Eigen::VectorXd moment_residual(const TriangleRule& r) {
  const int d = r.degree;
  Eigen::VectorXd res((d + 1) * (d + 2) / 2);
  Index row = 0;
  for (int i = 0; i <= d; ++i) {
    for (int j = 0; i + j <= d; ++j) {
      double s = 0.0;
      for (Index k = 0; k < r.size(); ++k) {
        s += r.weights[k] * std::pow(r.barycentric[k][1], i) * std::pow(r.barycentric[k][2], j);
      }
      res[row++] = s / reference_mean(i, j) - 1.0;
    }
  }
  return res;
}

std::vector<double*> parameters(Orbits& o) {
  std::vector<double*> p;
  for (double& w : o.s3) p.push_back(&w);
  for (auto& orbit : o.s21)
    for (double& v : orbit) p.push_back(&v);
  for (auto& orbit : o.s111)
    for (double& v : orbit) p.push_back(&v);
  return p;
}

// Gauss–Newton on the (overdetermined, consistent) moment equations, starting from the published
// table; the Jacobian by central differences is accurate enough for the tiny corrections needed.
TriangleRule polished(Orbits o, int degree, const std::string& source) {
  TriangleRule best = expand(o, degree, source);
  double best_res = moment_residual(best).lpNorm<Eigen::Infinity>();
  for (int it = 0; it < 4; ++it) {
    auto p = parameters(o);
    const Eigen::VectorXd r0 = moment_residual(expand(o, degree, source));
    Eigen::MatrixXd jac(r0.size(), static_cast<Index>(p.size()));
    for (size_t c = 0; c < p.size(); ++c) {
      const double saved = *p[c];
      const double h = 1e-7;
      *p[c] = saved + h;
      const Eigen::VectorXd rp = moment_residual(expand(o, degree, source));
      *p[c] = saved - h;
      const Eigen::VectorXd rm = moment_residual(expand(o, degree, source));
      *p[c] = saved;
      jac.col(static_cast<Index>(c)) = (rp - rm) / (2.0 * h);
    }
    const Eigen::VectorXd step = jac.colPivHouseholderQr().solve(-r0);
    for (size_t c = 0; c < p.size(); ++c) *p[c] += step[static_cast<Index>(c)];
    TriangleRule candidate = expand(o, degree, source);
    const double res = moment_residual(candidate).lpNorm<Eigen::Infinity>();
    if (!(res < best_res)) break;
    best = std::move(candidate);
    best_res = res;
  }
  return best;
}

// Dunavant 1985, Table I (weights normalised to sum 1); degree 5 in closed form.
Orbits dunavant(int degree) {
  switch (degree) {
    case 1:
      return {{1.0}, {}, {}};
    case 2:
      return {{}, {{1.0 / 3.0, 1.0 / 6.0}}, {}};
    case 4:
      return {{}, {{0.223381589678011, 0.445948490915965}, {0.109951743655322, 0.091576213509771}}, {}};
    case 5: {
      const double s = std::sqrt(15.0);
      return {{0.225},
              {{(155.0 + s) / 1200.0, (6.0 + s) / 21.0}, {(155.0 - s) / 1200.0, (6.0 - s) / 21.0}},
              {}};
    }
    case 6:
      return {{},
              {{0.116786275726379, 0.249286745170910}, {0.050844906370207, 0.063089014491502}},
              {{0.082851075618374, 0.053145049844817, 0.310352451033784}}};
    case 8:
      return {{0.144315607677787},
              {{0.095091634267285, 0.459292588292723},
               {0.103217370534718, 0.170569307751760},
               {0.032458497623198, 0.050547228317031}},
              {{0.027230314174435, 0.008394777409958, 0.263112829634638}}};
    case 9:
      return {{0.097135796282799},
              {{0.031334700227139, 0.489682519198738},
               {0.077827541004774, 0.437089591492937},
               {0.079647738927210, 0.188203535619033},
               {0.025577675658698, 0.044729513394453}},
              {{0.043283539377289, 0.036838412054736, 0.221962989160766}}};
    case 10:
      return {{0.090817990382754},
              {{0.036725957756467, 0.485577633383657}, {0.045321059435528, 0.109481575485037}},
              {{0.072757916845420, 0.141707219414880, 0.307939838764121},
               {0.028327242531057, 0.025003534762686, 0.246672560639903},
               {0.009421666963733, 0.009540815400299, 0.066803251012200}}};
    default:
      return {};
  }
}

// Witherden & Vincent 2015, 15-point degree-7 rule, converted from their reference triangle
// (−1,−1), (1,−1), (−1,1) (λ = (ξ + 1)/2, weights halved).
Orbits witherden_vincent_7() {
  return {{},
          {{0.016545050110792131036, 0.033730648554587848715},
           {0.127944171230155572785, 0.241577382595403558950},
           {0.077086646185986067835, 0.474309692504718234210}},
          {{0.055878732903199780840, 0.047036644652595233341, 0.198683314797351589302}}};
}

// Duffy: (u, v) ∈ [0,1]² ↦ (x, y) = (u (1 − v), v), dx dy = (1 − v) du dv; x^i y^j becomes a
// polynomial of degree ≤ d in u and ≤ d + 1 in v.
TriangleRule collapsed_gauss(int degree) {
  const GaussRule1D gu = gauss_legendre(gauss_points_for_degree(degree));
  const GaussRule1D gv = gauss_legendre(gauss_points_for_degree(degree + 1));
  TriangleRule r;
  r.degree = degree;
  r.source = "collapsed Gauss-Legendre (Duffy), " + std::to_string(gu.size()) + " x " +
             std::to_string(gv.size()) + " points";
  for (Index j = 0; j < gv.size(); ++j) {
    const double v = 0.5 * (gv.nodes[j] + 1.0);
    for (Index i = 0; i < gu.size(); ++i) {
      const double u = 0.5 * (gu.nodes[i] + 1.0);
      const double x = u * (1.0 - v);
      const double y = v;
      r.barycentric.push_back({1.0 - x - y, x, y});
      // 0.25: the two maps [−1,1] → [0,1]; 2: weights as fractions of the area 1/2.
      r.weights.push_back(2.0 * 0.25 * gu.weights[i] * gv.weights[j] * (1.0 - v));
    }
  }
  return r;
}

struct RuleTable {
  std::vector<TriangleRule> rules;  // index = degree
  RuleTable() {
    rules.resize(31);
    for (int d : {1, 2, 4, 5, 6, 8, 9, 10}) {
      rules[d] = polished(dunavant(d), d, "Dunavant 1985, degree " + std::to_string(d));
    }
    rules[3] = rules[4];
    rules[7] = polished(witherden_vincent_7(), 7, "Witherden-Vincent 2015, degree 7");
    for (int d = 11; d <= 30; ++d) rules[d] = collapsed_gauss(d);
  }
};

}  // namespace

const TriangleRule& triangle_rule(int degree) {
  if (degree < 1 || degree > 30) {
    throw InputError("degree", "expected a triangle rule degree 1..30, got " + std::to_string(degree));
  }
  static const RuleTable table;  // built once, thread-safe
  return table.rules[static_cast<size_t>(degree)];
}

void append_triangle_rule(const TriangleRule& rule, const std::array<Vec2, 3>& t,
                          std::vector<QuadraturePoint>& out) {
  const Vec2 e1 = t[1] - t[0];
  const Vec2 e2 = t[2] - t[0];
  const double area = 0.5 * std::abs(e1.x() * e2.y() - e1.y() * e2.x());
  for (Index k = 0; k < rule.size(); ++k) {
    const auto& l = rule.barycentric[k];
    // t0 + λ1 e1 + λ2 e2 keeps the rounding relative to the triangle size.
    out.push_back({t[0] + l[1] * e1 + l[2] * e2, area * rule.weights[k]});
  }
}

}  // namespace pum
