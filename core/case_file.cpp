#include "core/case_file.hpp"

#include "core/case_schema.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <regex>

namespace fsilab {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// yaml-cpp leaves plain (unquoted) scalars untyped; they are resolved by the YAML 1.2 core
// schema, so that `yes` stays a string and `1e-3` is a number, as in every other YAML reader.
json resolve_plain_scalar(const std::string& s) {
  static const std::regex null_re("~|null|Null|NULL|");
  static const std::regex true_re("true|True|TRUE");
  static const std::regex false_re("false|False|FALSE");
  static const std::regex int_re("[-+]?[0-9]+");
  static const std::regex hex_re("0x[0-9a-fA-F]+");
  static const std::regex oct_re("0o[0-7]+");
  static const std::regex float_re(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
  static const std::regex inf_re(R"([-+]?\.(inf|Inf|INF))");
  static const std::regex nan_re(R"(\.(nan|NaN|NAN))");
  if (std::regex_match(s, null_re)) return nullptr;
  if (std::regex_match(s, true_re)) return true;
  if (std::regex_match(s, false_re)) return false;
  try {
    if (std::regex_match(s, int_re)) return std::stoll(s);
    if (std::regex_match(s, hex_re)) return std::stoll(s.substr(2), nullptr, 16);
    if (std::regex_match(s, oct_re)) return std::stoll(s.substr(2), nullptr, 8);
  } catch (const std::out_of_range&) {
    return std::stod(s);  // too long for an integer: keep it as a number
  }
  if (std::regex_match(s, float_re)) return std::stod(s);
  if (std::regex_match(s, inf_re)) return s[0] == '-' ? -HUGE_VAL : HUGE_VAL;
  if (std::regex_match(s, nan_re)) return std::nan("");
  return s;
}

std::string where(const std::string& file, const YAML::Mark& mark) { return fmt::format("{}:{}", file, mark.line + 1); }

// Converts a YAML node to JSON, recording the line of every map key under its dotted path.
json to_json(const YAML::Node& node, const std::string& path, const std::string& file, KeyOrigins& origins) {
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      return nullptr;
    case YAML::NodeType::Scalar:
      // "!" is the tag of quoted and block scalars: always strings.
      if (node.Tag() == "!" || node.Tag() == "tag:yaml.org,2002:str") return node.Scalar();
      return resolve_plain_scalar(node.Scalar());
    case YAML::NodeType::Sequence: {
      json list = json::array();
      for (std::size_t i = 0; i < node.size(); ++i)
        list.push_back(to_json(node[i], fmt::format("{}[{}]", path, i), file, origins));
      return list;
    }
    case YAML::NodeType::Map: {
      json section = json::object();
      for (const auto& entry : node) {
        const YAML::Node& key = entry.first;
        if (!key.IsScalar())
          throw CaseError(fmt::format("{}: {}: expected a key name, found a {} used as a key", where(file, key.Mark()),
                                      path.empty() ? "(top)" : path, key.IsMap() ? "section" : "list"));
        const std::string name = key.Scalar();
        const std::string child = path.empty() ? name : path + "." + name;
        if (section.contains(name))
          throw CaseError(fmt::format("{}: {}: expected each key once, found it again (first at {})",
                                      where(file, key.Mark()), child, origins[child]));
        origins[child] = where(file, key.Mark());
        section[name] = to_json(entry.second, child, file, origins);
      }
      return section;
    }
  }
  return nullptr;
}

void apply_override(json& settings, const Override& o, KeyOrigins& origins) {
  YAML::Node node;
  try {
    node = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    throw CaseError(fmt::format("{}: {}: expected a YAML value, found '{}' ({})", o.origin, o.path, o.value, e.msg));
  }
  KeyOrigins inner;
  json value = to_json(node, o.path, o.origin, inner);

  json* at = &settings;
  std::string prefix;
  std::size_t begin = 0;
  for (std::size_t dot; (dot = o.path.find('.', begin)) != std::string::npos; begin = dot + 1) {
    const std::string name = o.path.substr(begin, dot - begin);
    prefix = prefix.empty() ? name : prefix + "." + name;
    json& next = (*at)[name];
    if (next.is_null()) {
      next = json::object();
      origins.emplace(prefix, o.origin);  // a section the override brought into being
    }
    if (!next.is_object())
      throw CaseError(
          fmt::format("{}: {}: expected '{}' to be a section, found {}", o.origin, o.path, prefix, next.dump()));
    at = &next;
  }
  (*at)[o.path.substr(begin)] = std::move(value);

  // The override replaces whatever was there, so messages about it must point at the override.
  for (auto it = origins.lower_bound(o.path + "."); it != origins.end();) {
    if (it->first.compare(0, o.path.size() + 1, o.path + ".") != 0) break;
    it = origins.erase(it);
  }
  origins[o.path] = o.origin;
  for (const auto& entry : inner) origins[entry.first] = o.origin;
}

}  // namespace

