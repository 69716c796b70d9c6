// The checks that enforce the case schema (core/case_schema.hpp) on a case's settings.
#include "core/case_file.hpp"
#include "core/case_schema.hpp"
#include "core/key_path.hpp"
#include "core/value_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace fsilab {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using key_path::lookup;
using key_path::parent_of;
using value_text::describe_found;
using value_text::join;
using value_text::text_of;

bool holds(const Condition& c, const json& settings) {
  const json* v = lookup(settings, c.key);
  if (v == nullptr || v->is_null()) return false;
  return c.values.empty() || std::find(c.values.begin(), c.values.end(), *v) != c.values.end();
}

/// Checks one key's value against its spec (type, allowed values, range, file existence) and
/// brings it to its canonical form: numbers as doubles, an empty section as {}, paths absolute.
class Checker {
 public:
  Checker(const Schema& schema, const fs::path& file, const KeyOrigins& origins)
      : schema_(schema), file_(file), origins_(origins), directory_(fs::absolute(file).parent_path()) {}

  std::string where(const std::string& path) const {
    for (std::string p = path; !p.empty(); p = parent_of(p)) {
      const auto it = origins_.find(p);
      if (it != origins_.end()) return it->second;
    }
    return file_.string();
  }

  [[noreturn]] void fail(const std::string& path, const std::string& expected, const std::string& found) const {
    throw CaseError(fmt::format("{}: {}: expected {}, found {}", where(path), path, expected, found));
  }

  void walk(json& section, const std::string& prefix) const {
    for (auto it = section.begin(); it != section.end(); ++it) {
      const std::string path = prefix.empty() ? it.key() : prefix + "." + it.key();
      const KeySpec* spec = schema_.find(path);
      if (spec == nullptr) {
        if (schema_.inside_free_section(path)) continue;
        unknown_key(path);
      }
      check(*spec, it.value());
      if (spec->type == KeyType::Section) walk(it.value(), path);
    }
  }

  void fill_defaults(json& settings) const {
    for (const KeySpec& spec : schema_.keys()) {
      const std::string parent = spec.parent();
      json* section = parent.empty() ? &settings : lookup(settings, parent);
      if (section == nullptr || !section->is_object()) continue;
      const bool present = section->contains(spec.leaf());
      const bool applies = !spec.when || holds(*spec.when, settings);
      if (present && !applies) {
        const json* actual = lookup(settings, spec.when->key);
        fail(spec.path, fmt::format("no such key unless {}", spec.when->describe()),
             fmt::format("it while {} is {}", spec.when->key, actual ? text_of(*actual) : std::string("not given")));
      }
      if (present || !applies) continue;
      const bool required = spec.required || (spec.required_when && holds(*spec.required_when, settings));
      if (required)
        throw CaseError(fmt::format(
            "{}: missing required key '{}': expected {}{}, found no such key", where(parent), spec.path,
            spec.expectation(), spec.required_when ? " (required when " + spec.required_when->describe() + ")" : ""));
      json value = spec.computed_default ? spec.computed_default(settings, file_) : spec.default_value;
      if (!value.is_null()) (*section)[spec.leaf()] = std::move(value);
    }
  }

  /// The keys' own checks (KeySpec::check), on the settings with their defaults.
  void check_relations(const json& settings) const {
    for (const KeySpec& spec : schema_.keys()) {
      const json* v = lookup(settings, spec.path);
      if (v == nullptr || v->is_null()) continue;
      for (const KeyCheck& check : spec.checks)
        if (const std::optional<Violation> wrong = check(*v, settings)) fail(spec.path, wrong->expected, wrong->found);
    }
  }

  void check_choices(const json& settings) const {
    for (const ExclusiveChoice& choice : schema_.choices()) {
      const json* section = lookup(settings, choice.section);
      if (section == nullptr || !section->is_object()) continue;
      std::vector<std::string> given, all;
      for (const std::string& key : choice.keys) {
        all.push_back(choice.section + "." + key);
        if (section->contains(key)) given.push_back(all.back());
      }
      if (given.size() != 1)
        fail(choice.section, "exactly one of " + join(all, " or "),
             given.empty() ? "neither" : "all of " + join(given, ", "));
    }
  }

