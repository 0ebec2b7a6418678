#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace cellfly::verify {

/// One (instance, method) result: a line of results.csv.
struct CampaignRow {
  std::size_t instance = 0;
  std::uint64_t seed = 0;
  std::size_t stations = 0;  ///< L
  std::string layout;
  std::string method;
  std::string status;                   ///< core::PlanStatus name, or "limit" / "error"
  std::optional<bool> feasible;         ///< empty when the method failed
  std::optional<double> length;         ///< m, when feasible
  std::optional<double> gap;            ///< (length - best global) / best global
  std::optional<double> certified_gap;  ///< when the method certifies one
  long iterations = 0;
  long sequences = 0;                          ///< sequences evaluated
  double time_s = 0.0;                         ///< wall time of the method on the instance
  std::optional<double> outage_max_limit_s;    ///< the campaign's limit on each outage, s
  std::optional<double> outage_total_limit_s;  ///< the campaign's limit on all outages together, s
  std::optional<double> outage_max_s;          ///< the longest outage of the path (outage methods, feasible)
  std::optional<double> outage_total_s;        ///< all outages of the path together

  /// Every field except time_s (which differs from run to run) and gap (derived).
  [[nodiscard]] bool same_result(const CampaignRow& other) const;
};

/// The column names, comma separated, without a newline.
const std::string& campaign_csv_columns();
/// The columns of results files written before the outage columns: still read (their rows
/// have no outage fields), never written.
const std::string& campaign_csv_columns_without_outage();
/// One CSV line without a newline; numbers in shortest round-trip form, empty for none.
std::string to_csv_line(const CampaignRow& row);
/// Parses a line written by to_csv_line; throws std::invalid_argument on a malformed one.
CampaignRow parse_csv_line(const std::string& line);

struct CampaignCsv {
  std::vector<std::string> comments;  ///< the '#' lines, without the leading "# "
  std::vector<CampaignRow> rows;
  bool truncated_tail = false;  ///< the last line had no newline (a killed writer) and was dropped
};
/// Reads a results file: '#' comment lines, the column line, rows. Throws std::runtime_error
/// naming the file on a wrong column line or a malformed complete row.
CampaignCsv read_campaign_csv(const std::string& path);

/// Sort key: instance, then the method's position in `method_order` (unknown names last,
/// alphabetically).
void sort_rows(std::vector<CampaignRow>& rows, const std::vector<std::string>& method_order);

/// Fills every row's gap from the best feasible length among the rows of the same instance
/// whose method finds the global optimum (global_optimum_methods()); empty when none ran.
/// Rows of the outage methods (outage_methods()) planned under outage limits are measured
/// against the exact outage optimum instead (the `outage` row of the instance).
void fill_gaps(std::vector<CampaignRow>& rows);

/// The methods whose length is the global optimum, the reference of the gap column.
const std::vector<std::string>& global_optimum_methods();

/// The methods that plan within the outage limits; the first is the exact one.
const std::vector<std::string>& outage_methods();

}  // namespace cellfly::verify
