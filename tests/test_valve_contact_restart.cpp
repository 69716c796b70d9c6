// The 2D native valve restarted after contact (issue 22): the run resumed from a checkpoint
// written while the valve is closed, and from one written after its release, has the history
// of the uninterrupted run bitwise. Contact rebuilds the mesh motion on the mesh as it stands
// (UnifiedContinuum::follow_phases), so that mesh — its reference configuration — is part of
// the state a checkpoint must carry: rebuilt from the restored, later mesh instead, the
// fluid's mesh moves otherwise.
// The window as in valves_native: a coarse mesh, dt 2 ms, a contact threshold larger than the
// open valve's gap (closed after step 1), a cycle of 10 ms (released at step 5), 10 steps;
// the quality smoother's threshold so close to 1 that it runs after the release, so that its
// count (a history column, carried through the checkpoint) is compared too.
// Runs the fsilab binary (FSILAB_BINARY), so CMake builds it first.
#include "core/run_record.hpp"
#include "support/interrupted_run.hpp"
#include "support/native2d_window.hpp"

namespace fs = std::filesystem;
using namespace fsilab::test;

namespace {

std::string valve_run(const std::string& end, const fs::path& dir) {
  return launcher(1) + FSILAB_BINARY +
         fmt::format(
             " run {}/benchmarks/cases/valves/native-2d.yaml --dt 0.002 --end {} {} "
             "--set output.fields=false --set unified.quality_threshold=0.99 -o {}",
             FSILAB_SOURCE_DIR, end, native2d_window_sets(), dir.string());
}

/// Runs to `cut_end` (its checkpoint at the end), resumes in the same directory to the whole
/// window's end, and expects the whole run's history.
void expect_resume_after(const std::string& cut_end, const fs::path& whole, const std::string& tag) {
  const fs::path cut = scratch(tag);
  ASSERT_EQ(std::system((valve_run(cut_end, cut) + " > " + cut.string() + ".log 2>&1").c_str()), 0);
  expect_resume_completes_the_whole_run(
      valve_run("0.02", cut) + " --set unified.restart=" + (cut / "checkpoint.h5").string(), whole, cut);
}

}  // namespace

TEST(ValveContactRestart, ResumesBitwiseWhileClosedAndAfterTheRelease) {
  const fs::path whole = scratch("whole");
  ASSERT_EQ(std::system((valve_run("0.02", whole) + " > " + whole.string() + ".log 2>&1").c_str()), 0);
  const auto h = fsilab::read_history(whole / "history.csv");
  ASSERT_EQ(h.at("contact").size(), 10u);
  ASSERT_EQ(h.at("contact")[2], 1.0) << "closed at step 3, where the first checkpoint is";
  ASSERT_EQ(h.at("contact")[6], 0.0) << "released by step 7, where the second is";
  ASSERT_GT(h.at("quality_smoothings")[6], 0.0) << "the smoother has run by the second checkpoint";
  expect_resume_after("0.006", whole, "cut-closed");
  expect_resume_after("0.014", whole, "cut-released");
}
