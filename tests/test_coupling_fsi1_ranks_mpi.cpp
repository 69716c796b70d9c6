// The partitioned FSI solver on several ranks (coupling/interface_map.hpp,
// coupling/partitioned_fsi.hpp), on the Turek–Hron FSI1 mesh (level 0), whose fluid and solid
// regions are partitioned independently, so that an interface vertex and its twin may lie on
// different ranks:
//  * the solid's interface displacement reaches every fluid vertex of the interface on every
//    rank, owned or ghost, with the value at its twin;
//  * the traction the solid receives integrates to the fluid's total interface force (to
//    round-off), for a P1 and a P2 solid: the lumping sees the facets of other ranks;
//  * FSI1 itself (Aitken, dt = 0.25 s, two steps, P2 solid) on several ranks gives the
//    quantities (ux_A, uy_A, drag, lift, the largest interface displacement) of the same run
//    on one rank to 1e-8 relative, with the same coupling and Newton iteration counts.
#include "core/case_file.hpp"
#include "core/mesh_region.hpp"
#include "core/mesh_source.hpp"
#include "core/partition.hpp"
#include "core/probe.hpp"
#include "core/run_record.hpp"
#include "coupling/interface_map.hpp"
#include "coupling/partitioned_fsi.hpp"
#include "support/fsi1_coarse.hpp"
#include "support/fsi_regions.hpp"
#include "support/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

using namespace fsilab;
using test::interface_of;
using test::rank_of;
using test::Regions;
using test::split_regions;
using test::world_size;

