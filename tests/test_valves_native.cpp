// The native valve case (benchmarks/cases/valves/native-2d.yaml) as a user runs it, on a coarse
// mesh for a few steps: the valve's quantities are in history.csv and summary.json, and the
// contact switch closes the valve when d_min is under the threshold (forced here by a
// threshold larger than the open valve's gap) and releases it when the next cycle starts
// (a cycle shortened to 10 ms), after which it stays open until the leaflets have parted.
#include "support/json_file.hpp"
#include "support/native2d_window.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

/// history.csv as columns by name.
std::map<std::string, std::vector<double>> read_history(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t i = 0; i < names.size() && std::getline(row, cell, ','); ++i)
      columns[names[i]].push_back(std::stod(cell));
  }
  return columns;
}

}  // namespace

TEST(ValvesNative, ReportsTheValveAndSwitchesContact) {
  const fs::path dir = fs::path(FSILAB_TEST_OUTPUT_DIR) / "native-2d";
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  const std::string command = fmt::format(
      "'{}' run '{}/benchmarks/cases/valves/native-2d.yaml' --dt 0.002 --end 0.02 -o '{}' {} "
      "--set output.fields=false > '{}.log' 2>&1",
      FSILAB_BINARY, FSILAB_SOURCE_DIR, dir.string(), fsilab::test::native2d_window_sets(), dir.string());
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "see " << dir.string() << ".log";

  auto h = read_history(dir / "history.csv");
  for (const char* column :
       {"d_min", "contact", "opening_area", "flow_rate", "pressure_drop", "von_mises_1", "von_mises_2", "min_quality"})
    ASSERT_EQ(h[column].size(), 10u) << column;
  // Closed from the first step to the release at t = 0.01, open (and not closed again) after.
  for (std::size_t n = 0; n < 10; ++n) {
    const double t = h["time"][n];
    const bool closed = t < 0.01 - 1e-12;
    EXPECT_EQ(h["contact"][n], closed ? 1.0 : 0.0) << "t = " << t;
    if (closed) EXPECT_EQ(h["opening_area"][n], 0.0);
    else EXPECT_GT(h["opening_area"][n], 0.03);  // the tips' gap, about 44 mm open
    EXPECT_GT(h["d_min"][n], 0.03);
  }
  const nlohmann::json summary = fsilab::test::read_json(dir / "summary.json");
  const auto& events = summary.at("quantities").at("valve_contact").at("events");
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].at("event"), "closed");
  EXPECT_NEAR(events[0].at("time").get<double>(), 0.002, 1e-12);
  EXPECT_EQ(events[1].at("event"), "released");
  EXPECT_NEAR(events[1].at("time").get<double>(), 0.01, 1e-12);
  EXPECT_TRUE(summary.at("quantities").contains("valve_phases"));
}
