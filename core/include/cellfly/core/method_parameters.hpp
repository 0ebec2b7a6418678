#pragma once

#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace cellfly::core {

/// What a method parameter holds: a real number, a whole number, a switch or one of a few words.
enum class ParameterKind { Real, Count, Switch, Choice };

using ParameterValue = std::variant<bool, long long, double, std::string>;

/// One parameter of a method: its one description, from which the CLI flag, the campaign's
/// `method_options` key, the Python keyword and the table in docs/methods.md all come.
struct ParameterSpec {
  std::string name;  ///< snake_case: the campaign key and the Python keyword
  ParameterKind kind = ParameterKind::Real;
  ParameterValue default_value;
  std::string help;
  /// The CLI flag without its dashes when it is not the name with '-' for '_'. A Switch that
  /// defaults to on is given on the command line as its negation, e.g. "no-bound".
  std::string flag;
  double lower = -std::numeric_limits<double>::infinity();  ///< Real, Count: least value
  bool lower_open = false;                                  ///< Real: lower itself excluded
  double upper = std::numeric_limits<double>::infinity();   ///< Real, Count: largest value
  std::vector<std::string> choices;                         ///< Choice: the words allowed

  static ParameterSpec real(std::string name, double default_value, std::string help);
  static ParameterSpec count(std::string name, long long default_value, std::string help);
  static ParameterSpec on_off(std::string name, bool default_value, std::string help);
  static ParameterSpec choice(std::string name, std::string default_value, std::vector<std::string> choices,
                              std::string help);
  ParameterSpec& above(double x);     ///< values > x
  ParameterSpec& at_least(double x);  ///< values >= x
  ParameterSpec& at_most(double x);   ///< values <= x
  ParameterSpec& with_flag(std::string cli_flag_without_dashes);

  /// "--max-iterations", "--q", "--no-bound".
  [[nodiscard]] std::string cli_flag() const;
  /// The range or the choices in words: "> 0", ">= 1", "auto, intervals or corners", "on or off".
  [[nodiscard]] std::string range_text() const;
  /// Throws std::invalid_argument("LABEL must be RANGE, got VALUE") when `value` is not
  /// allowed; LABEL is `label`, or the name when it is empty.
  void check(const ParameterValue& value, std::string_view label = {}) const;
  /// Parses command-line text ("1e-9", "8", "corners", "true"/"false") and checks it.
  [[nodiscard]] ParameterValue parse(std::string_view text, std::string_view label = {}) const;
};

/// A value as text, the way the docs and the help print it.
[[nodiscard]] std::string to_string(const ParameterValue& value);

/// Values given for method parameters by name; a parameter not given has its default. Names
/// and values are checked against the parameters of every method (core::method_descriptions()),
/// so one set can be handed to several methods, each reading its own.
class MethodParameters {
 public:
  /// Throws std::invalid_argument when no method has a parameter `name` (with the names known
  /// and a "did you mean"), or when the value is of the wrong kind or out of range.
  void set(std::string_view name, ParameterValue value);
  /// The same from text, as the command line gives it.
  void set_text(std::string_view name, std::string_view text);
  [[nodiscard]] bool given(std::string_view name) const;

  [[nodiscard]] double real(std::string_view name) const;
  [[nodiscard]] long long count(std::string_view name) const;
  [[nodiscard]] bool enabled(std::string_view name) const;
  [[nodiscard]] const std::string& choice(std::string_view name) const;
  /// The value given, or the default.
  [[nodiscard]] const ParameterValue& value(std::string_view name) const;
  /// The names given, sorted.
  [[nodiscard]] std::vector<std::string> given_names() const;

 private:
  std::map<std::string, ParameterValue, std::less<>> values_;
};

}  // namespace cellfly::core