Override parse_override(const std::string& text) {
  static const std::regex key_re(R"([A-Za-z0-9_-]+(\.[A-Za-z0-9_-]+)*)");
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos)
    throw CaseError(
        fmt::format("--set {}: expected key.path=value (for example --set geometry.level=2), found no '='", text));
  const std::string key = text.substr(0, eq);
  if (!std::regex_match(key, key_re))
    throw CaseError(
        fmt::format("--set {}: expected key.path=value with a dot-separated key path "
                    "(for example geometry.level=2), found the key '{}'",
                    text, key));
  return {key, text.substr(eq + 1), "--set " + text};
}

CaseFile load_case(const fs::path& file, const std::vector<Override>& overrides) {
  const std::string name = file.string();
  std::error_code ec;
  if (!fs::exists(file, ec)) throw CaseError(fmt::format("{}: case file not found (expected a YAML case file)", name));
  if (!fs::is_regular_file(file, ec))
    throw CaseError(fmt::format("{}: expected a YAML case file, found a directory", name));

  YAML::Node root;
  try {
    root = YAML::LoadFile(name);
  } catch (const YAML::ParserException& e) {
    throw CaseError(fmt::format("{}:{}:{}: malformed YAML: {}", name, e.mark.line + 1, e.mark.column + 1, e.msg));
  } catch (const YAML::Exception& e) {
    throw CaseError(fmt::format("{}: cannot be read: {}", name, e.what()));
  }
  if (!root.IsMap() && !root.IsNull())
    throw CaseError(
        fmt::format("{}:{}: expected a section of keys (problem: ..., geometry: ...) "
                    "at the top of the file, found a {}",
                    name, root.Mark().line + 1, root.IsSequence() ? "list" : "value"));

  CaseFile result;
  result.file = fs::absolute(file).lexically_normal();
  result.directory = result.file.parent_path();
  KeyOrigins origins;
  result.settings = root.IsNull() ? json::object() : to_json(root, "", name, origins);
  for (const Override& o : overrides) apply_override(result.settings, o, origins);
  validate_case(case_schema(), result.settings, file, origins);
  return result;
}

fs::path find_case(const std::string& name_or_path, const fs::path& cases_dir) {
  std::error_code ec;
  const fs::path given(name_or_path);
  if (fs::is_regular_file(given, ec)) return fs::absolute(given).lexically_normal();
  const fs::path builtin = cases_dir / (name_or_path + ".yaml");
  if (fs::is_regular_file(builtin, ec)) return builtin.lexically_normal();
  throw CaseError(
      fmt::format("case '{}' not found: expected a case file or the name of a built-in case, found neither "
                  "the file '{}' nor '{}' ('fsilab cases' lists the built-in cases)",
                  name_or_path, name_or_path, builtin.string()));
}

std::vector<CaseInfo> list_cases(const fs::path& cases_dir) {
  std::vector<CaseInfo> cases;
  std::error_code ec;
  if (!fs::is_directory(cases_dir, ec)) return cases;
  for (const auto& entry : fs::recursive_directory_iterator(cases_dir, ec)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".yaml") continue;
    CaseInfo info;
    info.file = entry.path();
    fs::path relative = fs::relative(entry.path(), cases_dir);
    info.name = relative.replace_extension().generic_string();
    try {
      const YAML::Node root = YAML::LoadFile(entry.path().string());
      if (root.IsMap() && root["description"] && root["description"].IsScalar())
        info.description = root["description"].Scalar();
    } catch (const YAML::Exception& e) {
      info.description = fmt::format("(cannot be read: {})", e.what());
    }
    cases.push_back(std::move(info));
  }
  std::sort(cases.begin(), cases.end(), [](const CaseInfo& a, const CaseInfo& b) { return a.name < b.name; });
  return cases;
}

}  // namespace fsilab
