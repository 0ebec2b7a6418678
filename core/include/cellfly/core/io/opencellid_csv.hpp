#pragma once

#include <cstdint>
#include <string>

#include "cellfly/core/scenario.hpp"

namespace cellfly::core {

/// How a planar network is written as an OpenCelliD cell export.
struct OpenCellidCsvOptions {
  Vec2 origin{0.0, 0.0};      ///< [lon, lat] of the planar origin (0, 0)
  std::uint32_t sectors = 1;  ///< cells per station, at its position (the sectors of a site)
  std::uint32_t mcc = 1;      ///< 001: the ITU test network
  std::uint32_t net = 1;
  bool header = true;
};

/// The stations of a planar scenario as OpenCelliD rows (radio LTE, range = the station's radius
/// rounded, 6 decimals of lon/lat as the export writes them): the planar points are metres of a
/// GeodeticProjection centred at `origin`. Cell ids are station * sectors + k; area 1.
std::string opencellid_csv(const Scenario& planar, const OpenCellidCsvOptions& options);

/// `text` compressed as one gzip member (zlib's deflate, level 6).
std::string gzip_compress(const std::string& text);

}  // namespace cellfly::core
