#pragma once
/// The schema of case files: every key a case may hold, written once, so that validation,
/// defaults and the `fsilab keys` listing all come from the same table.
///
/// A key is named by its dotted path ("geometry.level"). A section groups keys; a *free*
/// section additionally accepts keys the schema does not know (its known keys are still
/// checked) — for option dictionaries handed on as they are, such as `solver:` to a Teuchos
/// parameter list. Keys are declared parents first; a condition (`when`, `required_when`)
/// refers to keys declared before it, so that one pass in declaration order can decide it.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fsilab {

enum class KeyType { String, Number, Integer, Boolean, NumberList, StringList, NumberTable, Path, Section };

/// Holds when `key` is present and, if `values` is not empty, equal to one of them.
struct Condition {
  std::string key;
  std::vector<nlohmann::json> values;
  std::string describe() const;  ///< "problem is linear-elasticity", "geometry.generator is given"
};

/// A default that depends on other keys or on the case file (e.g. `output.directory` from
/// `name`); called with the settings resolved so far.
using ComputedDefault =
    std::function<nlohmann::json(const nlohmann::json& settings, const std::filesystem::path& file)>;

/// What a value is wrong by: what was expected of it and what was found.
struct Violation {
  std::string expected, found;
};

/// A check beyond a key's type and range — a relation to other keys (peak_time < systole), the
/// order of a table's rows — run once the defaults are filled in, with the key's value and the
/// whole settings; it returns what is wrong, or nothing.
using KeyCheck = std::function<std::optional<Violation>(const nlohmann::json& value, const nlohmann::json& settings)>;

struct KeySpec {
  std::string path;
  KeyType type = KeyType::String;
  bool free = false;           ///< Section only: unknown sub-keys are accepted
  bool single_string = false;  ///< StringList only: a lone string is read as a one-element list
  bool required = false;
  std::optional<Condition> required_when;  ///< required when this holds
  std::optional<Condition> when;           ///< the key exists only when this holds
  nlohmann::json default_value;            ///< null: no default (the key stays absent)
  ComputedDefault computed_default;
  std::vector<nlohmann::json> allowed;  ///< enumerated values (empty: any)
  std::optional<double> min, max;       ///< range of a Number/Integer
  bool min_exclusive = false, max_exclusive = false;
  std::vector<std::string> extensions;  ///< Path: accepted file endings (".msh")
  std::vector<std::string> columns;     ///< NumberTable: what each row's numbers are ("time", "value")
  std::vector<KeyCheck> checks;
  std::string unit;
  std::string doc;

  // Fluent setters, so that the schema table reads one key per statement.
  KeySpec& require();
  KeySpec& require_when(std::string key, std::vector<nlohmann::json> values = {});
  KeySpec& only_when(std::string key, std::vector<nlohmann::json> values = {});
  KeySpec& default_to(nlohmann::json value);
  KeySpec& default_from(ComputedDefault f);
  KeySpec& optional();  ///< no default: the key stays absent unless given
  KeySpec& one_of(std::vector<nlohmann::json> values);
  KeySpec& or_single_string();  ///< StringList: a lone string stands for the list of it alone
  KeySpec& at_least(double v);
  KeySpec& greater_than(double v);
  KeySpec& below(double v);
  KeySpec& at_most(double v);
  KeySpec& with_extensions(std::vector<std::string> e);
  KeySpec& check(KeyCheck f);
  KeySpec& in_unit(std::string u);
  KeySpec& describe(std::string d);

  std::string leaf() const;         ///< last path component
  std::string parent() const;       ///< path without the last component ("" at top)
  std::string expectation() const;  ///< "a number > 0 [m]", "one of: unified, explicit"
};

/// "Exactly one of these keys" (e.g. `geometry.generator` or `geometry.file`).
struct ExclusiveChoice {
  std::string section;            ///< where the keys live ("geometry")
  std::vector<std::string> keys;  ///< leaf names within the section
};

class Schema {
 public:
  KeySpec& string(const std::string& path) { return add(path, KeyType::String); }
  KeySpec& number(const std::string& path) { return add(path, KeyType::Number); }
  KeySpec& integer(const std::string& path) { return add(path, KeyType::Integer); }
  KeySpec& boolean(const std::string& path) { return add(path, KeyType::Boolean); }
  KeySpec& number_list(const std::string& path) { return add(path, KeyType::NumberList); }
  KeySpec& string_list(const std::string& path) { return add(path, KeyType::StringList); }
  /// A list of rows of numbers, each row one number per column ([[0, 0], [0.1, 1.2]]).
  KeySpec& number_table(const std::string& path, std::vector<std::string> columns);
  /// A file name, resolved against the case file's directory and required to exist.
  KeySpec& path(const std::string& path) { return add(path, KeyType::Path); }
  /// A section, present with its defaults unless `.optional()` is called.
  KeySpec& section(const std::string& path);
  /// A section that also accepts keys the schema does not know.
  KeySpec& free_section(const std::string& path);
  void exactly_one_of(std::string section, std::vector<std::string> keys);

  const KeySpec* find(const std::string& path) const;
  const std::vector<KeySpec>& keys() const { return keys_; }
  const std::vector<ExclusiveChoice>& choices() const { return choices_; }
  /// Whether `path` lies inside a free section (so an unknown key there is accepted).
  bool inside_free_section(const std::string& path) const;
  /// The known key closest to a misspelt one, or "" when nothing is close.
  std::string closest_key(const std::string& path) const;

 private:
  KeySpec& add(const std::string& path, KeyType type);
  std::vector<KeySpec> keys_;
  std::vector<ExclusiveChoice> choices_;
};

/// The keys of each physics module, added to the case schema (one file per module,
/// core/case_schema_<module>.cpp).
void add_fluid_keys(Schema& schema);
void add_solid_keys(Schema& schema);
void add_coupling_keys(Schema& schema);
void add_unified_keys(Schema& schema);
void add_model_keys(Schema& schema);
void add_valve_keys(Schema& schema);
void add_hinge_keys(Schema& schema);

/// The schema of fsilab case files: the case's own sections (core/case_schema_keys.cpp)
/// and every module's keys.
const Schema& case_schema();

/// Where each key of a case came from, for error messages: "case.yaml:12" or
/// "--set geometry.level=2". Keys without an entry are reported by the file alone.
using KeyOrigins = std::map<std::string, std::string>;

/// Checks `settings` against `schema`, fills in defaults and replaces every Path by its
/// absolute form (resolved against `case_file`'s directory). Throws CaseError on the first
/// violation, naming the file, the key path, what was expected and what was found.
void validate_case(const Schema& schema, nlohmann::json& settings, const std::filesystem::path& case_file,
                   const KeyOrigins& origins);

/// Every key with its expectation, default or requirement, and doc (for `fsilab keys`).
std::string describe_schema(const Schema& schema);

}  // namespace fsilab
