// `fsilab compare` end to end, mostly on the verification cases, which need no FSI solver: a
// small grid is run, tabulated and charted; a rerun reuses every finished run; a sweep file
// names the same runs as the command line; a failed run is a row, not the end; bad arguments
// fail before any run starts. `fsilab run` without a case is such a sweep of FSI1, cut short.
// The chart scripts are also run on a synthetic sweep (stability map, time series), since the
// verification cases have no history or coupling to draw.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path output_dir = FSILAB_TEST_OUTPUT_DIR;  // this test's own
const fs::path charts_dir = fs::path(FSILAB_SOURCE_DIR) / "benchmarks" / "charts";

std::string read_file(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path write_file(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
  return file;
}

struct Result {
  int code = -1;
  std::string out, err;
};

// Runs a shell command in the test's output directory, its output kept under `tag`.
Result shell(const std::string& command, const std::string& tag) {
  fs::create_directories(output_dir);
  const std::string line = fmt::format("cd '{}' && {} > '{}.out' 2> '{}.err'", output_dir.string(), command, tag, tag);
  const int status = std::system(line.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(output_dir / (tag + ".out")),
          read_file(output_dir / (tag + ".err"))};
}

Result fsilab(const std::string& args, const std::string& tag) {
  return shell(fmt::format("'{}' {}", FSILAB_BINARY, args), tag);
}

void expect_contains(const std::string& text, std::initializer_list<std::string> parts) {
  for (const std::string& part : parts)
    EXPECT_NE(text.find(part), std::string::npos) << "does not contain \"" << part << "\":\n" << text;
}

bool is_png(const fs::path& file) {
  const std::string text = read_file(file);
  return text.size() > 1000 && text.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

// table.csv as rows of column -> text (quoted cells allowed, as the writer quotes reasons).
using Table = std::vector<std::map<std::string, std::string>>;
Table read_csv(const fs::path& file, std::vector<std::string>* header = nullptr) {
  std::istringstream in(read_file(file));
  std::vector<std::vector<std::string>> lines;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') cells.back() += line[++i];
      else if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) cells.emplace_back();
      else cells.back() += c;
    }
    lines.push_back(cells);
  }
  Table rows;
  if (lines.empty()) return rows;
  if (header != nullptr) *header = lines[0];
  for (std::size_t r = 1; r < lines.size(); ++r) {
    EXPECT_EQ(lines[r].size(), lines[0].size()) << "row " << r << " of " << file;
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < lines[0].size() && c < lines[r].size(); ++c) row[lines[0][c]] = lines[r][c];
    rows.push_back(row);
  }
  return rows;
}

std::map<std::string, fs::file_time_type> log_times(const fs::path& runs) {
  std::map<std::string, fs::file_time_type> times;
  for (const auto& entry : fs::directory_iterator(runs))
    times[entry.path().filename().string()] = fs::last_write_time(entry.path() / "run.log");
  return times;
}

}  // namespace

