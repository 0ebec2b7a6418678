#include "cellfly/verify/sequence_solution.hpp"

#include <algorithm>
#include <cmath>

namespace cellfly::verify {

double relative_difference(double a, double b) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-300});
}

}  // namespace cellfly::verify
