#pragma once
/// How case values are written in messages and in the `fsilab keys` listing.

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace fsilab::value_text {

/// A string as it is, a float as printed by fmt (JSON's dump() turns NaN into null), anything
/// else as JSON.
std::string text_of(const nlohmann::json& v);

std::string join(const std::vector<nlohmann::json>& values, const std::string& separator);
std::string join(const std::vector<std::string>& values, const std::string& separator);

/// What a wrong value is, for "expected ..., found <this>": "the string 'abc'", "a section
/// with the keys a, b", "the number 3".
std::string describe_found(const nlohmann::json& v);

}  // namespace fsilab::value_text