 private:
  [[noreturn]] void unknown_key(const std::string& path) const {
    const std::string parent = parent_of(path);
    std::vector<std::string> siblings;
    for (const KeySpec& spec : schema_.keys())
      if (spec.parent() == parent) siblings.push_back(spec.leaf());
    const std::string suggestion = schema_.closest_key(path);
    throw CaseError(fmt::format("{}: unknown key '{}'{}: expected one of the keys of {}: {}", where(path), path,
                                suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)",
                                parent.empty() ? std::string("the top level") : "'" + parent + "'",
                                join(siblings, ", ")));
  }

  void check_range(const KeySpec& spec, const std::string& path, const json& v) const {
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(path, spec.expectation(), describe_found(v));
    const bool low = spec.min && (spec.min_exclusive ? x <= *spec.min : x < *spec.min);
    const bool high = spec.max && (spec.max_exclusive ? x >= *spec.max : x > *spec.max);
    if (low || high) fail(path, spec.expectation(), describe_found(v));
  }

  void check_allowed(const KeySpec& spec, const std::string& path, const json& v) const {
    if (!spec.allowed.empty() && std::find(spec.allowed.begin(), spec.allowed.end(), v) == spec.allowed.end())
      fail(path, spec.expectation(), describe_found(v));
  }

  void check(const KeySpec& spec, json& v) const {
    const std::string& path = spec.path;
    const auto wrong = [&] { fail(path, spec.expectation(), describe_found(v)); };
    switch (spec.type) {
      case KeyType::String:
        if (!v.is_string()) wrong();
        check_allowed(spec, path, v);
        break;
      case KeyType::Number:
        if (!v.is_number()) wrong();
        v = v.get<double>();
        check_range(spec, path, v);
        check_allowed(spec, path, v);
        break;
      case KeyType::Integer:
        if (!v.is_number_integer()) wrong();
        check_range(spec, path, v);
        check_allowed(spec, path, v);
        break;
      case KeyType::Boolean:
        if (!v.is_boolean()) wrong();
        break;
      case KeyType::NumberList:
        if (!v.is_array()) wrong();
        for (json& x : v) {
          if (!x.is_number()) wrong();
          x = x.get<double>();
          check_range(spec, path, x);
        }
        break;
      case KeyType::StringList:
        if (spec.single_string && v.is_string()) v = json::array({v});
        if (!v.is_array()) wrong();
        for (const json& x : v) {
          if (!x.is_string()) wrong();
          check_allowed(spec, path, x);
        }
        break;
      case KeyType::NumberTable:
        check_table(spec, v);
        break;
      case KeyType::Path:
        if (!v.is_string()) wrong();
        check_path(spec, v);
        break;
      case KeyType::Section:
        if (v.is_null()) v = json::object();  // "output:" with nothing under it
        if (!v.is_object()) wrong();
        break;
    }
  }

  /// Every row a list of one finite number per column; a bad row is named by its number.
  void check_table(const KeySpec& spec, json& v) const {
    if (!v.is_array()) fail(spec.path, spec.expectation(), describe_found(v));
    for (std::size_t i = 0; i < v.size(); ++i) {
      json& row = v[i];
      bool good = row.is_array() && row.size() == spec.columns.size();
      for (std::size_t j = 0; good && j < row.size(); ++j)
        good = row[j].is_number() && std::isfinite(row[j].get<double>());
      if (!good) fail(spec.path, spec.expectation(), fmt::format("row {}: {}", i + 1, describe_found(row)));
      for (json& x : row) x = x.get<double>();
    }
  }

  void check_path(const KeySpec& spec, json& v) const {
    const fs::path given(v.get<std::string>());
    if (!spec.extensions.empty() &&
        std::find(spec.extensions.begin(), spec.extensions.end(), given.extension().string()) == spec.extensions.end())
      fail(spec.path, spec.expectation(), describe_found(v));
    const fs::path resolved = (given.is_absolute() ? given : directory_ / given).lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(resolved, ec))
      fail(spec.path, spec.expectation(),
           fmt::format("'{}', which does not exist ({})", given.string(), resolved.string()));
    v = resolved.string();
  }

  const Schema& schema_;
  const fs::path& file_;
  const KeyOrigins& origins_;
  fs::path directory_;
};

}  // namespace

void validate_case(const Schema& schema, nlohmann::json& settings, const fs::path& case_file,
                   const KeyOrigins& origins) {
  const Checker checker(schema, case_file, origins);
  if (!settings.is_object()) checker.fail("(top)", "a section of keys", describe_found(settings));
  checker.walk(settings, "");
  checker.check_choices(settings);
  checker.fill_defaults(settings);
  checker.check_choices(settings);  // sections created by defaults too
  checker.check_relations(settings);
}

}  // namespace fsilab
