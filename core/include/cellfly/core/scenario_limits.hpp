#pragma once

#include <cstddef>

namespace cellfly::core {

/// What the scenario loader accepts (docs/errors.md). Beyond these a file is rejected with a
/// ScenarioError: such values are typing mistakes or would exhaust memory or precision.
inline constexpr double kMaxCoordinate = 1e9;                 ///< |x|, |y| of any point, m
inline constexpr double kMinRadius = 1e-3;                    ///< coverage radius, m (tolerances are 1e-9 m)
inline constexpr double kMaxRadius = 1e9;                     ///< coverage radius, m
inline constexpr double kMaxDecibels = 1000.0;                ///< |snr_ref_db|, |snr_min_db|
inline constexpr std::size_t kMaxStations = 1'000'000;        ///< stations in one scenario
inline constexpr std::size_t kMaxScenarioBytes = 256u << 20;  ///< size of a scenario file
inline constexpr std::size_t kMaxQueries = 1'000'000;         ///< start -> goal pairs in one file

}  // namespace cellfly::core
