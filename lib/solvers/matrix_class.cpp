#include "solvers/matrix_class.hpp"

namespace pum {

std::string to_string(MatrixClass cls) {
  switch (cls) {
    case MatrixClass::spd: return "spd";
    case MatrixClass::symmetric_indefinite: return "symmetric_indefinite";
    case MatrixClass::complex_symmetric: return "complex_symmetric";
    case MatrixClass::general: return "general";
  }
  return "unknown";
}

}  // namespace pum
