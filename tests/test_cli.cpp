// The command line as a user meets it: the built binary run in a shell, its exit code, what it
// prints and what it leaves in its output directory. Also the run record and progress line
// that every run writes through. No test here needs a working solver.
#include "core/progress.hpp"
#include "core/run_record.hpp"
#include "support/json_file.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using fsilab::test::read_json;
using nlohmann::json;

namespace {

const fs::path output_dir = fs::path(FSILAB_TEST_OUTPUT_DIR) / "cli";

std::string read_file(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Result {
  int code = -1;
  std::string out, err;
  fs::path dir;  ///< the working directory it ran in
};

// Runs `fsilab <args>` in a fresh working directory of its own, so that default output
// directories (out/<name>) land under the test's output, never in the source tree.
Result run_fsilab(const std::string& args, const std::string& tag) {
  Result r;
  r.dir = output_dir / tag;
  fs::remove_all(r.dir);
  fs::create_directories(r.dir);
  const std::string command =
      fmt::format("cd '{}' && '{}' {} > stdout.txt 2> stderr.txt", r.dir.string(), FSILAB_BINARY, args);
  const int status = std::system(command.c_str());
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(r.dir / "stdout.txt");
  r.err = read_file(r.dir / "stderr.txt");
  return r;
}

fs::path write_file(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
  return file;
}

void expect_contains(const std::string& text, std::initializer_list<std::string> parts) {
  for (const std::string& part : parts)
    EXPECT_NE(text.find(part), std::string::npos) << "does not contain \"" << part << "\":\n" << text;
}

}  // namespace

TEST(Cli, CasesListsTheVerificationCases) {
  const Result r = run_fsilab("cases", "cases");
  EXPECT_EQ(r.code, 0) << r.err;
  expect_contains(r.out, {"verification/poisson-2d", "verification/poisson-3d", "verification/elasticity-2d",
                          "verification/elasticity-3d", "Poisson"});
}

TEST(Cli, KeysListsTheSchema) {
  const Result r = run_fsilab("keys", "keys");
  EXPECT_EQ(r.code, 0) << r.err;
  expect_contains(r.out, {"geometry.level", "time.dt", "solver.type", "output.directory"});
}

TEST(Cli, HelpSucceeds) {
  const Result r = run_fsilab("run --help", "help");
  EXPECT_EQ(r.code, 0) << r.err;
  expect_contains(r.out, {"--strategy", "--level", "--dt", "--end", "--set", "-o"});
  EXPECT_EQ(r.out.find("kokkos"), std::string::npos);  // fsilab's help, not Kokkos'
  // Without a case, run is the README's quick comparison (run end to end in test_compare).
  expect_contains(r.out, {"Left out: the quick comparison", "FSI1", "out/quick-compare"});
}

TEST(Cli, BadCaseExitsOneAndStillWritesAFailedSummary) {
  const fs::path bad = write_file(output_dir / "inputs" / "bad_level.yaml",
                                  "problem: poisson\ngeometry:\n  generator: unit-box\n  dim: 2\n"
                                  "  h: 0.5\n  levle: 1\n");
  const Result r = run_fsilab(fmt::format("run '{}' -o run_out", bad.string()), "bad_case");
  EXPECT_EQ(r.code, 1);
  expect_contains(r.err, {"fsilab: error:", "bad_level.yaml:6", "geometry.levle", "did you mean 'geometry.level'"});
  const json summary = read_json(r.dir / "run_out" / "summary.json");
  EXPECT_EQ(summary["status"], "failed");
  expect_contains(summary["reason"].get<std::string>(), {"bad_level.yaml", "geometry.levle"});
  EXPECT_FALSE(fs::exists(r.dir / "run_out" / ".summary.json.tmp"));
}

TEST(Cli, MissingCaseWritesItsSummaryToTheDefaultDirectory) {
  const Result r = run_fsilab("run no-such-case", "missing_case");
  EXPECT_EQ(r.code, 1);
  expect_contains(r.err, {"fsilab: error:", "case 'no-such-case' not found"});
  EXPECT_EQ(read_json(r.dir / "out" / "no-such-case" / "summary.json")["status"], "failed");
}

TEST(Cli, NamedOverridesAreValidatedAsKeys) {
  const Result level = run_fsilab("run verification/poisson-2d --level -1 -o o", "bad_level");
  EXPECT_EQ(level.code, 1);
  expect_contains(level.err, {"--level -1", "geometry.level", "expected an integer >= 0"});
  EXPECT_EQ(read_json(level.dir / "o" / "summary.json")["status"], "failed");

  const Result strategy = run_fsilab("run verification/poisson-2d --strategy relaxed -o o", "bad_strategy");
  EXPECT_EQ(strategy.code, 1);
  expect_contains(strategy.err, {"--strategy relaxed", "strategy", "aitken", "found the string 'relaxed'"});

  const Result dt = run_fsilab("run verification/poisson-2d --dt 0.1 -o o", "dt_without_end");
  EXPECT_EQ(dt.code, 1);
  expect_contains(dt.err, {"missing required key 'time.end'"});
}

TEST(Cli, BadSetSyntaxFails) {
  const Result r = run_fsilab("run verification/poisson-2d --set geometry.level -o o", "bad_set");
  EXPECT_EQ(r.code, 1);
  expect_contains(r.err, {"fsilab: error:", "--set geometry.level", "expected key.path=value"});
}

TEST(Cli, UnknownCommandOrOptionFails) {
  const Result command = run_fsilab("frobnicate", "unknown_command");
  EXPECT_EQ(command.code, 1);
  expect_contains(command.err, {"fsilab: error:", "unknown command 'frobnicate'"});

  const Result option = run_fsilab("run --frobnicate", "unknown_option");
  EXPECT_EQ(option.code, 1);
  expect_contains(option.err, {"fsilab: error:", "--frobnicate"});

  const Result none = run_fsilab("", "no_command");
  EXPECT_EQ(none.code, 1);
  expect_contains(none.err, {"fsilab: error:"});
}

// Whatever the solver does (it may not exist yet), the summary records the resolved case with
// the overrides in it, and the exit code agrees with the status.
TEST(Cli, RunRecordsTheResolvedCase) {
  const Result r = run_fsilab("run verification/poisson-2d --set geometry.h=0.5 --set fem.degree=1 -o o", "resolved");
  const json summary = read_json(r.dir / "o" / "summary.json");
  EXPECT_EQ(summary["case"], "poisson-2d");
  EXPECT_EQ(summary["strategy"], "unified");
  EXPECT_DOUBLE_EQ(summary["settings"]["geometry"]["h"].get<double>(), 0.5);
  EXPECT_EQ(summary["settings"]["output"]["directory"], "o");
  EXPECT_EQ(summary["mpi_ranks"], 1);
  const std::string status = summary["status"];
  EXPECT_EQ(r.code, status == "completed" ? 0 : status == "diverged" ? 2 : 1) << r.err;
}

// ---- the run record -------------------------------------------------------------------------

TEST(RunRecord, ProvisionalSummaryIsFailedUntilTheRunFinishes) {
  const fs::path dir = output_dir / "record_provisional";
  fs::remove_all(dir);
  {
    fsilab::RunRecord record(MPI_COMM_WORLD, dir);
    const json early = read_json(dir / "summary.json");
    EXPECT_EQ(early["status"], "failed");
    expect_contains(early["reason"].get<std::string>(), {"did not finish"});
  }  // destroyed without finish(): an unhandled error
  const json late = read_json(dir / "summary.json");
  EXPECT_EQ(late["status"], "failed");
  expect_contains(late["reason"].get<std::string>(), {"without finishing"});
}

TEST(RunRecord, SummaryHasTheKeysOfTheDesign) {
  const fs::path dir = output_dir / "record_summary";
  fs::remove_all(dir);
  fsilab::RunRecord record(MPI_COMM_WORLD, dir);
  record.set_case("demo", "aitken", json{{"name", "demo"}});
  record.set_mesh(200, 121, {{"u", 242}, {"p", 121}});
  for (long step = 1; step <= 3; ++step) {
    auto timer = record.phase("solve");
    fsilab::StepReport report;
    report.step = step;
    report.time = 0.1 * step;
    report.iterations = {2 * step, 10 * step, step};
    record.end_step(report);
  }
  { auto timer = record.phase("output"); }
  record.set_quantity("uy_A", {{"value", 1.5}, {"reference", {{"value", 1.4}}}});
  record.finish(fsilab::RunStatus::completed);

  const json s = read_json(dir / "summary.json");
  EXPECT_EQ(s["case"], "demo");
  EXPECT_EQ(s["strategy"], "aitken");
  EXPECT_EQ(s["settings"]["name"], "demo");
  EXPECT_EQ(s["mesh"]["cells"], 200);
  EXPECT_EQ(s["mesh"]["dofs"]["p"], 121);
  EXPECT_EQ(s["status"], "completed");
  EXPECT_TRUE(s["reason"].is_null());
  EXPECT_EQ(s["steps"], 3);
  EXPECT_EQ(s["iterations"]["nonlinear"]["total"], 12);
  EXPECT_DOUBLE_EQ(s["iterations"]["linear"]["mean"].get<double>(), 20.0);
  EXPECT_EQ(s["iterations"]["coupling"]["max"], 3);
  EXPECT_EQ(s["cost"]["steps"], 3);
  EXPECT_EQ(s["cost"]["phases"]["solve"]["calls"], 3);
  EXPECT_EQ(s["cost"]["phases"]["output"]["calls"], 1);
  for (const char* key : {"wall_seconds", "cpu_seconds", "peak_rss_mb"})
    EXPECT_GE(s["cost"][key].get<double>(), 0.0) << key;
  EXPECT_GT(s["cost"]["peak_rss_mb"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(s["quantities"]["uy_A"]["value"].get<double>(), 1.5);
  EXPECT_EQ(s["mpi_ranks"], 1);

  record.finish(fsilab::RunStatus::failed, "too late");  // the first ending stands
  EXPECT_EQ(read_json(dir / "summary.json")["status"], "completed");
}

TEST(RunRecord, HistoryColumnsAreFixedByTheFirstRow) {
  const fs::path dir = output_dir / "record_history";
  fs::remove_all(dir);
  fsilab::RunRecord record(MPI_COMM_WORLD, dir);
  fsilab::StepReport first{1, 0.5, {3, 40, 0}, {{"drag", 1.25}, {"lift", -0.5}}};
  record.end_step(first);
  fsilab::StepReport second{2, 1.0, {2, 30, 0}, {{"lift", 0.25}}};
  record.end_step(second);
  fsilab::StepReport third{3, 1.5, {2, 30, 0}, {{"pressure", 1.0}}};
  EXPECT_THROW(record.end_step(third), std::logic_error);
  record.finish(fsilab::RunStatus::completed);

  std::istringstream csv(read_file(dir / "history.csv"));
  std::string header, row1, row2, extra;
  std::getline(csv, header);
  std::getline(csv, row1);
  std::getline(csv, row2);
  EXPECT_EQ(header,
            "step,time,nonlinear_iterations,linear_iterations,coupling_iterations,"
            "wall_seconds,drag,lift");
  EXPECT_EQ(row1.substr(0, 11), "1,0.5,3,40,");
  EXPECT_EQ(row1.substr(row1.size() - 10), ",1.25,-0.5");
  EXPECT_EQ(row2.substr(row2.size() - 6), ",,0.25");  // drag left out: an empty cell
  EXPECT_FALSE(std::getline(csv, extra) && !extra.empty());
}

TEST(RunRecord, DivergedAndFailedRunsKeepTheirReason) {
  const fs::path dir = output_dir / "record_failed";
  fs::remove_all(dir);
  fsilab::RunRecord record(MPI_COMM_WORLD, dir);
  record.fail("the mesh folded at cell 17");
  EXPECT_EQ(record.status(), fsilab::RunStatus::failed);
  const json s = read_json(dir / "summary.json");
  EXPECT_EQ(s["status"], "failed");
  EXPECT_EQ(s["reason"], "the mesh folded at cell 17");
  EXPECT_EQ(fsilab::to_string(fsilab::RunStatus::diverged), "diverged");
}

TEST(Progress, LineShowsStepTimeIterationsAndEta) {
  std::ostringstream out;
  fsilab::Progress progress(MPI_COMM_WORLD, 2.0, 0, out, 1.0);
  fsilab::StepReport report{10, 0.5, {3, 41, 0}, {}};
  const std::string line = progress.line(report, 30.0);
  expect_contains(line,
                  {"step 10", "t 0.5 / 2", "(25.0%)", "nonlinear 3", "linear 41", "elapsed 0:00:30", "ETA 0:01:30"});
  EXPECT_EQ(line.find("coupling"), std::string::npos);  // none in this solver

  progress.update(report);              // the first step is always shown
  progress.update({11, 0.55, {}, {}});  // within the interval: not shown
  progress.update({40, 2.0, {}, {}});   // the last step is always shown
  const std::string shown = out.str();
  EXPECT_NE(shown.find("step 10"), std::string::npos);
  EXPECT_EQ(shown.find("step 11"), std::string::npos);
  EXPECT_NE(shown.find("step 40"), std::string::npos);
  EXPECT_EQ(fsilab::format_duration(3725), "1:02:05");
}

// A run resumed at step 500 of 1000 that has taken 60 s for 100 more steps has 4 minutes to
// go, not the 40 s its 60 % of the whole run would give.
TEST(Progress, ResumedRunCountsFromTheStepItTookOver) {
  std::ostringstream out;
  fsilab::Progress progress(MPI_COMM_WORLD, 10.0, 1000, out, 1.0);
  progress.resumed_from(500, 5.0);
  const std::string line = progress.line({600, 6.0, {}, {}}, 60.0);
  expect_contains(line, {"step 600", "t 6 / 10", "(60.0%)", "ETA 0:04:00"});
}
