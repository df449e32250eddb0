#include "post/expression.hpp"

#include <atomic>
#include <cmath>
#include <mutex>
#include <numbers>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include <muParser.h>

namespace pum {

namespace {

// mu::Parser::Eval is not re-entrant (it evaluates on a stack held by the parser, reading the
// variables through pointers), so every thread evaluates its own parser, bound to its own x, y.
struct CompiledParser {
  double x = 0.0;
  double y = 0.0;
  mu::Parser parser;
};

/// A parser for `text` bound to `compiled`'s x and y. Evaluates once at (0, 0) so that muparser
/// parses the text now: it defers parsing to the first Eval.
void set_up(CompiledParser& compiled, const std::string& text) {
  mu::Parser& p = compiled.parser;
  p.DefineVar("x", &compiled.x);
  p.DefineVar("y", &compiled.y);
  // muparser 2.3.3 defines _pi as 3.141592653589 (12 digits): redefine it, and _e, to the double.
  p.DefineConst("_pi", std::numbers::pi);
  p.DefineConst("_e", std::numbers::e);
  p.DefineConst("pi", std::numbers::pi);
  p.DefineConst("e", std::numbers::e);
  p.SetExpr(text);
  (void)p.Eval();
}

// Ids of the expressions alive, so that a thread can drop the parsers of expressions that are
// gone once its cache grows (a study compiles new expressions for each run; pool threads stay).
std::mutex live_mutex;
std::unordered_set<unsigned long>& live_ids() {
  // Never destroyed: an expression held by a static object may die after this function's statics.
  static auto* ids = new std::unordered_set<unsigned long>;
  return *ids;
}
std::atomic<unsigned long> next_id{1};

using ParserCache = std::unordered_map<unsigned long, std::unique_ptr<CompiledParser>>;
thread_local ParserCache parser_cache;
constexpr std::size_t cache_purge_size = 64;

void purge_dead(ParserCache& cache) {
  const std::lock_guard<std::mutex> lock(live_mutex);
  for (auto it = cache.begin(); it != cache.end();) {
    if (live_ids().count(it->first) == 0) it = cache.erase(it);
    else ++it;
  }
}

std::string point_text(const Vec2& x) {
  std::ostringstream out;
  out.precision(17);
  out << "(" << x.x() << ", " << x.y() << ")";
  return out.str();
}

}  // namespace

ExpressionError::ExpressionError(const std::string& message, std::string expression_text, int error_position)
    : InputError("", message), text(std::move(expression_text)), position(error_position) {}

Expression::Expression(std::string text) : text_(std::move(text)), id_(next_id.fetch_add(1)) {}

// Other threads' parsers of this expression go at their next purge; this thread's too (the
// thread_local cache may already be gone when a static expression dies).
Expression::~Expression() {
  const std::lock_guard<std::mutex> lock(live_mutex);
  live_ids().erase(id_);
}

std::shared_ptr<const Expression> Expression::compile(const std::string& text) {
  if (text.find_first_not_of(" \t\n\r") == std::string::npos)
    throw ExpressionError("empty expression", text, 0);
  auto compiled = std::make_unique<CompiledParser>();
  try {
    set_up(*compiled, text);
  } catch (const mu::Parser::exception_type& e) {
    throw ExpressionError(e.GetMsg(), text, e.GetPos());
  }
  std::shared_ptr<const Expression> expression(new Expression(text));
  {
    const std::lock_guard<std::mutex> lock(live_mutex);
    live_ids().insert(expression->id_);
  }
  parser_cache.emplace(expression->id_, std::move(compiled));
  return expression;
}

double Expression::operator()(const Vec2& x) const {
  auto it = parser_cache.find(id_);
  if (it == parser_cache.end()) {
    if (parser_cache.size() >= cache_purge_size) purge_dead(parser_cache);
    auto compiled = std::make_unique<CompiledParser>();
    set_up(*compiled, text_);  // compiled once already: cannot fail
    it = parser_cache.emplace(id_, std::move(compiled)).first;
  }
  CompiledParser& c = *it->second;
  c.x = x.x();
  c.y = x.y();
  double value = 0.0;
  try {
    value = c.parser.Eval();
  } catch (const mu::Parser::exception_type& e) {
    throw ExpressionError("\"" + text_ + "\" at " + point_text(x) + ": " + e.GetMsg(), text_, e.GetPos());
  }
  if (!std::isfinite(value))
    throw ExpressionError("\"" + text_ + "\" is " + (std::isnan(value) ? "NaN" : "not finite") + " at " +
                              point_text(x),
                          text_, -1);
  return value;
}

}  // namespace pum
