#include "cellfly/core/method_parameters.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "cellfly/core/method_description.hpp"
#include "cellfly/core/text/nearest_name.hpp"

namespace cellfly::core {

namespace {

std::string number_text(double x) {
  std::ostringstream os;
  os << std::setprecision(12) << x;
  return os.str();
}

const char* kind_word(ParameterKind kind) {
  switch (kind) {
    case ParameterKind::Real: return "a number";
    case ParameterKind::Count: return "a whole number";
    case ParameterKind::Switch: return "on or off (true or false)";
    case ParameterKind::Choice: return "one of the listed words";
  }
  return "";
}

const ParameterSpec& spec_of(std::string_view name) {
  if (const ParameterSpec* s = find_parameter(name)) return *s;
  std::vector<std::string> names;
  for (const ParameterSpec& p : all_parameters()) names.push_back(p.name);
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown method parameter \"" + std::string(name) + "\"" +
                              did_you_mean_text(name, names) + " (known: " + known + ")");
}

}  // namespace

ParameterSpec ParameterSpec::real(std::string name, double default_value, std::string help) {
  ParameterSpec p;
  p.name = std::move(name);
  p.kind = ParameterKind::Real;
  p.default_value = default_value;
  p.help = std::move(help);
  return p;
}

ParameterSpec ParameterSpec::count(std::string name, long long default_value, std::string help) {
  ParameterSpec p = real(std::move(name), 0.0, std::move(help));
  p.kind = ParameterKind::Count;
  p.default_value = default_value;
  return p;
}

ParameterSpec ParameterSpec::on_off(std::string name, bool default_value, std::string help) {
  ParameterSpec p = real(std::move(name), 0.0, std::move(help));
  p.kind = ParameterKind::Switch;
  p.default_value = default_value;
  return p;
}

ParameterSpec ParameterSpec::choice(std::string name, std::string default_value, std::vector<std::string> choices,
                                    std::string help) {
  ParameterSpec p = real(std::move(name), 0.0, std::move(help));
  p.kind = ParameterKind::Choice;
  p.default_value = std::move(default_value);
  p.choices = std::move(choices);
  return p;
}

ParameterSpec& ParameterSpec::above(double x) {
  lower = x;
  lower_open = true;
  return *this;
}

ParameterSpec& ParameterSpec::at_least(double x) {
  lower = x;
  lower_open = false;
  return *this;
}

ParameterSpec& ParameterSpec::at_most(double x) {
  upper = x;
  return *this;
}

ParameterSpec& ParameterSpec::with_flag(std::string cli_flag_without_dashes) {
  flag = std::move(cli_flag_without_dashes);
  return *this;
}

std::string ParameterSpec::cli_flag() const {
  if (!flag.empty()) return "--" + flag;
  std::string f = name;
  for (char& c : f) c = c == '_' ? '-' : c;
  return "--" + f;
}

std::string ParameterSpec::range_text() const {
  switch (kind) {
    case ParameterKind::Switch: return "on or off";
    case ParameterKind::Choice: {
      std::string s;
      for (std::size_t i = 0; i < choices.size(); ++i) {
        s += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
      }
      return s;
    }
    case ParameterKind::Real:
    case ParameterKind::Count: {
      const bool has_lower = std::isfinite(lower);
      const bool has_upper = std::isfinite(upper);
      const std::string low = (lower_open ? "> " : ">= ") + number_text(lower);
      if (has_lower && has_upper) return low + " and <= " + number_text(upper);
      if (has_lower) return low;
      if (has_upper) return "<= " + number_text(upper);
      return "any";
    }
  }
  return "";
}

