#pragma once
/// Case files: YAML read by yaml-cpp into JSON, command-line overrides applied, then checked
/// against the schema (case_schema.hpp) and completed with its defaults. What comes out is the
/// whole case, so a run's summary.json can record exactly what ran.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace fsilab {

/// Bad input in a case: the message names the file, the key path (with the YAML line where
/// known), what was expected and what was found.
class CaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One `--set key.path=value`; `origin` is how the user wrote it, for messages.
struct Override {
  std::string path;
  std::string value;   ///< read as a YAML scalar, so "2" is an integer and "true" a boolean
  std::string origin;  ///< "--set geometry.level=2", "--level 2"
};

/// Parses "key.path=value"; throws CaseError on anything else.
Override parse_override(const std::string& text);

/// A case read, overridden, validated and completed.
struct CaseFile {
  std::filesystem::path file;       ///< absolute path of the YAML file
  std::filesystem::path directory;  ///< where its relative paths point from
  nlohmann::json settings;          ///< every key of the schema that applies, defaults filled
};

/// Reads and validates a case file. Overrides are applied before validation, so they are
/// validated too. Throws CaseError.
CaseFile load_case(const std::filesystem::path& file, const std::vector<Override>& overrides = {});

/// The file a case argument names: an existing path, or a built-in name such as
/// "verification/poisson-2d" for `<cases_dir>/verification/poisson-2d.yaml`. Throws CaseError.
std::filesystem::path find_case(const std::string& name_or_path, const std::filesystem::path& cases_dir);

struct CaseInfo {
  std::string name;  ///< built-in name: path under cases_dir without ".yaml"
  std::filesystem::path file;
  std::string description;
};

/// Every *.yaml under cases_dir (recursively), sorted by name. A file that cannot be read is
/// listed with the reason as its description rather than hidden.
std::vector<CaseInfo> list_cases(const std::filesystem::path& cases_dir);

}  // namespace fsilab