TEST(Compare, SweepsTabulatesChartsAndReusesFinishedRuns) {
  const fs::path dir = output_dir / "poisson";
  fs::remove_all(dir);
  const std::string p1 = "compare verification/poisson-2d --levels 0,1 --set fem.degree=1 -o poisson";
  const Result first = fsilab(p1 + " -j 2", "p1");
  ASSERT_EQ(first.code, 0) << first.out << first.err;
  expect_contains(first.out, {"reused 0 of 2 runs, ran 2"});
  // A second sweep into the same directory adds a second curve: the table gathers every run.
  const Result second = fsilab("compare verification/poisson-2d --levels 0,1 --set fem.degree=2 -o poisson", "p2");
  ASSERT_EQ(second.code, 0) << second.out << second.err;

  std::vector<std::string> header;
  const Table rows = read_csv(dir / "table.csv", &header);
  ASSERT_EQ(rows.size(), 4u) << read_file(dir / "table.csv");
  for (const char* column :
       {"run", "case", "strategy", "level", "variant", "status", "cells", "dofs", "steps", "linear_per_step",
        "wall_seconds", "cpu_seconds", "peak_rss_mb", "l2_error.value", "l2_error.value.rel_error",
        "h1_error.value.rel_error", "u_centre.value", "u_centre.value.rel_error"})
    EXPECT_NE(std::find(header.begin(), header.end(), column), header.end()) << column;
  EXPECT_EQ(std::find(header.begin(), header.end(), "dt"), header.end());  // a steady case

  // {degree: {level: row}}: each degree's errors fall as the mesh is refined, at about its rate.
  std::map<std::string, std::map<std::string, std::map<std::string, std::string>>> by;
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("status"), "completed");
    EXPECT_EQ(row.at("case"), "poisson-2d");
    EXPECT_EQ(row.at("strategy"), "unified");
    EXPECT_TRUE(fs::exists(dir / "runs" / row.at("run") / "summary.json"));
    by[row.at("variant")][row.at("level")] = row;
  }
  ASSERT_EQ(by.size(), 2u);
  for (const auto& [variant, levels] : by) {
    ASSERT_EQ(levels.size(), 2u) << variant;
    const auto& coarse = levels.at("0");
    const auto& fine = levels.at("1");
    EXPECT_EQ(std::stoll(fine.at("cells")), 4 * std::stoll(coarse.at("cells")));
    const double rate_factor = variant == "fem.degree=1" ? 3.0 : 6.0;  // 2^2 and 2^3, with room
    EXPECT_GT(std::stod(coarse.at("l2_error.value.rel_error")),
              rate_factor * std::stod(fine.at("l2_error.value.rel_error")))
        << variant;
  }
  EXPECT_GT(std::stoll(by.at("fem.degree=2").at("0").at("dofs")), std::stoll(by.at("fem.degree=1").at("0").at("dofs")));

  // table.md: a header, its rule and a row per run, printed at the end of the command.
  const std::string md = read_file(dir / "table.md");
  std::istringstream md_lines(md);
  int table_lines = 0;
  for (std::string line; std::getline(md_lines, line);)
    table_lines += line.rfind("| ", 0) == 0 || line.rfind("|---", 0) == 0;
  EXPECT_EQ(table_lines, 6) << md;
  expect_contains(md, {"| run | case | strategy | level | variant | status |", "fem.degree=2"});
  expect_contains(second.out, {md});
  EXPECT_TRUE(is_png(dir / "accuracy_vs_cost.png"));

  // The same sweep again: both runs are found finished, none is started (run.log untouched).
  const auto before = log_times(dir / "runs");
  const Result again = fsilab(p1, "p1_again");
  ASSERT_EQ(again.code, 0) << again.err;
  expect_contains(again.out, {"reused 2 of 2 runs, ran 0"});
  EXPECT_EQ(log_times(dir / "runs"), before);

  // Recorded runs elsewhere (a copy, as benchmarks/recorded/ keeps them): --tabulate rebuilds
  // the same table from them (record.py keeps no run.log) and starts nothing.
  const fs::path copy = output_dir / "recorded";
  fs::remove_all(copy);
  fs::create_directories(copy);
  fs::copy(dir / "runs", copy / "runs", fs::copy_options::recursive);
  fs::remove(copy / "runs" / fs::directory_iterator(copy / "runs")->path().filename() / "run.log");
  const Result tabulated = fsilab("compare --tabulate recorded --no-charts", "tabulate");
  ASSERT_EQ(tabulated.code, 0) << tabulated.err;
  EXPECT_EQ(read_file(copy / "table.csv"), read_file(dir / "table.csv"));
  EXPECT_EQ(log_times(dir / "runs"), before);
  EXPECT_NE(fsilab("compare --tabulate nowhere", "tabulate_nowhere").code, 0);
}

TEST(Compare, ASweepFileNamesTheSameRunsAsTheCommandLine) {
  const fs::path dir = output_dir / "sweep_file";
  fs::remove_all(dir);
  write_file(dir / "sweep.yaml",
             "case: verification/poisson-2d\nlevels: [0]\nset: {fem.degree: 1}\noutput: out\njobs: 2\n");
  const Result file = fsilab("compare --sweep sweep_file/sweep.yaml", "sweep_file");
  ASSERT_EQ(file.code, 0) << file.err;
  expect_contains(file.out, {"reused 0 of 1 runs, ran 1"});
  const Result line = fsilab(
      "compare verification/poisson-2d --levels 0 --set fem.degree=1 -o sweep_file/out --no-charts", "sweep_line");
  ASSERT_EQ(line.code, 0) << line.err;
  expect_contains(line.out, {"reused 1 of 1 runs, ran 0"});

  write_file(dir / "typo.yaml", "case: verification/poisson-2d\nlevles: [0]\n");
  const Result typo = fsilab("compare --sweep sweep_file/typo.yaml", "sweep_typo");
  EXPECT_EQ(typo.code, 1);
  expect_contains(typo.err, {"typo.yaml:2: levles: unknown key"});
}

