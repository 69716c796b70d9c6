#pragma once
// A JSON file the run wrote (summary.json, a script's output), read whole; a file that is
// missing or not JSON throws from nlohmann's parser, which names the position.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace fsilab::test {

inline nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

}  // namespace fsilab::test
