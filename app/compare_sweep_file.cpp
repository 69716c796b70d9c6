// A sweep file for `fsilab compare --sweep FILE.yaml`: the fields of the command line in YAML.
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "app/compare.hpp"

namespace fsilab::app {

namespace fs = std::filesystem;

namespace {

using compare::UsageError;

std::string scalar(const YAML::Node& node, const std::string& where) {
  if (!node.IsScalar()) throw UsageError(where + ": expected a single value");
  return node.Scalar();
}

std::vector<std::string> scalars(const YAML::Node& node, const std::string& where) {
  std::vector<std::string> values;
  if (node.IsScalar()) return {node.Scalar()};
  if (!node.IsSequence()) throw UsageError(where + ": expected a value or a list of values");
  for (const YAML::Node& item : node) {
    if (!item.IsScalar()) throw UsageError(where + ": expected a list of values, found a nested one");
    values.push_back(item.Scalar());
  }
  return values;
}

}  // namespace

// A sweep file holds the fields of the command line (case, strategies, levels, dt, set, output,
// jobs); the command line replaces them, but --set adds to the file's. Paths in the file are
// relative to the file, as in a case file.
void compare::read_sweep_file(Options& o) {
  const fs::path file = o.sweep_file;
  const fs::path here = file.parent_path();
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw UsageError(fmt::format("{}: cannot read the sweep file: {}", file.string(), e.what()));
  }
  if (!root.IsMap()) throw UsageError(file.string() + ": expected a sweep: keys and values");
  std::vector<std::string> file_sets;
  for (const auto& entry : root) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "?";
    const std::string where = fmt::format("{}:{}: {}", file.string(), entry.first.Mark().line + 1, key);
    const YAML::Node& value = entry.second;
    const auto set_if_absent = [&](std::vector<std::string>& field) {
      if (field.empty()) field = scalars(value, where);
    };
    if (key == "case") {
      // A file beside the sweep file, else a built-in case name.
      const std::string name = scalar(value, where);
      if (o.case_name.empty()) o.case_name = fs::exists(here / name) ? (here / name).string() : name;
    } else if (key == "strategies") {
      set_if_absent(o.strategies);
    } else if (key == "levels") {
      set_if_absent(o.levels);
    } else if (key == "dt") {
      set_if_absent(o.dts);
    } else if (key == "set") {
      if (value.IsMap()) {
        for (const auto& kv : value) {
          const std::string name = scalar(kv.first, where);
          file_sets.push_back(name + "=" + scalar(kv.second, where + "." + name));
        }
      } else {
        file_sets = scalars(value, where);
      }
    } else if (key == "output") {
      if (o.output.empty()) o.output = (here / scalar(value, where)).string();
    } else if (key == "jobs") {
      if (o.jobs == 0) {
        try {
          o.jobs = value.as<int>();
        } catch (const YAML::Exception&) {
          throw UsageError(where + ": expected a whole number of runs at a time");
        }
        if (o.jobs < 1) throw UsageError(where + ": expected at least 1 run at a time");
      }
    } else {
      throw UsageError(
          fmt::format("{}: unknown key (expected case, strategies, levels, dt, set, output or jobs)", where));
    }
  }
  o.sets.insert(o.sets.begin(), file_sets.begin(), file_sets.end());
}

}  // namespace fsilab::app
