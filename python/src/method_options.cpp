#include "method_options.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace py = pybind11;

namespace cellfly::python {

namespace {

constexpr std::array<const char*, 8> kNames{"tolerance",      "max_iterations", "branch_and_bound", "optimum_floor",
                                            "max_sequences",  "max_expansions", "quantisation",     "global_search"};

[[noreturn]] void bad(const std::string& name, const std::string& what) {
  throw std::invalid_argument("option " + name + " must be " + what);
}

double positive_number(const std::string& name, const py::handle& v) {
  if (py::isinstance<py::bool_>(v) || !(py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v) ||
                                        py::hasattr(v, "__float__"))) {
    bad(name, "a positive number");
  }
  const double x = v.cast<double>();
  if (!std::isfinite(x) || x <= 0.0) bad(name, "a positive number");
  return x;
}

long long positive_integer(const std::string& name, const py::handle& v) {
  if (py::isinstance<py::bool_>(v) || !py::hasattr(v, "__index__")) bad(name, "a positive integer");
  const long long n = py::int_(v.attr("__index__")()).cast<long long>();
  if (n <= 0) bad(name, "a positive integer");
  return n;
}

bool flag(const std::string& name, const py::handle& v) {
  if (!py::isinstance<py::bool_>(v) && !(py::hasattr(v, "dtype") && py::str(v.attr("dtype")).cast<std::string>() == "bool")) {
    bad(name, "True or False");
  }
  return v.cast<bool>();
}

}  // namespace

core::MethodOptions method_options(const py::kwargs& options) {
  core::MethodOptions o;
  for (const auto& [key, value] : options) {
    const std::string name = key.cast<std::string>();
    if (name == "tolerance") {
      o.tolerance = positive_number(name, value);
    } else if (name == "max_iterations") {
      o.max_iterations = static_cast<long>(positive_integer(name, value));
    } else if (name == "branch_and_bound") {
      o.branch_and_bound = flag(name, value);
    } else if (name == "optimum_floor") {
      o.optimum_floor = flag(name, value);
    } else if (name == "max_sequences") {
      o.max_sequences = static_cast<std::size_t>(positive_integer(name, value));
    } else if (name == "max_expansions") {
      o.max_expansions = static_cast<std::size_t>(positive_integer(name, value));
    } else if (name == "quantisation") {
      const long long q = positive_integer(name, value);
      if (q > 1000000) bad(name, "at most 1000000");
      o.quantisation = static_cast<int>(q);
    } else if (name == "global_search") {
      const std::string s = py::isinstance<py::str>(value) ? value.cast<std::string>() : "";
      if (s != "auto" && s != "intervals" && s != "corners") bad(name, "\"auto\", \"intervals\" or \"corners\"");
      o.global_search = s;
    } else {
      std::string known;
      for (const char* n : kNames) known += (known.empty() ? "" : ", ") + std::string(n);
      throw std::invalid_argument("unknown option \"" + name + "\" (known: " + known + ")");
    }
  }
  return o;
}

}  // namespace cellfly::python