namespace {

const std::string case_file = std::string(FSILAB_SOURCE_DIR) + "/benchmarks/cases/turek-hron/fsi1.yaml";

void split_fsi1(Regions& r, MPI_Comm comm) {
  std::vector<std::pair<std::string, std::string>> coarse;
  for (const Override& o : test::fsi1_coarse_march()) coarse.push_back({o.path, o.value});
  split_regions(case_file, r, comm, coarse);
}

/// A smooth field that no two interface vertices share.
double field(const double* x, int k) { return k == 0 ? std::sin(7.0 * x[0]) + x[1] : std::cos(5.0 * x[1]) * x[0]; }

/// (x, y, rank) of each of `vertices`, from every rank, on rank 0.
std::vector<double> positions_on_root(const Mesh& mesh, const std::vector<int>& vertices) {
  std::vector<double> mine;
  for (int v : vertices) mine.insert(mine.end(), {mesh.vertex(v)[0], mesh.vertex(v)[1], double(rank_of(mesh.comm))});
  int n = static_cast<int>(mine.size());
  std::vector<int> counts(static_cast<std::size_t>(world_size())), offsets(counts.size() + 1, 0);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  for (std::size_t q = 0; q < counts.size(); ++q) offsets[q + 1] = offsets[q] + counts[q];
  std::vector<double> all(static_cast<std::size_t>(offsets.back()));
  MPI_Gatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  return all;
}

/// How many interface vertices have their fluid and solid twins owned by different ranks
/// (on rank 0; the regions copy the parent's coordinates, so twins match exactly).
int split_twins(const Regions& r, const coupling::InterfaceMap& imap) {
  const std::vector<double> f = positions_on_root(r.fluid, imap.fluid_owned_vertices());
  const std::vector<double> s = positions_on_root(r.solid, imap.solid_vertices());
  std::map<std::pair<double, double>, double> solid_owner;
  for (std::size_t i = 0; i < s.size(); i += 3) solid_owner[{s[i], s[i + 1]}] = s[i + 2];
  int split = 0;
  for (std::size_t i = 0; i < f.size(); i += 3) split += solid_owner.at({f[i], f[i + 1]}) != f[i + 2];
  return split;
}

long long sum_over_world(long long v) {
  long long s = 0;
  MPI_Allreduce(&v, &s, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  return s;
}

}  // namespace

TEST(InterfaceMapRanks, DisplacementReachesEveryFluidVertexOfTheInterface) {
  Regions r;
  split_fsi1(r, MPI_COMM_WORLD);
  const FunctionSpace V(r.solid, 2, 2);
  const coupling::InterfaceMap imap = interface_of(r, V);
  la::Vector u(V.owned_map());
  V.interpolate(u, [](const std::array<double, 3>& x, int k) { return field(x.data(), k); });
  coupling::InterfaceVector x = imap.new_vector();
  imap.gather_solid(V, u, x.local());
  EXPECT_EQ(x.global_size(), 2 * imap.global_size());

  std::vector<double> at_fluid(r.fluid.x.size(), 0.0);
  imap.scatter_to_fluid_vertices(x, at_fluid);
  for (const int v : imap.fluid_vertices())
    for (int k = 0; k < 2; ++k)
      EXPECT_NEAR(at_fluid[static_cast<std::size_t>(v) * 2 + k], field(r.fluid.vertex(v), k), 1e-11);

  // Every fluid vertex on a local interface facet is served (ghosts included), and each
  // interface vertex is owned by exactly one fluid rank.
  const std::set<int> served(imap.fluid_vertices().begin(), imap.fluid_vertices().end());
  const int tag = r.fluid.names.facet_tag("interface");
  for (int f = 0; f < r.fluid.num_facets(); ++f) {
    if (r.fluid.facet_marker[f] != tag) continue;
    for (int a = 0; a < 2; ++a) EXPECT_TRUE(served.count(r.fluid.facets[2 * static_cast<std::size_t>(f) + a]));
  }
  EXPECT_EQ(sum_over_world(static_cast<long long>(imap.fluid_owned_vertices().size())), imap.global_size());
  EXPECT_EQ(sum_over_world(imap.local_size()), imap.global_size());

  // The case is a test of the cross-rank transfer only if some twins lie on different ranks.
  const int split = split_twins(r, imap);
  if (rank_of(MPI_COMM_WORLD) == 0) {
    std::printf("  %d interface vertices, %d with fluid and solid twins on different ranks\n", imap.global_size(),
                split);
    if (world_size() > 1) {
      EXPECT_GT(split, 0);
    }
  }
}

TEST(InterfaceMapRanks, SolidReceivesTheFluidsTotalInterfaceForce) {
  Regions r;
  split_fsi1(r, MPI_COMM_WORLD);
  for (int degree : {1, 2}) {
    const FunctionSpace V(r.solid, degree, 2);
    const coupling::InterfaceMap imap = interface_of(r, V);
    const std::vector<int>& owned = imap.fluid_owned_vertices();
    Eigen::VectorXd forces(static_cast<Eigen::Index>(owned.size()) * 2);
    double total[2] = {0, 0};
    for (std::size_t i = 0; i < owned.size(); ++i)
      for (int k = 0; k < 2; ++k) {
        forces[static_cast<Eigen::Index>(i) * 2 + k] = field(r.fluid.vertex(owned[i]), k);
        total[k] += forces[static_cast<Eigen::Index>(i) * 2 + k];
      }
    MPI_Allreduce(MPI_IN_PLACE, total, 2, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    la::Vector traction(V.owned_map()), ghosted(V.overlap_map());
    imap.forces_to_traction(forces, traction);
    V.to_ghosted(traction, ghosted);
    const std::vector<double> received = boundary_integral(V, ghosted, {r.solid.names.facet_tag("interface")});
    for (int k = 0; k < 2; ++k) {
      if (rank_of(MPI_COMM_WORLD) == 0)
        std::printf("  P%d, component %d: fluid total %.15e, solid receives %.15e\n", degree, k, total[k], received[k]);
      EXPECT_NEAR(received[k], total[k], 1e-12 * (std::abs(total[0]) + std::abs(total[1]))) << "P" << degree;
    }
  }
}

namespace {

nlohmann::json run_fsi1(MPI_Comm comm, const std::string& tag) {
  const std::string dir = std::string(FSILAB_TEST_OUTPUT_DIR) + "/fsi1-aitken-" + tag;
  std::vector<Override> overrides = test::fsi1_coarse_march();
  overrides.insert(overrides.end(), {{"strategy", "aitken", "test"},
                                     {"time.dt", "0.25", "test"},
                                     {"time.end", "0.5", "test"},
                                     {"fem.degree", "2", "test"},
                                     {"output.fields", "false", "test"},
                                     {"output.directory", dir, "test"}});
  const CaseFile c = load_case(case_file, overrides);
  RunRecord record(comm, dir);
  coupling::run_fsi(c, record);
  nlohmann::json q = record.summary(RunStatus::completed, "")["quantities"];
  record.finish(RunStatus::completed);
  return q;
}

}  // namespace

TEST(CouplingFsi1Ranks, SeveralRanksGiveTheOneRankResult) {
  if (world_size() == 1) GTEST_SKIP() << "needs several ranks";
  const auto world = run_fsi1(MPI_COMM_WORLD, "np" + std::to_string(world_size()));
  // Every rank repeats the run alone (no rank idles in a barrier meanwhile) and compares.
  const int rank = rank_of(MPI_COMM_WORLD);
  const auto alone = run_fsi1(MPI_COMM_SELF, "np1-rank" + std::to_string(rank));
  for (const char* name : {"ux_A", "uy_A", "drag", "lift", "u_interface_max", "x_interface_max"}) {
    const double a = world[name]["value"], b = alone[name]["value"];
    if (rank == 0)
      std::printf("  %s: %d ranks %.12e, 1 rank %.12e (relative difference %.1e)\n", name, world_size(), a, b,
                  std::abs(a - b) / std::abs(b));
    EXPECT_NEAR(a, b, 1e-8 * std::abs(b)) << name;
  }
  EXPECT_EQ(world["coupling_iterations"]["total"], alone["coupling_iterations"]["total"]);
  EXPECT_EQ(world["coupling_iterations"]["max"], alone["coupling_iterations"]["max"]);
  EXPECT_EQ(world["fluid_newton_iterations"]["total"], alone["fluid_newton_iterations"]["total"]);
  EXPECT_EQ(world["solid_newton_iterations"]["total"], alone["solid_newton_iterations"]["total"]);
  if (rank == 0) std::printf("  coupling iterations: %s\n", world["coupling_iterations"].dump().c_str());
}
