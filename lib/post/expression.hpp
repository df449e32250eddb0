#pragma once
// User expressions of x and y (sources, boundary data) compiled once with muparser (Debian's
// libmuparser-dev), so that problem files can pose problems that have no exact solution. The
// text stays with the expression only so that io can echo it; numerics call operator().
#include <memory>
#include <string>

#include "core/errors.hpp"
#include "core/types.hpp"

namespace pum {

/// An expression that does not compile, or whose value is not finite where it is evaluated.
/// Both are the user's input (exit 2), not a numerical failure of pum. `position` is muparser's
/// 0-based character position of the error (−1: not known).
class ExpressionError : public InputError {
 public:
  ExpressionError(const std::string& message, std::string text, int position);
  std::string text;
  int position;
};

/// f(x, y) in muparser syntax: + − * / ^, the usual functions (sin, cos, exp, sqrt, ...), the
/// variables x, y and the constants _pi, _e (and pi, e).
class Expression {
 public:
  /// Compiles `text`. Throws ExpressionError (muparser's message and position) for a syntax
  /// error, an unknown variable or function, or an empty text.
  static std::shared_ptr<const Expression> compile(const std::string& text);

  /// The value at x. Thread-safe (each thread evaluates its own copy of the compiled parser).
  /// Throws ExpressionError when the value is NaN or ±inf, naming the point.
  double operator()(const Vec2& x) const;

  const std::string& text() const { return text_; }
  ~Expression();

 private:
  explicit Expression(std::string text);
  std::string text_;
  unsigned long id_;  // identifies this expression in the per-thread parser cache
};

}  // namespace pum
