#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cellfly/geometry/vec2.hpp"

namespace cellfly::core {

using geometry::Vec2;

/// The radio technologies of OpenCelliD's `radio` column.
enum class Radio { Gsm, Umts, Cdma, Lte, Nr };
[[nodiscard]] std::string_view to_string(Radio r);
/// "GSM", "UMTS", "CDMA", "LTE", "NR" exactly as OpenCelliD writes them; nothing otherwise.
[[nodiscard]] std::optional<Radio> parse_radio(std::string_view name);

/// A longitude/latitude box, degrees. lon0 > lon1 is a box across the antimeridian.
struct LonLatBox {
  double lon0 = -180.0;
  double lat0 = -90.0;
  double lon1 = 180.0;
  double lat1 = 90.0;
  [[nodiscard]] bool contains(Vec2 lonlat) const;
};

/// Which cells of the export to keep: an empty list keeps every value.
struct CellFilter {
  std::vector<Radio> radios;
  std::vector<std::uint32_t> mcc;
  std::vector<std::uint32_t> net;
  std::optional<LonLatBox> bbox;
  /// Drop cells whose `range` is 0 (for a coverage radius taken from `range`).
  bool require_range = false;
};

struct OpenCellidOptions {
  CellFilter filter;
  /// Cells at most this far apart (great-circle metres) are one site: the sectors of a tower.
  /// 0 merges identical positions only.
  double merge_distance_m = 50.0;
  /// A malformed row is an error (ScenarioError) instead of a counted, skipped row.
  bool strict = false;
};

inline constexpr double kMaxMergeDistance = 1000.0;  ///< m, the largest merge_distance_m
inline constexpr std::size_t kMaxListedBadRows = 5;  ///< malformed rows quoted in the report

/// One station of the imported network: a cell, or the co-located cells merged into it.
struct CellSite {
  std::string id;         ///< the first cell's RADIO-MCC-NET-AREA-CELL, e.g. "LTE-262-1-4711-12345"
  Vec2 lonlat{0.0, 0.0};  ///< the mean position of its cells, degrees
  std::uint32_t cells = 1;
  std::uint32_t max_range_m = 0;  ///< the largest `range` of its cells (an observed extent)
};

/// What the reader did with the file's rows.
struct OpenCellidReport {
  bool compressed = false;  ///< gzip
  bool header = false;      ///< the first line was the column names
  std::size_t rows = 0;     ///< data rows (not the header, not blank lines)
  std::size_t malformed = 0;
  std::size_t filtered_radio = 0;  ///< valid rows dropped by the radio filter,
  std::size_t filtered_mcc = 0;    ///< then by the mcc filter, ...
  std::size_t filtered_net = 0;
  std::size_t filtered_bbox = 0;
  std::size_t filtered_range = 0;  ///< range 0 under CellFilter::require_range
  std::size_t kept = 0;            ///< cells that passed every filter
  std::size_t merged = 0;          ///< kept cells merged into another cell's site (kept - sites)
  /// "line N: what is wrong" for the first kMaxListedBadRows malformed rows.
  std::vector<std::string> bad_rows;
};

struct CellNetwork {
  std::vector<CellSite> sites;
  OpenCellidReport report;
};

/// Reads an OpenCelliD cell export (radio,mcc,net,area,cell,unit,lon,lat,range,samples,
/// changeable,created,updated,averageSignal), with or without its header line, plain or gzip,
/// keeps the cells that pass `options.filter` and merges co-located ones into sites, in the
/// order of their first cell in the file. A malformed row (wrong number of fields, an unknown
/// radio, a non-numeric field, lon/lat out of range, a cell repeated) is counted and skipped, or
/// under `strict` a ScenarioError "FILE: line N: what". Throws ScenarioError for an unreadable
/// file, corrupt gzip, or a header with other columns.
CellNetwork read_opencellid(const std::filesystem::path& path, const OpenCellidOptions& options = {});

/// The report as a few lines of text, e.g. "rows read: 10\nkept: 6 (...)".
[[nodiscard]] std::string report_text(const OpenCellidReport& report);

}  // namespace cellfly::core
