// Restart of the partitioned FSI solver (coupling/partitioned_checkpoint.hpp): Turek–Hron FSI1
// on the level-0 mesh during the inflow ramp (dt = 0.25 s, P1 solid), where every step
// changes the state and the coupling needs several iterations. Four steps in one run must
// equal two steps, a checkpoint, and two more steps resumed from it: the final ux_A, uy_A,
// drag and lift to 1e-12 relative, and the coupling iterations of each resumed step exactly.
// The schemes are those whose history crosses steps: IQN-ILS reusing the columns of past
// steps, and Aitken starting each step from the last ω (first_omega: previous).
// That the comparison sees the history: the same restart from a copy of the checkpoint whose
// metadata lists no IQN-ILS columns takes other iteration counts and ends elsewhere (uy_A
// about 1e-7 apart, against the 1e-12 asked). On 2 ranks the 2-rank checkpoint is also resumed on 1 rank
// (interface entries move to the rank owning their solid vertex). A checkpoint of another
// case is refused with the file and what differs, and so is another dt unless
// coupling.restart_new_dt asks for it (then the clock goes on from the checkpoint's time).
#include "core/case_file.hpp"
#include "core/checkpoint_integrity.hpp"
#include "core/run_record.hpp"
#include "coupling/partitioned_fsi.hpp"
#include "support/fsi1_coarse.hpp"
#include "support/world.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

using namespace fsilab;
using test::rank_of;
using test::world_size;

