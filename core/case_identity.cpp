#include "core/case_identity.hpp"

#include <fmt/format.h>

#include <set>

namespace fsilab {

using nlohmann::json;

json case_identity(const json& settings) {
  json id = settings;
  for (const char* section : {"time", "output", "solver", "description"}) id.erase(section);
  // The references only grade the run's statistics; they move nothing.
  for (const char* section : {"fluid", "coupling"})
    if (id.contains(section) && id[section].is_object())
      for (const char* key : {"reference", "reference_source"}) id[section].erase(key);
  // Where a step's iteration starts and when it refreshes its Jacobian change the path to the
  // step's solution, not the solution (to the tolerance, which stays part of the identity).
  for (const char* section : {"unified", "coupling"})
    if (id.contains(section) && id[section].is_object())
      for (const char* key : {"checkpoint_interval", "restart", "restart_new_dt", "start", "refactor_contraction"})
        id[section].erase(key);
  return id;
}

namespace {

void differ(const json& a, const json& b, const std::string& path, std::string& list) {
  if (a.is_object() && b.is_object()) {
    std::set<std::string> keys;
    for (const auto& [k, v] : a.items()) keys.insert(k);
    for (const auto& [k, v] : b.items()) keys.insert(k);
    for (const auto& k : keys) {
      const std::string sub = path.empty() ? k : path + "." + k;
      differ(a.contains(k) ? a.at(k) : json(), b.contains(k) ? b.at(k) : json(), sub, list);
    }
    return;
  }
  if (a == b) return;
  list += fmt::format("{}{}: checkpoint {}, this case {}", list.empty() ? "" : "; ", path,
                      a.is_null() ? "(none)" : a.dump(), b.is_null() ? "(none)" : b.dump());
}

}  // namespace

std::string identity_differences(const json& checkpoint, const json& now) {
  std::string list;
  differ(checkpoint, now, "", list);
  return list;
}

}  // namespace fsilab
