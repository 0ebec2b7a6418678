#include "json_bridge.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace py = pybind11;

namespace cellfly::python {

py::object to_python(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (const auto& [key, item] : value.items()) out[py::str(key)] = to_python(item);
      return out;
    }
    case nlohmann::json::value_t::array: {
      py::list out(value.size());
      for (std::size_t i = 0; i < value.size(); ++i) out[i] = to_python(value[i]);
      return out;
    }
    case nlohmann::json::value_t::string: return py::str(value.get_ref<const std::string&>());
    case nlohmann::json::value_t::boolean: return py::bool_(value.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(value.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(value.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: {
      const double x = value.get<double>();
      return std::isfinite(x) ? py::object(py::float_(x)) : py::object(py::none());
    }
    default: return py::none();
  }
}

nlohmann::json to_json(const py::handle& value, const std::string& where) {
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) {
    // Unsigned where it can be, as JSON text read by nlohmann gives a non-negative integer.
    const std::int64_t n = value.cast<std::int64_t>();
    return n >= 0 ? nlohmann::json(static_cast<std::uint64_t>(n)) : nlohmann::json(n);
  }
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [key, item] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key)) throw std::invalid_argument(where + ": keys must be strings");
      const std::string name = key.cast<std::string>();
      out[name] = to_json(item, where + "." + name);
    }
    return out;
  }
  // numpy scalars and arrays: through their Python value (item() / tolist()).
  if (py::hasattr(value, "tolist") && !py::isinstance<py::list>(value) && !py::isinstance<py::tuple>(value)) {
    return to_json(value.attr("tolist")(), where);
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    nlohmann::json out = nlohmann::json::array();
    std::size_t i = 0;
    for (const py::handle item : value) out.push_back(to_json(item, where + "[" + std::to_string(i++) + "]"));
    return out;
  }
  throw std::invalid_argument(where + ": cannot be written as JSON (a " +
                              py::str(value.get_type().attr("__name__")).cast<std::string>() + ")");
}

}  // namespace cellfly::python