namespace {

const std::string case_file = std::string(FSILAB_SOURCE_DIR) + "/benchmarks/cases/turek-hron/fsi1.yaml";
const char* names[] = {"ux_A", "uy_A", "drag", "lift"};

std::string directory(const std::string& tag) { return std::string(FSILAB_TEST_OUTPUT_DIR) + "/" + tag; }

struct Result {
  std::vector<double> values;     ///< names[]
  std::map<long, long> coupling;  ///< coupling iterations per step, from history.csv
  nlohmann::json summary;         ///< steps, iterations, cost, "resumed"
};

/// Steps and coupling iterations of history.csv (written by rank 0 of the run's communicator).
std::map<long, long> coupling_per_step(const std::string& dir) {
  const auto history = read_history(dir + "/history.csv");
  const std::vector<double>& steps = history.at("step");
  std::map<long, long> its;
  for (std::size_t i = 0; i < steps.size(); ++i)
    its[std::lround(steps[i])] = std::lround(history.at("coupling_iterations")[i]);
  return its;
}

Result run(MPI_Comm comm, const std::string& tag, const std::string& strategy, const std::string& end,
           const std::string& restart = "", const std::string& level = "0", const std::vector<Override>& more = {}) {
  const std::string dir = directory(tag);
  std::vector<Override> overrides = test::fsi1_coarse_march();
  overrides.insert(overrides.end(), {{"strategy", strategy, "test"},
                                     {"time.dt", "0.25", "test"},
                                     {"time.end", end, "test"},
                                     {"fem.degree", "1", "test"},
                                     {"geometry.level", level, "test"},
                                     {"coupling.iqn-ils.reused_steps", "2", "test"},
                                     {"coupling.aitken.first_omega", "previous", "test"},
                                     {"output.fields", "false", "test"},
                                     {"output.directory", dir, "test"}});
  if (!restart.empty()) overrides.push_back({"coupling.restart", restart, "test"});
  overrides.insert(overrides.end(), more.begin(), more.end());  // later entries win
  RunRecord record(comm, dir);
  coupling::run_fsi(load_case(case_file, overrides), record);
  Result r;
  r.summary = record.summary(RunStatus::completed, "");
  const nlohmann::json& q = r.summary["quantities"];
  record.finish(RunStatus::completed);
  for (const char* name : names) r.values.push_back(q[name]["value"]);
  MPI_Barrier(comm);  // history.csv is complete
  if (rank_of(comm) == 0) r.coupling = coupling_per_step(dir);
  return r;
}

/// Compares a resumed run with the whole one: quantities to `tolerance` relative, and (rank 0,
/// which read history.csv) the coupling iterations of steps 3 and 4.
void expect_same(const Result& whole, const Result& resumed, double tolerance, const std::string& what) {
  for (std::size_t i = 0; i < whole.values.size(); ++i) {
    const double a = whole.values[i], b = resumed.values[i];
    if (rank_of(MPI_COMM_WORLD) == 0)
      std::printf("  %s %s: whole %.15e, resumed %.15e (relative difference %.1e)\n", what.c_str(), names[i], a, b,
                  std::abs(a - b) / std::abs(a));
    EXPECT_NEAR(a, b, tolerance * std::abs(a)) << what << " " << names[i];
  }
  if (whole.coupling.empty()) return;  // not rank 0 of its run
  ASSERT_EQ(resumed.coupling.size(), 2u) << what << ": history.csv of the resumed run has steps 3 and 4 only";
  for (long n : {3L, 4L}) {
    if (rank_of(MPI_COMM_WORLD) == 0)
      std::printf("  %s step %ld: coupling iterations whole %ld, resumed %ld\n", what.c_str(), n, whole.coupling.at(n),
                  resumed.coupling.at(n));
    EXPECT_EQ(whole.coupling.at(n), resumed.coupling.at(n)) << what << " step " << n;
  }
}

/// A copy of `checkpoint` as a restart that forgot the IQN-ILS history would see it: its
/// metadata lists no columns (the column vectors stay in the file, unread). Rank 0 edits it.
void drop_iqn_columns(const std::string& checkpoint, const std::string& copy) {
  if (rank_of(MPI_COMM_WORLD) == 0) {
    std::filesystem::copy_file(checkpoint, copy, std::filesystem::copy_options::overwrite_existing);
    const hid_t file = H5Fopen(copy.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0) << copy;
    const hid_t old_set = H5Dopen2(file, "/metadata", H5P_DEFAULT);
    const hid_t old_space = H5Dget_space(old_set);
    std::string text(static_cast<std::size_t>(H5Sget_simple_extent_npoints(old_space)), '\0');
    H5Sclose(old_space);
    H5Dread(old_set, H5T_NATIVE_CHAR, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data());
    H5Dclose(old_set);
    nlohmann::json m = nlohmann::json::parse(text);
    m["scheme"]["column_steps"] = nlohmann::json::array();
    m["scheme"]["column_iterations"] = nlohmann::json::array();
    m["scheme_vectors"] = 0;
    text = m.dump();
    H5Ldelete(file, "/metadata", H5P_DEFAULT);
    const hsize_t size = text.size();
    const hid_t space = H5Screate_simple(1, &size, nullptr);
    const hid_t new_set = H5Dcreate2(file, "/metadata", H5T_STD_I8LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(new_set, H5T_NATIVE_CHAR, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data());
    H5Dclose(new_set);
    H5Sclose(space);
    // The edit is deliberate, so its checksum goes with it (a damaged file is refused).
    const std::uint64_t sum = checkpoint_integrity::text_hash(text);
    long long bits = 0;
    std::memcpy(&bits, &sum, sizeof bits);
    const hid_t attribute = H5Aopen(file, "metadata_checksum", H5P_DEFAULT);
    H5Awrite(attribute, H5T_NATIVE_LLONG, &bits);
    H5Aclose(attribute);
    H5Fclose(file);
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

std::string np() { return "np" + std::to_string(world_size()); }

/// Whole run, first half, and the second half resumed from its checkpoint, on all ranks.
void check_restart(const std::string& strategy) {
  const Result whole = run(MPI_COMM_WORLD, np() + "-" + strategy + "-whole", strategy, "1");
  const Result first = run(MPI_COMM_WORLD, np() + "-" + strategy + "-first-half", strategy, "0.5");
  const std::string checkpoint = directory(np() + "-" + strategy + "-first-half") + "/checkpoint.h5";
  const Result resumed = run(MPI_COMM_WORLD, np() + "-" + strategy + "-resumed", strategy, "1", checkpoint);
  expect_same(whole, resumed, 1e-12, strategy);
  // The resumed run's summary speaks for the whole run: its steps and iterations are the
  // whole run's, and its cost includes what the first half spent.
  EXPECT_EQ(resumed.summary["steps"], whole.summary["steps"]);
  EXPECT_EQ(resumed.summary["iterations"]["coupling"], whole.summary["iterations"]["coupling"]);
  EXPECT_EQ(resumed.summary["resumed"], (nlohmann::json{{"after_step", 2}, {"whole_run", true}}));
  EXPECT_TRUE(whole.summary["resumed"].is_null());
  EXPECT_GE(resumed.summary["cost"]["cpu_seconds"].get<double>(), first.summary["cost"]["cpu_seconds"].get<double>());
  if (world_size() > 1) {
    // Every rank resumes the 2-rank checkpoint alone (no rank idles in a barrier meanwhile):
    // the same state, up to the round-off of another partition's sums.
    const std::string tag = np() + "-" + strategy + "-resumed-np1-rank" + std::to_string(rank_of(MPI_COMM_WORLD));
    const Result serial = run(MPI_COMM_SELF, tag, strategy, "1", checkpoint);
    expect_same(whole, serial, 1e-7, strategy + " (resumed on 1 rank)");
  }
  if (strategy == "iqn-ils") {
    // The same restart, but the checkpoint forgets the columns of the past steps: the resumed
    // steps converge to another state within the coupling tolerance, which the comparison
    // above (1e-12) would have caught.
    const std::string forgetful = directory(np() + "-iqn-ils-first-half") + "/checkpoint-without-columns.h5";
    drop_iqn_columns(checkpoint, forgetful);
    const Result amnesiac = run(MPI_COMM_WORLD, np() + "-iqn-ils-resumed-without-columns", strategy, "1", forgetful);
    const double change = std::abs(amnesiac.values[1] - whole.values[1]) / std::abs(whole.values[1]);
    if (rank_of(MPI_COMM_WORLD) == 0) {
      std::printf(
          "  iqn-ils resumed without the columns: coupling iterations of steps 3, 4: %ld, %ld (whole run %ld, "
          "%ld); uy_A relative difference %.1e\n",
          amnesiac.coupling.at(3), amnesiac.coupling.at(4), whole.coupling.at(3), whole.coupling.at(4), change);
    }
    // The evidence is the state: iteration counts are small integers that may coincide (on
    // this case they did until the viscous limit joined delta1), a state off by more than
    // round-off may not.
    EXPECT_GT(change, 1e-10) << "dropping the IQN-ILS history should change uy_A by more than round-off";
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

}  // namespace

TEST(CouplingRestart, IqnIlsHalfRunCheckpointAndResumeEqualsTheWholeRun) { check_restart("iqn-ils"); }

TEST(CouplingRestart, AitkenHalfRunCheckpointAndResumeEqualsTheWholeRun) { check_restart("aitken"); }

TEST(CouplingRestart, ACheckpointOfAnotherCaseIsRefused) {
  const std::string checkpoint = directory(np() + "-iqn-ils-first-half") + "/checkpoint.h5";
  if (!std::filesystem::exists(checkpoint)) run(MPI_COMM_WORLD, np() + "-iqn-ils-first-half", "iqn-ils", "0.5");
  auto refusal = [&](const std::string& strategy, const std::string& level) {
    try {
      run(MPI_COMM_WORLD, np() + "-refused", strategy, "1", checkpoint, level);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string other_strategy = refusal("aitken", "0");
  if (rank_of(MPI_COMM_WORLD) == 0) std::printf("  %s\n", other_strategy.c_str());
  EXPECT_NE(other_strategy.find("coupling.restart: " + checkpoint), std::string::npos) << other_strategy;
  EXPECT_NE(other_strategy.find("strategy: checkpoint \"iqn-ils\", this case \"aitken\""), std::string::npos)
      << other_strategy;
  const std::string other_mesh = refusal("iqn-ils", "1");
  if (rank_of(MPI_COMM_WORLD) == 0) std::printf("  %s\n", other_mesh.c_str());
  EXPECT_NE(other_mesh.find("geometry.level: checkpoint 0, this case 1"), std::string::npos) << other_mesh;
}

TEST(CouplingRestart, ANewTimeStepIsRefusedUnlessAskedForAndThenKeepsTheClock) {
  // A time-step study may go on from a settled state with a smaller step; by accident it is an
  // error, since the resumed run would silently be another discretization.
  const std::string checkpoint = directory(np() + "-iqn-ils-first-half") + "/checkpoint.h5";
  if (!std::filesystem::exists(checkpoint)) run(MPI_COMM_WORLD, np() + "-iqn-ils-first-half", "iqn-ils", "0.5");
  const std::vector<Override> half_step = {{"time.dt", "0.125", "test"}};
  std::string refusal;
  try {
    run(MPI_COMM_WORLD, np() + "-dt-refused", "iqn-ils", "1", checkpoint, "0", half_step);
  } catch (const std::runtime_error& e) {
    refusal = e.what();
  }
  if (rank_of(MPI_COMM_WORLD) == 0) std::printf("  %s\n", refusal.c_str());
  EXPECT_NE(refusal.find("dt: checkpoint 0.25, this case 0.125"), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("coupling.restart_new_dt"), std::string::npos) << refusal;

  // Asked for with the checkpoint's own dt, the option changes nothing: the whole run again.
  const std::vector<Override> asked = {{"coupling.restart_new_dt", "true", "test"}};
  const Result whole = run(MPI_COMM_WORLD, np() + "-dt-whole", "iqn-ils", "1");
  const Result same = run(MPI_COMM_WORLD, np() + "-dt-same", "iqn-ils", "1", checkpoint, "0", asked);
  expect_same(whole, same, 1e-12, "restart_new_dt with the same dt");

  // With the new step: four steps of 0.125 after two of 0.25, ending at t = 1 on the clock.
  std::vector<Override> halved = half_step;
  halved.insert(halved.end(), asked.begin(), asked.end());
  const Result resumed = run(MPI_COMM_WORLD, np() + "-dt-halved", "iqn-ils", "1", checkpoint, "0", halved);
  EXPECT_EQ(resumed.summary["steps"], 2 + 4);
  EXPECT_EQ(resumed.summary["resumed"]["after_step"], 2);
  if (rank_of(MPI_COMM_WORLD) == 0) {
    const auto history = read_history(directory(np() + "-dt-halved") + "/history.csv");
    const std::vector<double> expected = {0.625, 0.75, 0.875, 1.0};
    ASSERT_EQ(history.at("time").size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(history.at("time")[i], expected[i], 1e-14);
  }
  // The resumed state is the fine step's: FSI1's slow ramp is quasi-steady, so the state at
  // t = 1 forgets the two coarse steps before it. Against the whole run at dt 0.125, the drag
  // and uy_A are ten times closer than the whole run at dt 0.25 is (measured: 60 to 120 times).
  const Result fine = run(MPI_COMM_WORLD, np() + "-dt-fine", "iqn-ils", "1", "", "0", half_step);
  for (std::size_t i :
       {1u, 2u}) {  // uy_A, drag; ux_A (5e-6 m) and lift (4e-3 N) are small here and remember the coarse steps
    const double off_resumed = std::abs(resumed.values[i] - fine.values[i]);
    const double off_coarse = std::abs(whole.values[i] - fine.values[i]);
    if (rank_of(MPI_COMM_WORLD) == 0)
      std::printf("  %s at t = 1: dt 0.125 %.6e, resumed 0.25 -> 0.125 %.6e, dt 0.25 %.6e\n", names[i], fine.values[i],
                  resumed.values[i], whole.values[i]);
    EXPECT_LT(off_resumed, 0.1 * off_coarse) << names[i];
  }
  MPI_Barrier(MPI_COMM_WORLD);
}
