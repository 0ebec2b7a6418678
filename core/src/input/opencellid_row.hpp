#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "cellfly/core/input/opencellid.hpp"

namespace cellfly::core {

/// The columns of one OpenCelliD row that the importer uses (the others are checked only).
struct CellRow {
  Radio radio = Radio::Lte;
  std::uint32_t mcc = 0;
  std::uint32_t net = 0;
  std::uint32_t area = 0;
  std::uint64_t cell = 0;
  Vec2 lonlat{0.0, 0.0};
  std::uint32_t range = 0;
};

/// The export's header line, "radio,mcc,...,averageSignal".
extern const std::string_view kOpenCellidHeader;

/// True when `line` is a header (its first field is "radio", in any case).
[[nodiscard]] bool is_opencellid_header(std::string_view line);

/// Parses one data row into `row`; "" when it is valid, else what is wrong, e.g.
/// `lat "91.2" is out of range (-90, 90)`.
[[nodiscard]] std::string parse_cell_row(std::string_view line, CellRow& row);

}  // namespace cellfly::core
