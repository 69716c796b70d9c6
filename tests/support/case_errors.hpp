#pragma once
// Bad case input as tests see it: a case written to the test's scratch folder, the message of
// the CaseError that loading it raises, and a check that the message names what it must.
#include "core/case_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

namespace fsilab::test {

inline std::filesystem::path write_case(const std::filesystem::path& directory, const std::string& name,
                                        const std::string& text) {
  const std::filesystem::path file = directory / name;
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << text;
  return file;
}

// The CaseError's message; fails the test if the case is accepted.
inline std::string error_of(const std::filesystem::path& file, const std::vector<Override>& overrides = {}) {
  try {
    load_case(file, overrides);
  } catch (const CaseError& e) {
    return e.what();
  }
  ADD_FAILURE() << file << " was accepted";
  return "";
}

inline void expect_contains(const std::string& message, std::initializer_list<std::string> parts) {
  for (const std::string& part : parts)
    EXPECT_NE(message.find(part), std::string::npos) << "message does not contain \"" << part << "\":\n  " << message;
}

}  // namespace fsilab::test