TEST(Compare, AFailedRunIsARowNotTheEnd) {
  // Valid as a case (the .geo exists), but gmsh cannot read it: the run itself fails.
  const fs::path dir = output_dir / "failing";
  fs::remove_all(dir);
  write_file(dir / "broken.geo", "this is not a geometry;\n");
  const fs::path case_file =
      write_file(dir / "broken.yaml", "problem: poisson\ngeometry:\n  file: broken.geo\n  dim: 2\n");
  const Result r =
      fsilab(fmt::format("compare '{}' --levels 0,1 -o failing/out --no-charts", case_file.string()), "failing");
  EXPECT_EQ(r.code, 0) << r.err;
  const Table rows = read_csv(dir / "out" / "table.csv");
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("status"), "failed");
    EXPECT_FALSE(row.at("reason").empty());
  }
  expect_contains(read_file(dir / "out" / "table.md"), {"Not completed"});
}

TEST(Compare, BadArgumentsFailBeforeAnyRun) {
  const auto fails = [](const std::string& args, const std::string& tag, std::initializer_list<std::string> message) {
    fs::remove_all(output_dir / tag);
    const Result r = fsilab(fmt::format("compare {} -o {}", args, tag), tag);
    EXPECT_EQ(r.code, 1) << args;
    expect_contains(r.err, {"fsilab: error:"});
    expect_contains(r.err, message);
    EXPECT_FALSE(fs::exists(output_dir / tag / "runs")) << args;
  };
  fails("verification/poisson-2d --dt 0.1,0.05", "bad_dt", {"--dt 0.1,0.05", "no time section"});
  fails("verification/poisson-2d --levels 0,x", "bad_level", {"--levels 0,x", "geometry.level"});
  fails("verification/poisson-2d --strategies unified,bogus", "bad_strategy", {"bogus", "strategy"});
  fails("verification/poisson-2d --set output.directory=elsewhere", "bad_set", {"compare chooses"});
  fails("no-such-case", "bad_case", {"no-such-case", "not found"});
  fails("verification/poisson-2d -j 0", "bad_jobs", {"--jobs", "at least 1"});
}

// `fsilab run` without a case, the README's first command, whole: the steady FSI1 solve on the
// case's graded mesh under both strategies, the short table, the chart, the runs reused on a
// second call — and the numbers the README promises: each strategy within 2 % of the refined
// reference in all four quantities, the two within 1 % of each other.
TEST(Compare, RunWithoutACaseIsTheQuickComparison) {
  const fs::path dir = output_dir / "quick";
  fs::remove_all(dir);
  const Result r = fsilab("run -o quick", "quick");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  expect_contains(
      r.out, {"quick comparison", "steady state", "reused 0 of 2 runs, ran 2", "| strategy | level | status | steps |",
              "| unified | 0 | completed | 1 |", "| iqn-ils | 0 | completed | 1 |", "coupling its/step", "uy_A (error)",
              "drag (error)", "run --level 1", "accuracy_vs_cost.png"});
  const Table rows = read_csv(dir / "table.csv");
  ASSERT_EQ(rows.size(), 2u);
  std::map<std::string, std::map<std::string, double>> value;
  for (const auto& row : rows) {
    const std::string strategy = row.at("strategy");
    EXPECT_EQ(row.at("status"), "completed") << strategy;
    EXPECT_EQ(row.at("case"), "fsi1");
    EXPECT_EQ(row.at("steps"), "1");
    EXPECT_EQ(row.count("dt"), 0u) << "a steady solve has no time step";
    EXPECT_EQ(row.at("variant"), "fem.degree=1 time.steady=true");
    for (const char* q : {"ux_A", "uy_A", "drag", "lift"}) {
      const double error = std::stod(row.at(std::string(q) + ".value.rel_error"));
      std::printf("  %s %s: error %+.3f %%\n", strategy.c_str(), q, 100.0 * error);
      EXPECT_LT(std::abs(error), 0.02) << strategy << " " << q;
      value[q][strategy] = std::stod(row.at(std::string(q) + ".value"));
    }
  }
  for (auto& [q, by] : value) EXPECT_NEAR(by["iqn-ils"], by["unified"], 0.01 * std::abs(by["unified"])) << q;
  EXPECT_TRUE(is_png(dir / "accuracy_vs_cost.png"));

  const Result again = fsilab("run -o quick", "quick_again");
  ASSERT_EQ(again.code, 0) << again.err;
  expect_contains(again.out, {"reused 2 of 2 runs, ran 0"});
}

