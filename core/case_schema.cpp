// The table of every key a case file may hold, then the checks that enforce it. Adding a
// section is a few lines in build_case_schema(): declare the section, then its keys (parents
// before children); nothing else needs to change.
#include "core/case_schema.hpp"

#include "core/case_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fsilab {

namespace {

Schema build_case_schema() {
  using nlohmann::json;
  Schema s;

  s.string("name")
      .default_from(
          [](const json&, const std::filesystem::path& file) { return json(file.stem().string()); })
      .describe(
          "short name of the case; names the default output directory "
          "(default: the case file's name without .yaml)");
  s.string("description")
      .default_to("")
      .describe("one paragraph: what the case computes and checks");
  s.string("problem")
      .require()
      .one_of({"poisson", "linear-elasticity", "fluid", "solid", "fsi", "added-mass-model"})
      .describe("which equations are solved");
  s.string("strategy")
      .default_to("unified")
      .one_of({"unified", "explicit", "constant", "aitken", "iqn-ils", "anderson"})
      .describe(
          "FSI solution strategy: monolithic 'unified' or a partitioned coupling scheme "
          "(unused by the verification problems)");

  s.section("geometry")
      .require_when("problem", {"poisson", "linear-elasticity", "fluid", "solid", "fsi"})
      .optional()
      .describe("the domain and its mesh (the added-mass model has none)");
  s.string("geometry.generator")
      .one_of({"unit-box"})
      .describe("built-in parametric geometry (unit-box: [0,1]^dim)");
  s.path("geometry.file")
      .with_extensions({".msh", ".geo"})
      .describe("gmsh mesh (.msh) or geometry (.geo), relative to the case file");
  s.exactly_one_of("geometry", {"generator", "file"});
  s.integer("geometry.dim").require().one_of({2, 3}).describe("space dimension");
  s.number("geometry.h")
      .greater_than(0)
      .require_when("geometry.generator")
      .in_unit("m")
      .describe("cell size on level 0");
  s.integer("geometry.level")
      .at_least(0)
      .default_to(0)
      .describe("mesh level: each level refines level 0 uniformly once");
  s.free_section("geometry.parameters")
      .only_when("geometry.file")
      .describe("numbers passed to the .geo file's DefineConstant[ name = {..., Name \"Parameters/name\"} ]");
  s.string_list("geometry.regions")
      .describe("keep only the cells of these physical groups (e.g. [fluid]); default: all cells");

  s.section("time").optional().describe("time window (absent for steady problems)");
  s.number("time.dt").require().greater_than(0).in_unit("s").describe("time step");
  s.number("time.end").require().at_least(0).in_unit("s").describe("end time");
  s.integer("time.steps")
      .at_least(1)
      .describe("stop after this many steps even if 'end' is not reached (optional)");

  s.section("manufactured")
      .only_when("problem", {"poisson", "linear-elasticity"})
      .describe("manufactured exact solution of the verification problems");
  s.string("manufactured.solution")
      .default_to("sine")
      .one_of({"sine"})
      .describe("exact solution from which the source term and boundary data are derived");
  s.number("manufactured.E")
      .only_when("problem", {"linear-elasticity"})
      .greater_than(0)
      .default_to(1.0)
      .in_unit("Pa")
      .describe("Young's modulus");
  s.number("manufactured.nu")
      .only_when("problem", {"linear-elasticity"})
      .at_least(0)
      .below(0.5)
      .default_to(0.3)
      .describe("Poisson's ratio");

  s.section("fem").describe("finite element discretisation");
  s.integer("fem.degree").default_to(1).one_of({1, 2}).describe("Lagrange polynomial degree");

  s.free_section("solver").describe(
      "linear solver; keys other than 'type' are passed on to the Teuchos parameter list");
  s.string("solver.type")
      .default_to("direct")
      .one_of({"direct", "krylov"})
      .describe("direct (Amesos2) or krylov (Belos with a preconditioner)");

  // Each physics module's keys live in a file of their own (case_schema_<module>.cpp).
  add_fluid_keys(s);
  add_solid_keys(s);
  add_coupling_keys(s);
  add_unified_keys(s);
  add_model_keys(s);

  s.section("output").describe("what the run writes");
  s.string("output.directory")
      .default_from([](const json& settings, const std::filesystem::path&) {
        return json("out/" + settings.at("name").get<std::string>());
      })
      .describe("output directory, relative to the working directory (default: out/<name>)");
  s.boolean("output.fields").default_to(true).describe("write fields.xdmf + fields.h5");
  s.integer("output.interval")
      .at_least(1)
      .default_to(1)
      .describe("write fields every this many steps");

  return s;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// The schema machinery.

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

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

bool holds(const Condition& c, const json& settings) {
  const json* v = lookup(settings, c.key);
  if (v == nullptr || v->is_null()) return false;
  return c.values.empty() || std::find(c.values.begin(), c.values.end(), *v) != c.values.end();
}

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

std::string leaf_of(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

std::string parent_of(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  return dot == std::string::npos ? "" : path.substr(0, dot);
}

/// Checks one key's value against its spec (type, allowed values, range, file existence) and
/// brings it to its canonical form: numbers as doubles, an empty section as {}, paths absolute.
class Checker {
 public:
  Checker(const Schema& schema, const fs::path& file, const KeyOrigins& origins)
      : schema_(schema),
        file_(file),
        origins_(origins),
        directory_(fs::absolute(file).parent_path()) {}

  std::string where(const std::string& path) const {
    for (std::string p = path; !p.empty(); p = parent_of(p)) {
      const auto it = origins_.find(p);
      if (it != origins_.end()) return it->second;
    }
    return file_.string();
  }

  [[noreturn]] void fail(const std::string& path, const std::string& expected,
                         const std::string& found) const {
    throw CaseError(
        fmt::format("{}: {}: expected {}, found {}", where(path), path, expected, found));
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
             fmt::format("it while {} is {}", spec.when->key,
                         actual ? text_of(*actual) : std::string("not given")));
      }
      if (present || !applies) continue;
      const bool required =
          spec.required || (spec.required_when && holds(*spec.required_when, settings));
      if (required)
        throw CaseError(fmt::format(
            "{}: missing required key '{}': expected {}{}, found no such key", where(parent),
            spec.path, spec.expectation(),
            spec.required_when ? " (required when " + spec.required_when->describe() + ")" : ""));
      json value =
          spec.computed_default ? spec.computed_default(settings, file_) : spec.default_value;
      if (!value.is_null()) (*section)[spec.leaf()] = std::move(value);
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
    throw CaseError(fmt::format(
        "{}: unknown key '{}'{}: expected one of the keys of {}: {}", where(path), path,
        suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)",
        parent.empty() ? std::string("the top level") : "'" + parent + "'", join(siblings, ", ")));
  }

