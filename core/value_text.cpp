#include "core/value_text.hpp"

#include <fmt/format.h>

namespace fsilab::value_text {

using nlohmann::json;

std::string text_of(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) return fmt::format("{}", v.get<double>());  // dump() turns NaN into null
  return v.dump();
}

std::string join(const std::vector<json>& values, const std::string& separator) {
  std::string out;
  for (const json& v : values) out += (out.empty() ? "" : separator) + text_of(v);
  return out;
}

std::string join(const std::vector<std::string>& values, const std::string& separator) {
  std::string out;
  for (const std::string& v : values) out += (out.empty() ? "" : separator) + v;
  return out;
}

std::string describe_found(const json& v) {
  switch (v.type()) {
    case json::value_t::null:
      return "nothing (an empty value)";
    case json::value_t::boolean:
      return "the boolean " + v.dump();
    case json::value_t::string:
      return "the string '" + v.get<std::string>() + "'";
    case json::value_t::array: {
      std::string list = v.dump();
      return "the list " + (list.size() > 60 ? list.substr(0, 57) + "..." : list);
    }
    case json::value_t::object: {
      std::vector<std::string> keys;
      for (const auto& item : v.items()) keys.push_back(item.key());
      return keys.empty() ? "an empty section" : "a section with the keys " + join(keys, ", ");
    }
    default:
      return "the number " + text_of(v);
  }
}

}  // namespace fsilab::value_text
