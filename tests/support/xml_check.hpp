#pragma once

// A small well-formedness checker for the SVG the project writes: nested, matching tags,
// quoted attributes, escaped text, one root. Not a general XML parser (no DTD, no CDATA).

#include <cctype>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace cellfly::testing {

struct XmlCheck {
  std::string problem;               ///< empty when well-formed
  std::map<std::string, int> count;  ///< elements by tag name
};

inline XmlCheck check_xml(std::string_view s) {
  XmlCheck out;
  std::vector<std::string> open;
  int roots = 0;
  auto fail = [&](const std::string& what, std::size_t at) {
    out.problem = what + " at offset " + std::to_string(at);
    return out;
  };
  auto name_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':' || c == '.';
  };
  auto entity_ok = [&](std::size_t i) {
    const std::size_t semi = s.find(';', i);
    if (semi == std::string_view::npos || semi - i > 8) return false;
    const std::string_view e = s.substr(i + 1, semi - i - 1);
    return e == "amp" || e == "lt" || e == "gt" || e == "quot" || e == "apos" || (!e.empty() && e[0] == '#');
  };
  std::size_t i = 0;
  while (i < s.size()) {
    if (s[i] == '&') {
      if (!entity_ok(i)) return fail("bare &", i);
      ++i;
      continue;
    }
    if (s[i] != '<') {
      if (open.empty() && !std::isspace(static_cast<unsigned char>(s[i]))) return fail("text outside the root", i);
      ++i;
      continue;
    }
    if (s.substr(i, 2) == "<?") {
      const std::size_t end = s.find("?>", i);
      if (end == std::string_view::npos) return fail("unterminated <?", i);
      i = end + 2;
      continue;
    }
    if (s.substr(i, 4) == "<!--") {
      const std::size_t end = s.find("-->", i);
      if (end == std::string_view::npos) return fail("unterminated comment", i);
      i = end + 3;
      continue;
    }
    const bool closing = s.substr(i, 2) == "</";
    std::size_t j = i + (closing ? 2 : 1);
    const std::size_t name_start = j;
    while (j < s.size() && name_char(s[j])) ++j;
    const std::string name(s.substr(name_start, j - name_start));
    if (name.empty()) return fail("tag without a name", i);
    if (closing) {
      while (j < s.size() && std::isspace(static_cast<unsigned char>(s[j]))) ++j;
      if (j >= s.size() || s[j] != '>') return fail("malformed closing tag", i);
      if (open.empty() || open.back() != name) return fail("</" + name + "> does not match", i);
      open.pop_back();
      i = j + 1;
      continue;
    }
    bool self_closing = false;
    for (;;) {
      while (j < s.size() && std::isspace(static_cast<unsigned char>(s[j]))) ++j;
      if (j >= s.size()) return fail("unterminated tag <" + name, i);
      if (s[j] == '>') {
        ++j;
        break;
      }
      if (s.substr(j, 2) == "/>") {
        self_closing = true;
        j += 2;
        break;
      }
      const std::size_t attr = j;
      while (j < s.size() && name_char(s[j])) ++j;
      if (j == attr || j >= s.size() || s[j] != '=') return fail("malformed attribute in <" + name, j);
      ++j;
      if (j >= s.size() || s[j] != '"') return fail("unquoted attribute in <" + name, j);
      const std::size_t close = s.find('"', j + 1);
      if (close == std::string_view::npos) return fail("unterminated attribute in <" + name, j);
      for (std::size_t k = j + 1; k < close; ++k) {
        if (s[k] == '<') return fail("< inside an attribute", k);
        if (s[k] == '&' && !entity_ok(k)) return fail("bare & inside an attribute", k);
      }
      j = close + 1;
    }
    if (open.empty()) ++roots;
    ++out.count[name];
    if (!self_closing) open.push_back(name);
    i = j;
  }
  if (!open.empty()) return fail("<" + open.back() + "> never closed", s.size());
  if (roots != 1) return fail("expected one root element, found " + std::to_string(roots), 0);
  return out;
}

}  // namespace cellfly::testing