  void check_range(const KeySpec& spec, const std::string& path, const json& v) const {
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(path, spec.expectation(), describe_found(v));
    const bool low = spec.min && (spec.min_exclusive ? x <= *spec.min : x < *spec.min);
    const bool high = spec.max && (spec.max_exclusive ? x >= *spec.max : x > *spec.max);
    if (low || high) fail(path, spec.expectation(), describe_found(v));
  }

  void check_allowed(const KeySpec& spec, const std::string& path, const json& v) const {
    if (!spec.allowed.empty() &&
        std::find(spec.allowed.begin(), spec.allowed.end(), v) == spec.allowed.end())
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
        if (!v.is_array()) wrong();
        for (const json& x : v) {
          if (!x.is_string()) wrong();
          check_allowed(spec, path, x);
        }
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

  void check_path(const KeySpec& spec, json& v) const {
    const fs::path given(v.get<std::string>());
    if (!spec.extensions.empty() && std::find(spec.extensions.begin(), spec.extensions.end(),
                                              given.extension().string()) == spec.extensions.end())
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

std::string KeySpec::leaf() const {
  return leaf_of(path);
}
std::string KeySpec::parent() const {
  return parent_of(path);
}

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
      e = "a list of strings" + (allowed.empty() ? "" : " from: " + join(allowed, ", "));
      break;
    case KeyType::Path:
      e = "the name of an existing file" +
          (extensions.empty() ? "" : " ending in " + join(extensions, " or "));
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
  std::size_t best_distance =
      std::max<std::size_t>(1, std::min<std::size_t>(3, leaf.size() / 3)) + 1;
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

void validate_case(const Schema& schema, nlohmann::json& settings, const fs::path& case_file,
                   const KeyOrigins& origins) {
  const Checker checker(schema, case_file, origins);
  if (!settings.is_object()) checker.fail("(top)", "a section of keys", describe_found(settings));
  checker.walk(settings, "");
  checker.check_choices(settings);
  checker.fill_defaults(settings);
  checker.check_choices(settings);  // sections created by defaults too
}

std::string describe_schema(const Schema& schema) {
  std::ostringstream out;
  for (const KeySpec& spec : schema.keys()) {
    std::string status;
    if (spec.required)
      status = "required";
    else if (spec.required_when)
      status = "required when " + spec.required_when->describe();
    else if (spec.computed_default)
      status = "default computed";
    else if (spec.type == KeyType::Section && !spec.default_value.is_null())
      status = "always present";
    else if (!spec.default_value.is_null())
      status = "default " + text_of(spec.default_value);
    else
      status = "optional";
    if (spec.default_value.is_string() && spec.default_value.get<std::string>().empty())
      status = "default \"\"";
    if (spec.when) status += "; only when " + spec.when->describe();
    if (spec.free) status += "; other keys passed on as they are";
    out << spec.path << "\n    " << spec.expectation() << "; " << status << "\n    " << spec.doc
        << "\n";
  }
  return out.str();
}

const Schema& case_schema() {
  static const Schema schema = build_case_schema();
  return schema;
}

}  // namespace fsilab
