// Turek–Hron FSI1 under the unified continuum solver, through the whole pipeline (case file,
// one mesh with a phase per cell, problem fsi with strategy unified), on the case's level-0
// mesh, time-marched with dt = 0.25 s to t = 12 s (the inflow ramp ends at 2 s):
// * on one rank, it reaches the same steady state as the partitioned Aitken coupling with a
//   P1 solid on the same mesh and time step — the two strategies discretize the same
//   equations, so they may differ only by the coupling tolerance and the partitioned
//   solver's lumped interface traction (measured: drag 2.5e-6, lift 2.5e-4, uy_A 1.6e-3, ux_A 5e-4);
// * against the benchmark, the level-0 drag within 3 % (measured +1.9 %; the lift and uy_A
//   of this coarse wake are far off — benchmarks/RESULTS.md has the mesh study);
// * on two ranks, the quantities equal those of the same run on one rank to solver tolerance;
// * with GMRES + ILU(1) (per rank: block Jacobi on two) or GMRES + Teko's SIMPLEC on the
//   (u, p) blocks in place of the direct solve, the ramp's state is the direct solve's to the
//   Krylov tolerance, in as many Newton iterations or one more;
// * the split iteration (pressure, then momentum) diverges bare and converges under IQN-ILS,
//   to the coupled solve's state over the ramp, both iterated to 1e-8 (measured: uy_A 2.7e-7,
//   lift 4.0e-7, drag 4e-10 apart; at the default 1e-6 the coupled solve's own flag is 7e-5
//   off, since the increment norm is the flow's; 22 iterations per step against 7.25).
#include "core/case_file.hpp"
#include "core/run_record.hpp"
#include "coupling/partitioned_fsi.hpp"
#include "unified/run_unified.hpp"
#include "support/fsi1_coarse.hpp"
#include "support/strategy_run.hpp"
#include "support/world.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fsilab;
using test::world_size;

namespace {

nlohmann::json run(const std::string& strategy, MPI_Comm comm, const std::string& tag,
                   const std::vector<Override>& extra = {{"time.end", "12", "test"}}) {
  const std::string dir = std::string(FSILAB_TEST_OUTPUT_DIR) + "/fsi1-" + strategy + "-" + tag;
  std::vector<Override> overrides = test::fsi1_coarse_march();
  overrides.insert(overrides.end(), {{"strategy", strategy, "test"},
                                     {"time.dt", "0.25", "test"},
                                     {"fem.degree", "1", "test"},
                                     {"coupling.convergence.relative_tolerance", "1e-7", "test"},
                                     {"output.fields", "false", "test"},
                                     {"output.directory", dir, "test"}});
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  const CaseFile c = load_case(std::string(FSILAB_SOURCE_DIR) + "/benchmarks/cases/turek-hron/fsi1.yaml", overrides);
  return test::run_strategy(c, strategy, comm, dir);
}

}  // namespace

TEST(UnifiedFsi1, SameSteadyStateAsThePartitionedCoupling) {
  // On one rank only: the comparison is the same on two, which the 1 = 2 rank tests of each
  // solver (below, and coupling_fsi1_ranks_np2) cover at a fraction of the cost.
  if (world_size() > 1) GTEST_SKIP() << "one-rank comparison";
  const auto u = run("unified", MPI_COMM_WORLD, "np1"), p = run("aitken", MPI_COMM_WORLD, "np1");
  const std::pair<const char*, double> tolerance[] = {{"drag", 1e-4}, {"lift", 2e-3}, {"uy_A", 1e-2}, {"ux_A", 1e-2}};
  for (const auto& [name, tol] : tolerance) {
    const double vu = u[name]["value"], vp = p[name]["value"];
    std::printf("  %s: unified %.7e, aitken %.7e (relative difference %.1e)\n", name, vu, vp,
                std::abs(vu - vp) / std::abs(vp));
    EXPECT_NEAR(vu, vp, tol * std::abs(vp)) << name;
  }
  const double drag_error = u["drag"]["error"]["relative"];
  EXPECT_LT(std::abs(drag_error), 0.03);
  EXPECT_LE(u["nonlinear_iterations"]["max"].get<int>(), 10);
}

