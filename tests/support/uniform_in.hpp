#pragma once

#include <rapidcheck.h>

namespace cellfly::testing {

/// A generator of integers uniform in [lo, hi) whatever rapidcheck's current size (inRange
/// alone scales its range with the size, so early cases are all small).
template <typename T>
rc::Gen<T> uniform_in(T lo, T hi) {
  return rc::gen::resize(100, rc::gen::inRange<T>(lo, hi));
}

}  // namespace cellfly::testing
