#pragma once

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace cellfly::python {

/// A JSON document as Python objects: objects -> dict (keys in the document's order), arrays ->
/// list, numbers -> int or float, null -> None. A non-finite double becomes None, as the JSON
/// text the command line writes has null there.
pybind11::object to_python(const nlohmann::json& value);

/// Python data (dict with str keys, list, tuple, str, bool, int, float, None, numpy scalars and
/// arrays) as JSON. Throws std::invalid_argument naming `where` for anything else.
nlohmann::json to_json(const pybind11::handle& value, const std::string& where);

}  // namespace cellfly::python
