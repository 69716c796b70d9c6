// A run that diverges keeps its last good step for the post-mortem (issue 22): beside the
// status "diverged" and the cause (the failed step, its time and why) summary.json names the
// last accepted step, whose state is in checkpoint.h5 — its step and time — and, where the
// strategy writes fields, is the last time of fields.xdmf. The checkpoint is that step's state
// exactly: resumed, the run diverges again at the same step with the same cause (every residual
// in it to the last digit), and its history is the first run's bitwise, under the unified
// solver and IQN-ILS (whose carried columns are put back to the failed step's start).
// The case made to diverge is FSI1 with a flag 2000 times softer (solid.mu = 250 Pa, which
// validation accepts) under an inflow 3 times faster, at dt 50 ms without cut-backs: the flag
// folds, and within the first 0.3 s the unified iteration stops converging (step 6 when
// measured) and the partitioned solid's Newton fails (step 4).
// Runs the fsilab binary (FSILAB_BINARY), so CMake builds it first.
#include "core/checkpoint.hpp"
#include "core/run_record.hpp"
#include "support/fsi1_coarse.hpp"
#include "support/interrupted_run.hpp"

#include <regex>

namespace fs = std::filesystem;
using namespace fsilab::test;

namespace {

constexpr int kExitDiverged = 2;  // app/commands.hpp

std::string diverging(const std::string& strategy, const fs::path& dir, const std::string& extra = "") {
  const std::string no_cut_backs = strategy == "unified" ? "--set unified.max_cut_backs=0" : "";
  return launcher(1) + FSILAB_BINARY +
         fmt::format(
             " run turek-hron/fsi1 {} --level 0 --strategy {} --dt 0.05 --end 2 --set solid.mu=250 "
             "--set fluid.inflow.mean_velocity=0.6 {} --set output.fields=true --set output.interval=1000 {} -o {}",
             fsi1_coarse_march_sets(), strategy, no_cut_backs, extra, dir.string()) +
         " > " + dir.string() + ".log 2>&1";
}

int exit_status(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The last <Time Value="..."/> of an XDMF index.
double last_xdmf_time(const fs::path& xdmf) {
  std::ifstream in(xdmf);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::regex time(R"(<Time Value="([^"]+)\")");
  double last = -1.0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), time); it != std::sregex_iterator(); ++it)
    last = std::stod((*it)[1]);
  return last;
}

void expect_last_good_step_kept(const std::string& strategy, bool fields) {
  const std::string section = strategy == "unified" ? "unified" : "coupling";
  const fs::path dir = scratch(strategy);
  ASSERT_EQ(exit_status(diverging(strategy, dir)), kExitDiverged) << "see " << dir.string() << ".log";
  const nlohmann::json summary = read_json(dir / "summary.json");
  ASSERT_EQ(summary.at("status"), "diverged");
  const std::string reason = summary.at("reason");
  const long good = rows(dir / "history.csv");
  ASSERT_GE(good, 2) << "the case should take a few steps before it diverges: " << reason;
  EXPECT_EQ(reason.rfind(fmt::format("step {} (t = ", good + 1), 0), 0u) << reason;
  std::printf("  %s: %s\n", strategy.c_str(), reason.c_str());

  const nlohmann::json& last = summary.at("last_good");
  const auto history = fsilab::read_history(dir / "history.csv");
  EXPECT_EQ(last.at("step").get<long>(), good);
  EXPECT_EQ(last.at("time").get<double>(), history.at("time").back());
  ASSERT_TRUE(last.at("checkpoint").is_string()) << last.dump();
  const fs::path checkpoint = last.at("checkpoint").get<std::string>();
  EXPECT_EQ(checkpoint, dir / "checkpoint.h5");
  const fsilab::CheckpointState state = fsilab::read_checkpoint_state(checkpoint.string(), MPI_COMM_SELF);
  EXPECT_EQ(state.step, good);
  EXPECT_EQ(state.time, history.at("time").back());
  if (fields) {
    EXPECT_NEAR(last_xdmf_time(dir / "fields.xdmf"), history.at("time").back(), 1e-9);
  }

  // Resumed from it (in its directory, which keeps the rows up to the checkpoint's step).
  const auto first = untimed(dir / "history.csv");
  EXPECT_EQ(exit_status(diverging(strategy, dir, fmt::format("--set {}.restart={}", section, checkpoint.string()))),
            kExitDiverged);
  const nlohmann::json again = read_json(dir / "summary.json");
  EXPECT_EQ(again.at("status"), "diverged");
  EXPECT_EQ(again.at("reason"), reason);
  EXPECT_EQ(untimed(dir / "history.csv"), first);
}

}  // namespace

TEST(DivergedRun, UnifiedKeepsTheLastGoodStep) { expect_last_good_step_kept("unified", true); }

TEST(DivergedRun, IqnIlsKeepsTheLastGoodStep) { expect_last_good_step_kept("iqn-ils", false); }
