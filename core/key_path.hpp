#pragma once
/// Dotted key paths ("geometry.level") into a case's settings: how the schema names a key.

#include <nlohmann/json.hpp>

#include <string>

namespace fsilab::key_path {

/// The last component ("level"), or the whole path at the top level.
std::string leaf_of(const std::string& path);
/// The path without its last component ("geometry"), "" at the top level.
std::string parent_of(const std::string& path);

/// The value at `path`, or nullptr when a section on the way or the key itself is absent.
const nlohmann::json* lookup(const nlohmann::json& settings, const std::string& path);
nlohmann::json* lookup(nlohmann::json& settings, const std::string& path);

}  // namespace fsilab::key_path
