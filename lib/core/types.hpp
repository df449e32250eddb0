#pragma once
// Small types shared by every module.
#include <Eigen/Core>
#include <cstdint>

namespace pum {

using Index = Eigen::Index;
using Vec2 = Eigen::Vector2d;

/// Axis-aligned box [lo, hi] in 2D.
struct Box {
  Vec2 lo{0.0, 0.0};
  Vec2 hi{1.0, 1.0};
  double width() const { return hi.x() - lo.x(); }
  double height() const { return hi.y() - lo.y(); }
  bool contains(const Vec2& p) const {
    return p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y();
  }
};

/// How many derivatives an evaluation must deliver. Asking only for what is needed
/// (deal.II's UpdateFlags) keeps the integration loop cheap.
enum class Derivatives : int { values = 0, gradients = 1, hessians = 2 };

inline bool wants(Derivatives have, Derivatives need) {
  return static_cast<int>(have) >= static_cast<int>(need);
}

}  // namespace pum
