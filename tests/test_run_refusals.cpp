// What the command line refuses before a run starts (issue 22), each with exit code 1 and a
// message naming the file and what does not match: a checkpoint of another case (another
// material, another mesh level, another strategy) or a damaged one, and an output directory
// that cannot be written. Runs the fsilab binary (FSILAB_BINARY), so CMake builds it first.
#include "support/fsi1_coarse.hpp"
#include "support/json_file.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

namespace fs = std::filesystem;

namespace {

struct Result {
  int status;
  std::string output;
};

/// fsilab's exit status and its output (stdout and stderr), from a clean environment (this test
/// is an MPI singleton, whose variables a child would take for its own).
Result run_fsilab(const std::string& arguments) {
  const std::string command = fmt::format("env -i PATH=/usr/bin:/bin HOME=/root {} {} 2>&1", FSILAB_BINARY, arguments);
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string output;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe.get())) output += buffer.data();
  const int status = pclose(pipe.release());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(FSILAB_TEST_OUTPUT_DIR) / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

const std::string fsi1_any =
    "run turek-hron/fsi1 --dt 0.25 --set output.fields=false " + fsilab::test::fsi1_coarse_march_sets();
const std::string fsi1 = fsi1_any + " --level 0 --strategy unified";

/// A two-step run's checkpoint, made once for the tests below.
const fs::path& checkpoint() {
  static const fs::path path = [] {
    const fs::path dir = scratch("written");
    const Result r = run_fsilab(fsi1 + " --end 0.5 -o " + dir.string());
    EXPECT_EQ(r.status, 0) << r.output;
    return dir / "checkpoint.h5";
  }();
  return path;
}

void expect_refused(const Result& r, const std::vector<std::string>& words) {
  EXPECT_EQ(r.status, 1) << r.output;
  for (const auto& w : words) EXPECT_NE(r.output.find(w), std::string::npos) << "no '" << w << "' in:\n" << r.output;
  EXPECT_EQ(r.output.find("step 1 "), std::string::npos) << "a step ran:\n" << r.output;
}

}  // namespace

TEST(RunRefusals, ACheckpointOfAnotherMaterial) {
  const fs::path dir = scratch("other-material");
  const Result r = run_fsilab(fmt::format("{} --end 1 --set fluid.mu=2 --set unified.restart={} -o {}", fsi1,
                                          checkpoint().string(), dir.string()));
  expect_refused(r,
                 {"unified.restart", checkpoint().string(), "another case", "fluid.mu: checkpoint 1.0, this case 2.0"});
  EXPECT_EQ(fsilab::test::read_json(dir / "summary.json").at("status"), "failed");
}

// The refusal is for what moves the solution: the chord's refresh policy only changes the
// path to each step's solution, so a checkpoint resumes under another one.
TEST(RunRefusals, NotACheckpointUnderAnotherChordPolicy) {
  const fs::path dir = scratch("other-chord");
  const Result r = run_fsilab(fmt::format("{} --end 1 --set unified.refactor_contraction=0.5 --set unified.restart={} -o {}",
                                          fsi1, checkpoint().string(), dir.string()));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("step 3 "), std::string::npos) << "no resumed step:\n" << r.output;
}

TEST(RunRefusals, ACheckpointOfAnotherMesh) {
  const Result r = run_fsilab(fmt::format("{} --end 1 --level 1 --strategy unified --set unified.restart={} -o {}",
                                          fsi1_any, checkpoint().string(), scratch("other-mesh").string()));
  expect_refused(r, {checkpoint().string(), "geometry.level: checkpoint 0, this case 1"});
}

TEST(RunRefusals, ACheckpointOfAnotherStrategy) {
  const Result r = run_fsilab(fmt::format("{} --end 1 --level 0 --strategy iqn-ils --set coupling.restart={} -o {}",
                                          fsi1_any, checkpoint().string(), scratch("other-strategy").string()));
  expect_refused(
      r, {"coupling.restart", checkpoint().string(), "strategy: checkpoint \"unified\", this case \"iqn-ils\""});
}

TEST(RunRefusals, ATruncatedCheckpoint) {
  const fs::path dir = scratch("truncated"), cut = dir.string() + ".h5";
  fs::copy_file(checkpoint(), cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, fs::file_size(cut) / 3);
  const Result r =
      run_fsilab(fmt::format("{} --end 1 --set unified.restart={} -o {}", fsi1, cut.string(), dir.string()));
  expect_refused(r, {"unified.restart", cut.string(), "truncated"});
}

TEST(RunRefusals, AnOutputDirectoryThatCannotBeCreated) {
  const fs::path blocker = scratch("blocker");
  std::ofstream(blocker) << "a file where the output's parent directory should be\n";
  const fs::path dir = blocker / "out";
  const Result r = run_fsilab(fmt::format("{} --end 1 -o {}", fsi1, dir.string()));
  expect_refused(r, {"cannot create the output directory", dir.string(), "output.directory"});
}

TEST(RunRefusals, AnOutputDirectoryThatCannotBeWritten) {
  // /proc exists and refuses new files, even to root (who passes any permission bits).
  const Result r = run_fsilab(fsi1 + " --end 1 -o /proc");
  expect_refused(r, {"the output directory /proc cannot be written", "output.directory"});
}