TEST(UnifiedFsi1, TwoRanksGiveTheOneRankResult) {
  if (world_size() == 1) GTEST_SKIP() << "needs two ranks";
  const auto world = run("unified", MPI_COMM_WORLD, "np2");
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  // Rank 0 alone repeats the run on a one-rank communicator.
  if (rank == 0) {
    const auto serial = run("unified", MPI_COMM_SELF, "np1-on-rank0");
    for (const char* name : {"ux_A", "uy_A", "drag", "lift"}) {
      const double a = world[name]["value"], b = serial[name]["value"];
      std::printf("  %s: 2 ranks %.12e, 1 rank %.12e\n", name, a, b);
      EXPECT_NEAR(a, b, 1e-8 * std::abs(b)) << name;
    }
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

TEST(UnifiedFsi1, KrylovSolvesReachTheDirectSolvesState) {
  const std::string np = "np" + std::to_string(world_size());
  const std::vector<Override> ramp = {{"time.end", "2", "test"}};
  const auto direct = run("unified", MPI_COMM_WORLD, np + "-direct", ramp);
  const int rank = test::world_rank();
  // ILU(1) of the whole matrix, and Teko's SIMPLEC on the (u, p) blocks the continuum declares.
  for (const char* preconditioner : {"ILU", "Teko"}) {
    std::vector<Override> krylov = ramp;
    for (const auto& [key, value] :
         {std::pair{"solver.type", "krylov"}, std::pair{"solver.fill_level", "1"},
          std::pair{"solver.tolerance", "1e-9"}, std::pair{"solver.restart", "100"},
          std::pair{"solver.max_iterations", "3000"}, std::pair{"solver.preconditioner", preconditioner}})
      krylov.push_back({key, value, "test"});
    const auto gmres = run("unified", MPI_COMM_WORLD, np + "-gmres-" + preconditioner, krylov);
    for (const char* name : {"ux_A", "uy_A", "drag", "lift"}) {
      const double a = gmres[name]["value"], b = direct[name]["value"];
      if (rank == 0) std::printf("  %s: GMRES + %s %.12e, direct %.12e\n", name, preconditioner, a, b);
      EXPECT_NEAR(a, b, 1e-6 * std::abs(b)) << name << " with " << preconditioner;
    }
    const int its_direct = direct["nonlinear_iterations"]["total"], its_gmres = gmres["nonlinear_iterations"]["total"];
    if (rank == 0)
      std::printf("  Newton iterations over the ramp: direct %d, GMRES + %s %d\n", its_direct, preconditioner,
                  its_gmres);
    EXPECT_LE(its_gmres, its_direct + 8) << preconditioner;  // one more per step at most
  }
}

TEST(UnifiedFsi1, SplitIterationConvergesOnlyWhenAccelerated) {
  // The pressure-first sweep alone diverges next to the compliant flag (its error map's
  // dominant eigenvalue is about -5 here, unified/split_relaxation.hpp); IQN-ILS on the sweep
  // as a fixed-point map converges, to the coupled Newton solve's state over the ramp.
  const std::string np = "np" + std::to_string(world_size());
  const std::vector<Override> ramp = {{"time.end", "2", "test"}, {"unified.tolerance", "1e-8", "test"}};
  const auto coupled = run("unified", MPI_COMM_WORLD, np + "-coupled", ramp);
  std::vector<Override> split = ramp;
  split.push_back({"unified.iteration", "split", "test"});
  split.push_back({"unified.max_iterations", "100", "test"});
  const auto accelerated = run("unified", MPI_COMM_WORLD, np + "-split-iqn", split);
  const int rank = test::world_rank();
  for (const char* name : {"ux_A", "uy_A", "drag", "lift"}) {
    const double a = accelerated[name]["value"], b = coupled[name]["value"];
    if (rank == 0) std::printf("  %s: split + IQN-ILS %.10e, coupled %.10e\n", name, a, b);
    EXPECT_NEAR(a, b, 1e-5 * std::abs(b)) << name;
  }
  EXPECT_EQ(accelerated["cut_backs"]["total"].get<int>(), 0);
  if (rank == 0)
    std::printf("  nonlinear iterations per step: coupled %.2f, split + IQN-ILS %.2f\n",
                coupled["nonlinear_iterations"]["mean"].get<double>(),
                accelerated["nonlinear_iterations"]["mean"].get<double>());

  split.push_back({"unified.split_relaxation", "none", "test"});
  split.push_back({"unified.max_cut_backs", "1", "test"});
  split.push_back({"time.end", "0.25", "test"});
  EXPECT_THROW(run("unified", MPI_COMM_WORLD, np + "-split-bare", split), Diverged);
}
