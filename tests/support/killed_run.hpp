// A run killed without warning (SIGKILL: no handler, no last checkpoint) at whatever step it
// has reached resumes from the last checkpoint it left, and the resumed run's history equals
// the uninterrupted run's bitwise (issue 22). The checkpoints come every few steps and on the
// wall clock, so the kill may land between steps or in a checkpoint's write.
//
// On 2 ranks the case factors with UMFPACK (gathered on rank 0), named here although it is also
// solver.type auto's choice in 2D, because MUMPS would not do: it schedules its parallel factorization dynamically, so
// two uninterrupted 2-rank runs already differ at round-off (FSI3 level 0: drag 2e-15 by step 4, uy_A 1e-12 by step
// 160) and no restart could equal either bitwise. UMFPACK on 2 ranks repeats itself bit for bit.
#pragma once
#include "support/fsi1_coarse.hpp"
#include "support/interrupted_run.hpp"

#include <regex>

namespace fsilab::test {

struct KilledSetup {
  std::string strategy, dt, end;
  int ranks;
  long kill_after;  ///< history rows before the kill
  int interval;     ///< checkpoint_interval
};

/// FSI1 level 0 as a case file of its own (absolute mesh path), with UMFPACK on every rank count.
inline fs::path umfpack_case(const fs::path& dir) {
  const fs::path source = fs::path(FSILAB_SOURCE_DIR) / "benchmarks/cases/turek-hron/fsi1.yaml";
  std::ifstream in(source);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text = std::regex_replace(text, std::regex(R"(file: \.\./\.\./geometry/)"),
                            "file: " + (fs::path(FSILAB_SOURCE_DIR) / "benchmarks/geometry/").string());
  text = std::regex_replace(text, std::regex(R"(\n  type: auto[^\n]*)"), "\n  type: direct\n  direct package: UMFPACK");
  const fs::path file = dir.string() + "-case.yaml";
  std::ofstream(file) << text;
  return file;
}

inline std::string killed_arguments(const KilledSetup& s, const fs::path& case_file, const fs::path& dir) {
  const std::string section = s.strategy == "unified" ? "unified" : "coupling";
  return fmt::format(
      "run {} --level 0 --strategy {} --dt {} --end {} --set output.fields=false --set {}.checkpoint_interval={} "
      "--set output.checkpoint_minutes=0.0005 {} -o {}",
      case_file.string(), s.strategy, s.dt, s.end, section, s.interval, fsi1_coarse_march_sets(), dir.string());
}

/// Starts the run, SIGKILLs it (its ranks) once `after` rows are written; returns the status.
inline int killed_run(const std::string& command, int ranks, const fs::path& dir, long after) {
  return signalled_run(command, ranks, dir, after, SIGKILL, std::chrono::milliseconds(5), std::chrono::seconds(120));
}

inline void expect_killed_run_resumes_bitwise(const KilledSetup& s, const std::string& tag) {
  const fs::path whole = scratch(tag + "-whole"), cut = scratch(tag + "-cut");
  const fs::path case_file = umfpack_case(whole);
  const std::string run = launcher(s.ranks) + FSILAB_BINARY + " ";
  ASSERT_EQ(std::system((run + killed_arguments(s, case_file, whole) + " > " + whole.string() + ".log 2>&1").c_str()),
            0);
  const long total = rows(whole / "history.csv");

  const std::string command = run + killed_arguments(s, case_file, cut) + " > " + cut.string() + ".log 2>&1";
  EXPECT_NE(killed_run(command, s.ranks, cut, s.kill_after), 0);
  EXPECT_EQ(read_json(cut / "summary.json").at("status"), "failed");  // the summary a killed run leaves
  const long stopped = rows(cut / "history.csv");
  ASSERT_LT(stopped, total) << "the run ended before the kill reached it: lengthen it";
  ASSERT_TRUE(fs::exists(cut / "checkpoint.h5")) << "no checkpoint before the kill at step " << stopped;

  const std::string section = s.strategy == "unified" ? "unified" : "coupling";
  const std::string resume =
      run + killed_arguments(s, case_file, cut) + " --set " + section + ".restart=" + (cut / "checkpoint.h5").string();
  expect_resume_completes_the_whole_run(resume, whole, cut);
}

}  // namespace fsilab::test
