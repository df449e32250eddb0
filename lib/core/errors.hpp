#pragma once
// Error types. Input errors (bad problem files, bad arguments) map to exit code 2;
// numerical failures carry the context needed to diagnose them.
#include <stdexcept>
#include <string>

#include "core/types.hpp"

namespace pum {

/// Base of every error pum throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Invalid user input. `path` is the JSON path (e.g. "pu.order") or the argument name.
class InputError : public Error {
 public:
  InputError(std::string path, const std::string& message)
      : Error(path.empty() ? message : path + ": " + message), path_(std::move(path)) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// A numerical operation that cannot produce a trustworthy result.
class NumericalError : public Error {
 public:
  using Error::Error;
};

/// The local moment matrix of a PU evaluation is singular or ill-conditioned
/// (Fries & Matthies 2004, §4.6), or too few neighbours support the point.
class PartitionOfUnityError : public NumericalError {
 public:
  PartitionOfUnityError(const std::string& message, Vec2 point, Index neighbours, int order,
                        double rcond, double consistency_residual);
  Vec2 point;
  Index neighbours;
  int order;
  double rcond;                 ///< reciprocal condition estimate of M(x); NaN if not formed
  double consistency_residual;  ///< max |Σφ_i p(x_i) − p(x)|; NaN if not computed
};

}  // namespace pum
