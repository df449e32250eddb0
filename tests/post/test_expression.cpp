// User expressions (muparser): values against C++, errors with muparser's message and position,
// non-finite values naming the point, and the same values from several threads.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <thread>
#include <vector>

#include "post/expression.hpp"

using namespace pum;

namespace {

ExpressionError compile_error(const std::string& text) {
  try {
    Expression::compile(text);
  } catch (const ExpressionError& e) {
    return e;
  }
  FAIL("no ExpressionError for \"" << text << "\"");
  return ExpressionError("", "", -1);
}

ExpressionError eval_error(const Expression& f, const Vec2& x) {
  try {
    f(x);
  } catch (const ExpressionError& e) {
    return e;
  }
  FAIL("no ExpressionError for \"" << f.text() << "\"");
  return ExpressionError("", "", -1);
}

}  // namespace

TEST_CASE("expressions evaluate as the same formula in C++", "[post][expression]") {
  using std::numbers::pi;
  struct Case {
    std::string text;
    double (*reference)(double, double);
  };
  const std::vector<Case> cases = {
      {"sin(pi*x)*sinh(pi*y)", [](double x, double y) { return std::sin(pi * x) * std::sinh(pi * y); }},
      {"x^2 - 3*x*y + 2.5e-1*y^3", [](double x, double y) { return x * x - 3 * x * y + 0.25 * y * y * y; }},
      {"exp(-10*((x-0.5)^2 + (y-0.5)^2))",
       [](double x, double y) { return std::exp(-10 * ((x - 0.5) * (x - 0.5) + (y - 0.5) * (y - 0.5))); }},
      // muparser's own _pi has 12 digits only: Expression redefines it.
      {"_pi*e + _e*pi", [](double, double) { return 2.0 * pi * std::numbers::e; }},
      {"_pi", [](double, double) { return pi; }},
      {"sqrt(x*x + y*y) + cos(2*_pi*y)", [](double x, double y) { return std::sqrt(x * x + y * y) + std::cos(2 * pi * y); }},
  };
  const std::vector<Vec2> points = {{0.0, 0.0}, {0.25, 0.75}, {1.0, -0.5}, {-3.0, 2.0}};
  for (const Case& c : cases) {
    const auto f = Expression::compile(c.text);
    CHECK(f->text() == c.text);
    for (const Vec2& x : points) {
      INFO(c.text << " at " << x.transpose());
      const double want = c.reference(x.x(), x.y());
      CHECK(std::abs((*f)(x)-want) <= 1e-15 * std::max(1.0, std::abs(want)));
    }
  }
}

TEST_CASE("expression syntax errors carry muparser's message and position", "[post][expression]") {
  const ExpressionError missing = compile_error("sin(x");
  CHECK(missing.text == "sin(x");
  CHECK_FALSE(std::string(missing.what()).empty());
  CHECK(missing.position >= 0);

  const ExpressionError operator_error = compile_error("x + * y");
  CHECK(operator_error.position == 4);  // the second operator

  // An unknown variable (muparser knows x and y only) is an error where it stands.
  const ExpressionError z = compile_error("x + z");
  CHECK(z.position == 4);
  CHECK_THAT(z.what(), Catch::Contains("z"));

  CHECK_THROWS_AS(Expression::compile("nosuchfunction(x)"), ExpressionError);
  CHECK_THROWS_AS(Expression::compile(""), ExpressionError);
  CHECK_THROWS_AS(Expression::compile("   "), ExpressionError);
}

TEST_CASE("a non-finite value throws ExpressionError naming the point", "[post][expression]") {
  const auto root = Expression::compile("sqrt(x - 1)");
  CHECK((*root)(Vec2(5.0, 0.0)) == 2.0);
  const ExpressionError nan = eval_error(*root, Vec2(-1.0, 0.5));
  CHECK_THAT(nan.what(), Catch::Contains("sqrt(x - 1)"));
  CHECK_THAT(nan.what(), Catch::Contains("(-1, 0.5)"));

  const auto inverse = Expression::compile("1/x");  // compiles although 1/0 is not finite
  CHECK((*inverse)(Vec2(4.0, 0.0)) == 0.25);
  const ExpressionError inf = eval_error(*inverse, Vec2(0.0, 2.0));
  CHECK_THAT(inf.what(), Catch::Contains("(0, 2)"));
}

TEST_CASE("two threads evaluating one expression get the same values", "[post][expression]") {
  const auto f = Expression::compile("sin(3*x)*exp(y) + x*y^2");
  constexpr int n = 20000;
  const auto sweep = [&](std::vector<double>& out) {
    out.resize(n);
    for (int i = 0; i < n; ++i) out[i] = (*f)(Vec2(1e-4 * i, 1.0 - 5e-5 * i));
  };
  std::vector<double> serial, a, b;
  sweep(serial);
  std::thread ta([&] { sweep(a); });
  std::thread tb([&] { sweep(b); });
  ta.join();
  tb.join();
  CHECK(a == serial);
  CHECK(b == serial);
  // A thread may outlive many expressions (a thread pool across a study's runs).
  std::thread tc([&] {
    for (int k = 0; k < 200; ++k) {
      const auto g = Expression::compile(std::to_string(k) + " + x");
      if ((*g)(Vec2(0.5, 0.0)) != k + 0.5) FAIL_CHECK("wrong value for expression " << k);
    }
  });
  tc.join();
}