TEST(Compare, ChartScriptsDrawASyntheticSweep) {
  // A partitioned sweep as the FSI solvers will leave it: explicit coupling diverges at low
  // density ratio, the relaxed schemes converge in more iterations there.
  const fs::path dir = output_dir / "synthetic";
  fs::remove_all(dir);
  std::string csv =
      "run,case,strategy,level,dt,variant,status,coupling_per_step,nonlinear_per_step,cpu_"
      "seconds\n";
  int n = 0;
  for (const char* strategy : {"unified", "explicit", "aitken", "iqn-ils"})
    for (const char* rho : {"1", "10", "1000"})
      for (const char* dt : {"0.01", "0.005"}) {
        const bool diverged = std::string(strategy) == "explicit" && std::string(rho) != "1000";
        const bool unified = std::string(strategy) == "unified";
        csv +=
            fmt::format("r{},fsi3,{},0,{},solid.rho={},{},{},{},1.5\n", n++, strategy, dt, rho,
                        diverged ? "diverged" : "completed", unified ? 0 : 12.0 / std::stod(rho) + 2, unified ? 3 : 1);
      }
  write_file(dir / "table.csv", csv);
  // One run's history and summary, for the time series and the coupling iterations.
  write_file(dir / "runs" / "r6" / "history.csv",
             "step,time,nonlinear_iterations,linear_iterations,coupling_iterations,wall_seconds,drag\n"
             "1,0.01,1,5,7,0.1,440\n2,0.02,1,5,6,0.2,460\n3,0.03,1,5,5,0.3,450\n");
  write_file(dir / "runs" / "r6" / "summary.json",
             R"({"quantities": {"drag": {"mean": 450, "reference": {"mean": 457.3, "amplitude": 22.66}}}})");

  const std::string python = "/usr/bin/python3 '" + charts_dir.string() + "/";
  const Result map = shell(python + "stability_map.py' synthetic/table.csv --x solid.rho -o synthetic/rho.png", "map");
  EXPECT_EQ(map.code, 0) << map.err;
  EXPECT_TRUE(is_png(dir / "rho.png"));
  const Result missing = shell(python + "stability_map.py' synthetic/table.csv --x fluid.rho", "map_missing");
  EXPECT_NE(missing.code, 0);
  expect_contains(missing.err, {"fluid.rho"});

  const Result all = shell(python + "compare_charts.py' synthetic", "charts");
  EXPECT_EQ(all.code, 0) << all.err;
  for (const char* chart : {"stability_dt.png", "timeseries_drag.png", "coupling_iterations.png"})
    EXPECT_TRUE(is_png(dir / chart)) << chart;
  EXPECT_FALSE(fs::exists(dir / "accuracy_vs_cost.png"));  // no errors against a reference
}

// restat recomputes a run's quantities from its history: a synthetic run whose history is a
// sine of amplitude 2 and frequency 4 Hz about 1, against a periodic reference.
TEST(Compare, RestatRecomputesQuantitiesFromTheHistory) {
  const fs::path dir = output_dir / "restat";
  fs::remove_all(dir);
  std::string csv = "step,time,y\n";
  for (int n = 0; n <= 3000; ++n) {
    const double t = n * 1e-3;
    csv += fmt::format("{},{},{}\n", n, t, 1.0 + 2.0 * std::sin(2.0 * M_PI * 4.0 * t));
  }
  write_file(dir / "history.csv", csv);
  write_file(dir / "summary.json",
             R"({"status": "completed", "settings": {"coupling": {"reference": {"y": [1.0, 2.0, 4.0]}}},
                 "quantities": {"y": {"value": 1.0, "max": 3.0}}})");
  const Result r = fsilab("restat restat", "restat");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json q = nlohmann::json::parse(read_file(dir / "summary.json"))["quantities"]["y"];
  EXPECT_NEAR(q["mean"].get<double>(), 1.0, 1e-3);
  EXPECT_NEAR(q["amplitude"].get<double>(), 2.0, 1e-3);
  EXPECT_NEAR(q["frequency"].get<double>(), 4.0, 1e-2);
  EXPECT_EQ(q["max"].get<double>(), 3.0);  // the whole run's extremes are kept
  EXPECT_NE(fsilab("restat nowhere", "restat_nowhere").code, 0);
}
