#include "cellfly/verify/campaign/campaign_row.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace cellfly::verify {

namespace {

constexpr std::size_t kColumnsWithoutOutage = 13;
constexpr std::size_t kColumns = 17;

std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return {buf, r.ptr};
}

std::string optional_number(const std::optional<double>& v) { return v ? shortest(*v) : std::string(); }

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

template <class T>
T parse_integer(const std::string& s, const char* what) {
  T v{};
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) {
    throw std::invalid_argument(std::string("bad ") + what + " \"" + s + "\"");
  }
  return v;
}

double parse_double(const std::string& s, const char* what) {
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) {
    throw std::invalid_argument(std::string("bad ") + what + " \"" + s + "\"");
  }
  return v;
}

std::optional<double> parse_optional(const std::string& s, const char* what) {
  if (s.empty()) return std::nullopt;
  return parse_double(s, what);
}

}  // namespace

bool CampaignRow::same_result(const CampaignRow& o) const {
  return std::tie(instance, seed, stations, layout, method, status, feasible, length, certified_gap, iterations,
                  sequences, outage_max_limit_s, outage_total_limit_s, outage_max_s, outage_total_s) ==
         std::tie(o.instance, o.seed, o.stations, o.layout, o.method, o.status, o.feasible, o.length, o.certified_gap,
                  o.iterations, o.sequences, o.outage_max_limit_s, o.outage_total_limit_s, o.outage_max_s,
                  o.outage_total_s);
}

const std::string& campaign_csv_columns_without_outage() {
  static const std::string columns =
      "instance,seed,L,layout,method,status,feasible,length,gap,certified_gap,iterations,sequences,time_s";
  return columns;
}

const std::string& campaign_csv_columns() {
  static const std::string columns =
      "instance,seed,L,layout,method,status,feasible,length,gap,certified_gap,iterations,sequences,"
      "outage_max_limit_s,outage_total_limit_s,outage_max_s,outage_total_s,time_s";
  return columns;
}

std::string to_csv_line(const CampaignRow& r) {
  std::ostringstream os;
  os << r.instance << ',' << r.seed << ',' << r.stations << ',' << r.layout << ',' << r.method << ',' << r.status << ','
     << (r.feasible ? (*r.feasible ? "1" : "0") : "") << ',' << optional_number(r.length) << ','
     << optional_number(r.gap) << ',' << optional_number(r.certified_gap) << ',' << r.iterations << ',' << r.sequences
     << ',' << optional_number(r.outage_max_limit_s) << ',' << optional_number(r.outage_total_limit_s) << ','
     << optional_number(r.outage_max_s) << ',' << optional_number(r.outage_total_s) << ',' << shortest(r.time_s);
  return os.str();
}

CampaignRow parse_csv_line(const std::string& line) {
  const std::vector<std::string> f = split(line);
  if (f.size() != kColumns && f.size() != kColumnsWithoutOutage) {
    throw std::invalid_argument("expected " + std::to_string(kColumns) + " fields, found " + std::to_string(f.size()));
  }
  CampaignRow r;
  r.instance = parse_integer<std::size_t>(f[0], "instance");
  r.seed = parse_integer<std::uint64_t>(f[1], "seed");
  r.stations = parse_integer<std::size_t>(f[2], "L");
  r.layout = f[3];
  r.method = f[4];
  r.status = f[5];
  if (f[6] == "1") {
    r.feasible = true;
  } else if (f[6] == "0") {
    r.feasible = false;
  } else if (!f[6].empty()) {
    throw std::invalid_argument("bad feasible \"" + f[6] + "\"");
  }
  r.length = parse_optional(f[7], "length");
  r.gap = parse_optional(f[8], "gap");
  r.certified_gap = parse_optional(f[9], "certified_gap");
  r.iterations = parse_integer<long>(f[10], "iterations");
  r.sequences = parse_integer<long>(f[11], "sequences");
  if (f.size() == kColumns) {
    r.outage_max_limit_s = parse_optional(f[12], "outage_max_limit_s");
    r.outage_total_limit_s = parse_optional(f[13], "outage_total_limit_s");
    r.outage_max_s = parse_optional(f[14], "outage_max_s");
    r.outage_total_s = parse_optional(f[15], "outage_total_s");
  }
  r.time_s = parse_double(f.back(), "time_s");
  if (r.method.empty()) throw std::invalid_argument("empty method");
  return r;
}

CampaignCsv read_campaign_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  CampaignCsv csv;
  bool columns_seen = false;
  std::size_t start = 0;
  std::size_t line_number = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    ++line_number;
    if (end == std::string::npos) {
      csv.truncated_tail = true;  // no newline: a writer stopped mid-line
      break;
    }
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    if (line.empty()) continue;
    if (line[0] == '#') {
      csv.comments.push_back(line.substr(line.size() > 1 && line[1] == ' ' ? 2 : 1));
      continue;
    }
    if (!columns_seen) {
      if (line != campaign_csv_columns() && line != campaign_csv_columns_without_outage())
        throw std::runtime_error(path + ": not a campaign results file (columns differ)");
      columns_seen = true;
      continue;
    }
    try {
      csv.rows.push_back(parse_csv_line(line));
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": " + e.what());
    }
  }
  if (!columns_seen && !csv.rows.empty()) throw std::runtime_error(path + ": no column line");
  return csv;
}

void sort_rows(std::vector<CampaignRow>& rows, const std::vector<std::string>& order) {
  auto position = [&](const std::string& m) {
    const auto it = std::find(order.begin(), order.end(), m);
    return static_cast<std::size_t>(it - order.begin());
  };
  std::stable_sort(rows.begin(), rows.end(), [&](const CampaignRow& a, const CampaignRow& b) {
    return std::make_tuple(a.instance, position(a.method), a.method) <
           std::make_tuple(b.instance, position(b.method), b.method);
  });
}

const std::vector<std::string>& global_optimum_methods() {
  static const std::vector<std::string> names{"global", "visibility"};
  return names;
}

const std::vector<std::string>& outage_methods() {
  static const std::vector<std::string> names{"outage", "outage-dp"};
  return names;
}

namespace {

bool planned_within_outage_limits(const CampaignRow& r) {
  const auto& names = outage_methods();
  return (r.outage_max_limit_s || r.outage_total_limit_s) &&
         std::find(names.begin(), names.end(), r.method) != names.end();
}

}  // namespace

void fill_gaps(std::vector<CampaignRow>& rows) {
  const auto& refs = global_optimum_methods();
  std::map<std::size_t, double> best;
  std::map<std::size_t, double> best_outage;
  for (const CampaignRow& r : rows) {
    if (!r.length || r.feasible != true) continue;
    if (planned_within_outage_limits(r)) {
      if (r.method == outage_methods().front()) best_outage[r.instance] = *r.length;
      continue;
    }
    if (std::find(refs.begin(), refs.end(), r.method) == refs.end()) continue;
    const auto [it, inserted] = best.emplace(r.instance, *r.length);
    if (!inserted) it->second = std::min(it->second, *r.length);
  }
  for (CampaignRow& r : rows) {
    r.gap.reset();
    const std::map<std::size_t, double>& reference = planned_within_outage_limits(r) ? best_outage : best;
    const auto it = reference.find(r.instance);
    if (it == reference.end() || !r.length || r.feasible != true) continue;
    const double ref = it->second;
    if (ref > 0.0) {
      r.gap = (*r.length - ref) / ref;
    } else if (*r.length == ref) {
      r.gap = 0.0;
    }
  }
}

}  // namespace cellfly::verify
