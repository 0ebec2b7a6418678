#include "opencellid_row.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

namespace cellfly::core {

const std::string_view kOpenCellidHeader =
    "radio,mcc,net,area,cell,unit,lon,lat,range,samples,changeable,created,updated,averageSignal";

namespace {

constexpr std::size_t kColumns = 14;
constexpr std::array<std::string_view, kColumns> kNames{"radio",      "mcc",     "net",     "area",         "cell",
                                                        "unit",       "lon",     "lat",     "range",        "samples",
                                                        "changeable", "created", "updated", "averageSignal"};

std::string quoted(std::string_view field) {
  std::string out = "\"";
  for (const char c : field.substr(0, 40)) {
    out += static_cast<unsigned char>(c) < 0x20 || c == 0x7f ? '?' : c;
  }
  return out + (field.size() > 40 ? "...\"" : "\"");
}

template <class Int>
bool parse_integer(std::string_view text, Int& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size() && !text.empty();
}

bool parse_double(std::string_view text, double& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size() && !text.empty() && std::isfinite(value);
}

// The fields of a row; false when there are not exactly kColumns.
bool split(std::string_view line, std::array<std::string_view, kColumns>& fields, std::size_t& count) {
  count = 0;
  std::size_t from = 0;
  for (;;) {
    const std::size_t comma = line.find(',', from);
    const std::string_view field =
        line.substr(from, comma == std::string_view::npos ? line.size() - from : comma - from);
    if (count < kColumns) fields[count] = field;
    ++count;
    if (comma == std::string_view::npos) break;
    from = comma + 1;
  }
  return count == kColumns;
}

template <class Int>
std::string integer_field(const std::array<std::string_view, kColumns>& f, std::size_t i, Int& value,
                          bool may_be_empty = false) {
  if (may_be_empty && f[i].empty()) return "";
  if (!parse_integer(f[i], value)) {
    return std::string(kNames[i]) + " " + quoted(f[i]) +
           (std::numeric_limits<Int>::is_signed ? " is not an integer" : " is not a non-negative integer");
  }
  return "";
}

}  // namespace

bool is_opencellid_header(std::string_view line) {
  if (line.size() < 5) return false;
  const std::string_view first = line.substr(0, line.find(','));
  if (first.size() != 5) return false;
  for (std::size_t i = 0; i < 5; ++i) {
    if (std::tolower(static_cast<unsigned char>(first[i])) != "radio"[i]) return false;
  }
  return true;
}

std::string parse_cell_row(std::string_view line, CellRow& row) {
  std::array<std::string_view, kColumns> f;
  std::size_t count = 0;
  if (!split(line, f, count)) return std::to_string(count) + " fields, expected 14";
  const std::optional<Radio> radio = parse_radio(f[0]);
  if (!radio) return "radio " + quoted(f[0]) + " is not one of GSM, UMTS, CDMA, LTE, NR";
  row.radio = *radio;
  std::uint32_t u32 = 0;
  std::int64_t i64 = 0;
  std::string e;
  if (!(e = integer_field(f, 1, row.mcc)).empty()) return e;
  if (!(e = integer_field(f, 2, row.net)).empty()) return e;
  if (!(e = integer_field(f, 3, row.area)).empty()) return e;
  if (!(e = integer_field(f, 4, row.cell)).empty()) return e;
  if (!(e = integer_field(f, 5, i64, true)).empty()) return e;
  double lon = 0.0;
  double lat = 0.0;
  if (!parse_double(f[6], lon)) return "lon " + quoted(f[6]) + " is not a finite number";
  if (!parse_double(f[7], lat)) return "lat " + quoted(f[7]) + " is not a finite number";
  if (std::abs(lon) > 180.0) return "lon " + quoted(f[6]) + " is out of range [-180, 180]";
  if (!(std::abs(lat) < 90.0)) return "lat " + quoted(f[7]) + " is out of range (-90, 90)";
  row.lonlat = {lon, lat};
  if (!(e = integer_field(f, 8, row.range)).empty()) return e;
  if (!(e = integer_field(f, 9, u32)).empty()) return e;
  if (!(e = integer_field(f, 10, u32)).empty()) return e;
  if (u32 > 1) return "changeable " + quoted(f[10]) + " is not 0 or 1";
  if (!(e = integer_field(f, 11, i64)).empty()) return e;
  if (!(e = integer_field(f, 12, i64)).empty()) return e;
  if (!(e = integer_field(f, 13, i64, true)).empty()) return e;
  return "";
}

}  // namespace cellfly::core