void ParameterSpec::check(const ParameterValue& value, std::string_view label) const {
  const std::string who = label.empty() ? name : std::string(label);
  const auto fail = [&](const std::string& got) {
    throw std::invalid_argument(who + " must be " +
                                (kind == ParameterKind::Real || kind == ParameterKind::Count
                                     ? std::string(kind_word(kind)) + " " + range_text()
                                 : kind == ParameterKind::Choice ? range_text()
                                                                 : std::string(kind_word(kind))) +
                                ", got " + got);
  };
  switch (kind) {
    case ParameterKind::Switch:
      if (!std::holds_alternative<bool>(value)) fail(to_string(value));
      return;
    case ParameterKind::Choice: {
      const auto* word = std::get_if<std::string>(&value);
      if (word == nullptr) fail(to_string(value));
      for (const std::string& c : choices) {
        if (c == *word) return;
      }
      fail("\"" + *word + "\"" + did_you_mean_text(*word, choices));
      return;
    }
    case ParameterKind::Count: {
      const auto* n = std::get_if<long long>(&value);
      if (n == nullptr) fail(to_string(value));
      const auto x = static_cast<double>(*n);
      if (x < lower || x > upper) fail(to_string(value));
      return;
    }
    case ParameterKind::Real: {
      double x = 0.0;
      if (const auto* d = std::get_if<double>(&value)) {
        x = *d;
      } else if (const auto* n = std::get_if<long long>(&value)) {
        x = static_cast<double>(*n);
      } else {
        fail(to_string(value));
      }
      if (!std::isfinite(x) || x < lower || x > upper || (lower_open && x == lower)) fail(to_string(value));
      return;
    }
  }
}

ParameterValue ParameterSpec::parse(std::string_view text, std::string_view label) const {
  const std::string s(text);
  ParameterValue v = s;
  switch (kind) {
    case ParameterKind::Switch:
      if (s == "true" || s == "on" || s == "1") v = true;
      if (s == "false" || s == "off" || s == "0") v = false;
      break;
    case ParameterKind::Choice: break;
    case ParameterKind::Count: {
      errno = 0;
      char* end = nullptr;
      const long long n = std::strtoll(s.c_str(), &end, 10);
      if (!s.empty() && end == s.c_str() + s.size() && errno == 0) v = n;
      break;
    }
    case ParameterKind::Real: {
      errno = 0;
      char* end = nullptr;
      const double x = std::strtod(s.c_str(), &end);
      if (!s.empty() && end == s.c_str() + s.size() && errno == 0) v = x;
      break;
    }
  }
  if (std::holds_alternative<std::string>(v) && kind != ParameterKind::Choice) {
    throw std::invalid_argument((label.empty() ? name : std::string(label)) + " must be " + kind_word(kind) +
                                (kind == ParameterKind::Switch ? "" : " " + range_text()) + ", got \"" + s + "\"");
  }
  check(v, label);
  return v;
}

std::string to_string(const ParameterValue& value) {
  if (const auto* b = std::get_if<bool>(&value)) return *b ? "on" : "off";
  if (const auto* n = std::get_if<long long>(&value)) return std::to_string(*n);
  if (const auto* d = std::get_if<double>(&value)) return number_text(*d);
  return std::get<std::string>(value);
}

void MethodParameters::set(std::string_view name, ParameterValue value) {
  const ParameterSpec& spec = spec_of(name);
  // A whole number where a real one is expected is that real number.
  if (spec.kind == ParameterKind::Real) {
    if (const auto* n = std::get_if<long long>(&value)) value = static_cast<double>(*n);
  }
  spec.check(value);
  values_.insert_or_assign(std::string(name), std::move(value));
}

void MethodParameters::set_text(std::string_view name, std::string_view text) {
  const ParameterSpec& spec = spec_of(name);
  values_.insert_or_assign(std::string(name), spec.parse(text));
}

bool MethodParameters::given(std::string_view name) const { return values_.find(name) != values_.end(); }

const ParameterValue& MethodParameters::value(std::string_view name) const {
  const auto it = values_.find(name);
  return it != values_.end() ? it->second : spec_of(name).default_value;
}

double MethodParameters::real(std::string_view name) const { return std::get<double>(value(name)); }
long long MethodParameters::count(std::string_view name) const { return std::get<long long>(value(name)); }
bool MethodParameters::enabled(std::string_view name) const { return std::get<bool>(value(name)); }
const std::string& MethodParameters::choice(std::string_view name) const { return std::get<std::string>(value(name)); }

std::vector<std::string> MethodParameters::given_names() const {
  std::vector<std::string> names;
  for (const auto& [n, v] : values_) names.push_back(n);
  return names;
}

}  // namespace cellfly::core
