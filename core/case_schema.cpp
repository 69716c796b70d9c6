// The schema machinery: the fluent key declarations, the expectation texts, lookups in the
// table and the `fsilab keys` listing. The keys themselves are in core/case_schema_keys.cpp
// and core/case_schema_<module>.cpp; the checks in core/case_validation.cpp.
#include "core/case_schema.hpp"

#include "core/key_path.hpp"
#include "core/value_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace fsilab {

namespace {

// Optimal string alignment distance: a swapped pair of letters counts as one edit, which is
// the commonest typo in key names ("levle").
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

}  // namespace

using key_path::leaf_of;
using key_path::parent_of;
using value_text::join;
using value_text::text_of;

std::string Condition::describe() const {
  if (values.empty()) return key + " is given";
  return key + " is " + join(values, " or ");
}

KeySpec& KeySpec::require() {
  required = true;
  return *this;
}

KeySpec& KeySpec::default_to(nlohmann::json value) {
  default_value = std::move(value);
  return *this;
}

KeySpec& KeySpec::default_from(ComputedDefault f) {
  computed_default = std::move(f);
  return *this;
}

KeySpec& KeySpec::optional() {
  default_value = nullptr;
  return *this;
}

KeySpec& KeySpec::or_single_string() {
  single_string = true;
  return *this;
}

KeySpec& KeySpec::one_of(std::vector<nlohmann::json> values) {
  allowed = std::move(values);
  return *this;
}

KeySpec& KeySpec::at_least(double v) {
  min = v;
  min_exclusive = false;
  return *this;
}

KeySpec& KeySpec::greater_than(double v) {
  min = v;
  min_exclusive = true;
  return *this;
}

KeySpec& KeySpec::below(double v) {
  max = v;
  max_exclusive = true;
  return *this;
}

KeySpec& KeySpec::at_most(double v) {
  max = v;
  max_exclusive = false;
  return *this;
}

KeySpec& KeySpec::with_extensions(std::vector<std::string> e) {
  extensions = std::move(e);
  return *this;
}

KeySpec& KeySpec::check(KeyCheck f) {
  checks.push_back(std::move(f));
  return *this;
}

KeySpec& KeySpec::in_unit(std::string u) {
  unit = std::move(u);
  return *this;
}

KeySpec& KeySpec::describe(std::string d) {
  doc = std::move(d);
  return *this;
}

KeySpec& KeySpec::require_when(std::string key, std::vector<nlohmann::json> values) {
  required_when = Condition{std::move(key), std::move(values)};
  return *this;
}

KeySpec& KeySpec::only_when(std::string key, std::vector<nlohmann::json> values) {
  when = Condition{std::move(key), std::move(values)};
  return *this;
}

std::string KeySpec::leaf() const { return leaf_of(path); }
std::string KeySpec::parent() const { return parent_of(path); }

std::string KeySpec::expectation() const {
  std::string range;
  if (min) range += fmt::format(" {} {}", min_exclusive ? ">" : ">=", *min);
  if (max) range += fmt::format("{} {} {}", min ? " and" : "", max_exclusive ? "<" : "<=", *max);
  std::string e;
  switch (type) {
    case KeyType::String:
      e = allowed.empty() ? "a string" : "one of: " + join(allowed, ", ");
      break;
    case KeyType::Number:
      e = "a number" + range;
      break;
    case KeyType::Integer:
      e = allowed.empty() ? "an integer" + range : "one of: " + join(allowed, ", ");
      break;
    case KeyType::Boolean:
      e = "true or false";
      break;
    case KeyType::NumberList:
      e = "a list of numbers" + (range.empty() ? "" : ", each" + range);
      break;
    case KeyType::StringList:
      e = std::string(single_string ? "a string or a list of strings" : "a list of strings") +
          (allowed.empty() ? "" : " from: " + join(allowed, ", "));
      break;
    case KeyType::NumberTable:
      e = "a list of [" + join(columns, ", ") + "] rows of numbers";
      break;
    case KeyType::Path:
      e = "the name of an existing file" + (extensions.empty() ? "" : " ending in " + join(extensions, " or "));
      break;
    case KeyType::Section:
      e = "a section of keys (key: value)";
      break;
  }
  if (!unit.empty()) e += " [" + unit + "]";
  return e;
}

KeySpec& Schema::add(const std::string& path, KeyType type) {
  // Mistakes here are the programmer's, found the first time the schema is built.
  if (find(path) != nullptr) throw std::logic_error("case schema: key declared twice: " + path);
  const std::string parent = parent_of(path);
  if (!parent.empty() && (find(parent) == nullptr || find(parent)->type != KeyType::Section))
    throw std::logic_error("case schema: " + path + " declared before its section " + parent);
  KeySpec spec;
  spec.path = path;
  spec.type = type;
  keys_.push_back(std::move(spec));
  return keys_.back();
}

KeySpec& Schema::section(const std::string& path) {
  return add(path, KeyType::Section).default_to(nlohmann::json::object());
}

KeySpec& Schema::number_table(const std::string& path, std::vector<std::string> columns) {
  KeySpec& spec = add(path, KeyType::NumberTable);
  spec.columns = std::move(columns);
  return spec;
}

KeySpec& Schema::free_section(const std::string& path) {
  KeySpec& spec = section(path);
  spec.free = true;
  return spec;
}

void Schema::exactly_one_of(std::string section, std::vector<std::string> keys) {
  choices_.push_back({std::move(section), std::move(keys)});
}

const KeySpec* Schema::find(const std::string& path) const {
  for (const KeySpec& spec : keys_)
    if (spec.path == path) return &spec;
  return nullptr;
}

bool Schema::inside_free_section(const std::string& path) const {
  for (std::string p = parent_of(path); !p.empty(); p = parent_of(p)) {
    const KeySpec* spec = find(p);
    if (spec != nullptr && spec->free) return true;
  }
  return false;
}

std::string Schema::closest_key(const std::string& path) const {
  const std::string leaf = leaf_of(path), parent = parent_of(path);
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(1, std::min<std::size_t>(3, leaf.size() / 3)) + 1;
  for (const KeySpec& spec : keys_) {
    // A key in the wrong section ("level:" at the top) is one edit away from its right place.
    std::size_t d = edit_distance(spec.leaf(), leaf) + (spec.parent() == parent ? 0 : 1);
    d = std::min(d, edit_distance(spec.path, path));
    if (d < best_distance) {
      best_distance = d;
      best = spec.path;
    }
  }
  return best;
}

std::string describe_schema(const Schema& schema) {
  std::ostringstream out;
  for (const KeySpec& spec : schema.keys()) {
    std::string status;
    if (spec.required) status = "required";
    else if (spec.required_when) status = "required when " + spec.required_when->describe();
    else if (spec.computed_default) status = "default computed";
    else if (spec.type == KeyType::Section && !spec.default_value.is_null()) status = "always present";
    else if (!spec.default_value.is_null()) status = "default " + text_of(spec.default_value);
    else status = "optional";
    if (spec.default_value.is_string() && spec.default_value.get<std::string>().empty()) status = "default \"\"";
    if (spec.when) status += "; only when " + spec.when->describe();
    if (spec.free) status += "; other keys passed on as they are";
    out << spec.path << "\n    " << spec.expectation() << "; " << status << "\n    " << spec.doc << "\n";
  }
  return out.str();
}

}  // namespace fsilab
