#include "core/key_path.hpp"

namespace fsilab::key_path {

using nlohmann::json;

std::string leaf_of(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

std::string parent_of(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  return dot == std::string::npos ? "" : path.substr(0, dot);
}

const json* lookup(const json& settings, const std::string& path) {
  const json* at = &settings;
  for (std::size_t begin = 0;;) {
    const std::size_t dot = path.find('.', begin);
    if (!at->is_object()) return nullptr;
    const auto it = at->find(path.substr(begin, dot - begin));
    if (it == at->end()) return nullptr;
    at = &*it;
    if (dot == std::string::npos) return at;
    begin = dot + 1;
  }
}

json* lookup(json& settings, const std::string& path) {
  return const_cast<json*>(lookup(static_cast<const json&>(settings), path));
}

}  // namespace fsilab::key_path
