#pragma once

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <cstdint>
#include <sstream>
#include <string>
#include <utility>

namespace cellfly::testing {

/// A generator of integers uniform in [lo, hi) whatever rapidcheck's current size (inRange
/// alone scales its range with the size, so early cases are all small).
template <typename T>
rc::Gen<T> uniform_in(T lo, T hi) {
  return rc::gen::resize(100, rc::gen::inRange<T>(lo, hi));
}

/// Runs a rapidcheck property with a fixed seed and case count, so a run is reproducible and
/// its cost bounded; failures (with the shrunk counterexample) become a gtest failure.
template <typename Testable>
void check_seeded(Testable&& property, std::uint64_t seed, int cases) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  rc::detail::TestMetadata metadata;
  metadata.id = std::string(info->test_suite_name()) + "/" + info->name();
  metadata.description = info->name();
  rc::detail::TestParams params = rc::detail::configuration().testParams;
  params.seed = seed;
  params.maxSuccess = cases;
  const auto result = rc::detail::checkTestable(std::forward<Testable>(property), metadata, params);
  if (!result.template is<rc::detail::SuccessResult>()) {
    std::ostringstream ss;
    rc::detail::printResultMessage(result, ss);
    FAIL() << ss.str();
  }
}

}  // namespace cellfly::testing
