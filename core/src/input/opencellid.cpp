#include "cellfly/core/input/opencellid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <charconv>

#include "cellfly/core/scenario_error.hpp"
#include "compressed_text_file.hpp"
#include "flat_index_set.hpp"
#include "opencellid_row.hpp"
#include "site_merger.hpp"

namespace cellfly::core {

namespace {

constexpr std::array<std::string_view, 5> kRadioNames{"GSM", "UMTS", "CDMA", "LTE", "NR"};

// A cell's identity in the export: (radio, mcc, net, area, cell) is unique there.
struct CellKey {
  Radio radio;
  std::uint32_t mcc, net, area;
  std::uint64_t cell;
  bool operator==(const CellKey&) const = default;
};
std::uint64_t hash_of(const CellKey& k) {
  std::uint64_t h = static_cast<std::uint64_t>(k.radio);
  for (const std::uint64_t part : {std::uint64_t{k.mcc}, std::uint64_t{k.net}, std::uint64_t{k.area}, k.cell}) {
    h = FlatIndexSet::mix(h ^ part);
  }
  return h;
}

// The kept cells' keys and lines, to find a cell that a later row repeats.
class SeenCells {
 public:
  // The line of an earlier row with this key, or 0 after recording this one.
  std::size_t line_of_earlier(const CellKey& key, std::size_t line) {
    const std::uint64_t h = hash_of(key);
    const std::uint32_t found = set_.find(h, [&](std::uint32_t i) { return keys_[i] == key; });
    if (found != FlatIndexSet::kNone) return lines_[found];
    set_.insert(h, static_cast<std::uint32_t>(keys_.size()));
    keys_.push_back(key);
    lines_.push_back(line);
    return 0;
  }

 private:
  FlatIndexSet set_;
  std::vector<CellKey> keys_;
  std::vector<std::size_t> lines_;
};

CellKey key_of(const CellRow& row) { return {row.radio, row.mcc, row.net, row.area, row.cell}; }

std::string cell_id(const CellRow& row) {
  char buffer[80];
  char* at = buffer;
  const std::string_view radio = to_string(row.radio);
  at = std::copy(radio.begin(), radio.end(), at);
  for (const std::uint64_t part : {std::uint64_t{row.mcc}, std::uint64_t{row.net}, std::uint64_t{row.area}, row.cell}) {
    *at++ = '-';
    at = std::to_chars(at, buffer + sizeof buffer, part).ptr;
  }
  return std::string(buffer, at);
}

bool listed(const auto& values, const auto& value) {
  return values.empty() || std::find(values.begin(), values.end(), value) != values.end();
}

// The first filter that drops `row`, as its counter; nullptr when it is kept.
std::size_t* dropped_by(const CellRow& row, const CellFilter& f, OpenCellidReport& report) {
  if (!listed(f.radios, row.radio)) return &report.filtered_radio;
  if (!listed(f.mcc, row.mcc)) return &report.filtered_mcc;
  if (!listed(f.net, row.net)) return &report.filtered_net;
  if (f.bbox && !f.bbox->contains(row.lonlat)) return &report.filtered_bbox;
  if (f.require_range && row.range == 0) return &report.filtered_range;
  return nullptr;
}

// A row that is not a valid cell: counted and quoted, or under strict an error.
void malformed(OpenCellidReport& report, const std::string& source, std::size_t line, const std::string& what,
               bool strict) {
  const std::string text = "line " + std::to_string(line) + ": " + what;
  if (strict) throw ScenarioError(source + ": " + text + " (--strict: malformed rows are errors)");
  ++report.malformed;
  if (report.bad_rows.size() < kMaxListedBadRows) report.bad_rows.push_back(text);
}

void check_header(std::string_view line, const std::string& source) {
  if (line == kOpenCellidHeader) return;
  std::string shown(line.substr(0, 200));
  for (char& c : shown) {
    if (static_cast<unsigned char>(c) < 0x20) c = '?';
  }
  throw ScenarioError(source + ": line 1: the header \"" + shown + "\" is not OpenCelliD's cell export (expected \"" +
                      std::string(kOpenCellidHeader) + "\")");
}

}  // namespace

std::string_view to_string(Radio r) { return kRadioNames[static_cast<std::size_t>(r)]; }

std::optional<Radio> parse_radio(std::string_view name) {
  for (std::size_t i = 0; i < kRadioNames.size(); ++i) {
    if (name == kRadioNames[i]) return static_cast<Radio>(i);
  }
  return std::nullopt;
}

bool LonLatBox::contains(Vec2 p) const {
  if (p.y() < lat0 || p.y() > lat1) return false;
  return lon0 <= lon1 ? p.x() >= lon0 && p.x() <= lon1 : p.x() >= lon0 || p.x() <= lon1;
}

CellNetwork read_opencellid(const std::filesystem::path& path, const OpenCellidOptions& options) {
  const std::string source = path.string();
  if (!(options.merge_distance_m >= 0.0 && options.merge_distance_m <= kMaxMergeDistance)) {
    throw ScenarioError("the merge distance must be 0 to 1000 m");
  }
  CompressedTextFile file(path);
  CellNetwork out;
  OpenCellidReport& report = out.report;
  report.compressed = file.compressed();
  SiteMerger merger(options.merge_distance_m);
  SeenCells seen;
  std::string_view line;
  std::size_t number = 0;
  CellRow row;
  while (file.next_line(line)) {
    ++number;
    if (number == 1 && line.starts_with("\xEF\xBB\xBF")) line.remove_prefix(3);  // a UTF-8 byte order mark
    if (number == 1 && is_opencellid_header(line)) {
      check_header(line, source);
      report.header = true;
      continue;
    }
    if (line.find_first_not_of(" \t") == std::string_view::npos) continue;
    ++report.rows;
    if (const std::string what = parse_cell_row(line, row); !what.empty()) {
      malformed(report, source, number, what, options.strict);
      continue;
    }
    if (std::size_t* counter = dropped_by(row, options.filter, report)) {
      ++*counter;
      continue;
    }
    if (const std::size_t earlier = seen.line_of_earlier(key_of(row), number); earlier != 0) {
      malformed(report, source, number, "cell " + cell_id(row) + " repeats line " + std::to_string(earlier),
                options.strict);
      continue;
    }
    ++report.kept;
    merger.add(cell_id(row), row.lonlat, row.range);
  }
  out.sites = merger.take_sites();
  report.merged = report.kept - out.sites.size();
  return out;
}

std::string report_text(const OpenCellidReport& r) {
  std::ostringstream os;
  os << "rows read: " << r.rows << (r.header ? " (after the header line)" : " (no header line)")
     << (r.compressed ? ", gzip" : "") << "\n";
  os << "malformed: " << r.malformed << "\n";
  for (const std::string& bad : r.bad_rows) os << "  " << bad << "\n";
  if (r.malformed > r.bad_rows.size()) os << "  ... and " << r.malformed - r.bad_rows.size() << " more\n";
  os << "filtered out: " << r.filtered_radio << " by radio, " << r.filtered_mcc << " by mcc, " << r.filtered_net
     << " by net, " << r.filtered_bbox << " by bbox";
  if (r.filtered_range > 0) os << ", " << r.filtered_range << " with range 0";
  os << "\n";
  os << "kept: " << r.kept << " cells -> " << r.kept - r.merged << " stations (" << r.merged
     << " co-located cells merged)\n";
  return os.str();
}

}  // namespace cellfly::core
