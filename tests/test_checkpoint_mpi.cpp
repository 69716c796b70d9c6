// Checkpoints restore the state bitwise — on the same partition and on another rank count.
// The state is a moved mesh, P1 and P2 vectors (one on the overlap map, so ghosts too) and
// cell arrays, filled from the rank-independent original ids with values whose bits are easy
// to lose: irrational fractions, -0.0, a subnormal, a NaN. A restore that goes through any
// conversion, or puts a value on the wrong node, changes some bit.
#include "core/checkpoint.hpp"
#include "core/function_space.hpp"
#include "core/partition.hpp"

#include "support/structured_box.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>

namespace fsilab {
namespace {

/// A value per (original id, component) whose every bit matters.
double ugly(GlobalIndex id, int k) {
  switch ((id + k) % 7) {
    case 0:
      return -0.0;
    case 1:
      return std::numeric_limits<double>::denorm_min() * (id + 1);
    case 2:
      return std::numeric_limits<double>::quiet_NaN();
    default:
      return std::sin(0.7 * id + k) / 3.0 + 1e-17 * id;
  }
}

/// The ALE displacement a run might have reached.
double moved(const double* x, int k) { return x[k] + 1e-3 * std::sin(37.0 * x[0] + 11.0 * x[1] + k); }

bool same_bits(const double* a, const double* b, std::size_t n) { return std::memcmp(a, b, n * sizeof(double)) == 0; }

/// The state of a run, built the same way on any mesh.
struct State {
  Mesh mesh;
  FunctionSpace velocity, pressure_p2, phase_overlap;
  la::Vector u, p, phi;
  std::vector<double> stress, marker;

  explicit State(Mesh m)
      : mesh(std::move(m)),
        velocity(mesh, 1, mesh.dim),
        pressure_p2(mesh, 2, 1),
        phase_overlap(mesh, 1, 1),
        u(velocity.owned_map()),
        p(pressure_p2.owned_map()),
        phi(phase_overlap.overlap_map()) {}
  State(const State&) = delete;

  /// The values a run would have: ugly(original id), and the mesh moved.
  void fill() {
    auto set = [](const FunctionSpace& V, la::Vector& v, int nodes) {
      auto a = v.getDataNonConst(0);
      for (int n = 0; n < nodes; ++n)
        for (int k = 0; k < V.components(); ++k) a[n * V.components() + k] = ugly(V.node_original_id(n), k);
    };
    set(velocity, u, velocity.num_owned_nodes());
    set(pressure_p2, p, pressure_p2.num_owned_nodes());
    set(phase_overlap, phi, phase_overlap.num_nodes());  // ghosts too
    const int d = mesh.dim, nc = mesh.num_cells();
    for (int v = 0; v < mesh.num_vertices(); ++v) {
      double* x = &mesh.x[static_cast<std::size_t>(v) * d];
      const std::vector<double> old(x, x + d);
      for (int k = 0; k < d; ++k) x[k] = moved(old.data(), k);
    }
    stress.resize(static_cast<std::size_t>(nc) * 3);
    marker.resize(nc);
    for (int c = 0; c < nc; ++c) {
      for (int k = 0; k < 3; ++k) stress[c * 3 + k] = ugly(mesh.cell_original_id[c] + 3, k);
      marker[c] = static_cast<double>(mesh.cell_original_id[c] % 2);
    }
  }

  std::vector<CheckpointVector> vectors() {
    return {{"u", &velocity, &u}, {"p", &pressure_p2, &p}, {"phi", &phase_overlap, &phi}};
  }
  std::vector<CheckpointCellArray> cell_arrays() { return {{"stress", &stress, 3}, {"phase", &marker, 1}}; }
};

CheckpointState example_state() {
  CheckpointState s;
  s.time = 0.1 * 3;  // not a short decimal
  s.step = 17;
  s.metadata = {{"case", "fsi3"}, {"omega", 0.12345678901234567}, {"history", {1.0 / 3, -2e-300, 7}}};
  return s;
}

/// Expects `restored` to hold bitwise the values `fill()` gives on its own mesh.
void expect_restored(State& restored, const Mesh& unmoved) {
  State expected(unmoved);
  expected.fill();
  EXPECT_TRUE(same_bits(restored.mesh.x.data(), expected.mesh.x.data(), expected.mesh.x.size())) << "coordinates";
  EXPECT_TRUE(
      same_bits(restored.u.getData(0).getRawPtr(), expected.u.getData(0).getRawPtr(), expected.u.getLocalLength()))
      << "u";
  EXPECT_TRUE(
      same_bits(restored.p.getData(0).getRawPtr(), expected.p.getData(0).getRawPtr(), expected.p.getLocalLength()))
      << "p";
  EXPECT_TRUE(same_bits(restored.phi.getData(0).getRawPtr(), expected.phi.getData(0).getRawPtr(),
                        expected.phi.getLocalLength()))
      << "phi, ghosts included";
  ASSERT_EQ(restored.stress.size(), expected.stress.size());
  EXPECT_TRUE(same_bits(restored.stress.data(), expected.stress.data(), expected.stress.size())) << "stress";
  EXPECT_EQ(restored.marker, expected.marker);
}

void expect_same_state(const CheckpointState& read, const CheckpointState& written) {
  EXPECT_TRUE(same_bits(&read.time, &written.time, 1));
  EXPECT_EQ(read.step, written.step);
  EXPECT_EQ(read.metadata, written.metadata);
}

std::string output_path(const std::string& name) {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const std::string dir = std::string(FSILAB_TEST_OUTPUT_DIR) + "/np" + std::to_string(size);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) std::filesystem::create_directories(dir);
  MPI_Barrier(MPI_COMM_WORLD);
  return dir + "/" + name;
}

class Checkpoint : public ::testing::TestWithParam<int> {};

TEST_P(Checkpoint, RoundTripIsBitwise) {
  const int dim = GetParam();
  const GlobalMesh global = unit_box(dim, dim == 2 ? 5 : 2);
  const Mesh initial = distribute(global, MPI_COMM_WORLD);
  const std::string path = output_path("round_trip_" + std::to_string(dim) + "d.h5");

  State written(initial);
  written.fill();
  write_checkpoint(path, written.mesh, example_state(), written.vectors(), written.cell_arrays());
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));

  State restored(initial);  // unmoved mesh, zero vectors, empty arrays
  const CheckpointState state = read_checkpoint(path, restored.mesh, restored.vectors(), restored.cell_arrays());
  expect_same_state(state, example_state());
  expect_restored(restored, initial);
}

/// Written from a mesh distributed over `writers` (a sub-communicator of rank 0 only, or the
/// world), read on the other.
void write_then_read_across(int dim, bool write_on_one_rank, const std::string& path) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const GlobalMesh global = rank == 0 ? unit_box(dim, dim == 2 ? 5 : 2) : GlobalMesh{};
  MPI_Comm rank0 = MPI_COMM_NULL;
  MPI_Comm_split(MPI_COMM_WORLD, rank == 0 ? 0 : MPI_UNDEFINED, 0, &rank0);
  const MPI_Comm writers = write_on_one_rank ? rank0 : MPI_COMM_WORLD;
  const MPI_Comm readers = write_on_one_rank ? MPI_COMM_WORLD : rank0;

  if (writers != MPI_COMM_NULL) {
    State written(distribute(global, writers));
    written.fill();
    write_checkpoint(path, written.mesh, example_state(), written.vectors(), written.cell_arrays());
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (readers != MPI_COMM_NULL) {
    const Mesh initial = distribute(global, readers);
    State restored(initial);
    const CheckpointState state = read_checkpoint(path, restored.mesh, restored.vectors(), restored.cell_arrays());
    expect_same_state(state, example_state());
    expect_restored(restored, initial);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (rank0 != MPI_COMM_NULL) MPI_Comm_free(&rank0);
}

TEST_P(Checkpoint, WrittenOnOneRankReadsOnAll) {
  write_then_read_across(GetParam(), true, output_path("one_to_all_" + std::to_string(GetParam()) + "d.h5"));
}

TEST_P(Checkpoint, WrittenOnAllRanksReadsOnOne) {
  write_then_read_across(GetParam(), false, output_path("all_to_one_" + std::to_string(GetParam()) + "d.h5"));
}

INSTANTIATE_TEST_SUITE_P(Dimensions, Checkpoint, ::testing::Values(2, 3),
                         [](const auto& info) { return std::to_string(info.param) + "d"; });

/// Expects `call` to throw std::runtime_error whose message contains every one of `words`.
template <class Call>
void expect_error(Call&& call, std::initializer_list<std::string> words) {
  try {
    call();
    ADD_FAILURE() << "expected a std::runtime_error";
  } catch (const std::runtime_error& e) {
    for (const auto& w : words) EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << e.what();
  }
}

TEST(CheckpointErrors, SayWhatIsWrongAndWhere) {
  const GlobalMesh global = unit_box(2, 3);
  const Mesh initial = distribute(global, MPI_COMM_WORLD);
  const std::string path = output_path("errors.h5");
  State written(initial);
  written.fill();
  write_checkpoint(path, written.mesh, example_state(), written.vectors(), written.cell_arrays());

  State restored(initial);
  expect_error([&] { read_checkpoint(path + ".missing", restored.mesh, {}); }, {path + ".missing", "does not exist"});
  expect_error(
      [&] {
        read_checkpoint(path, restored.mesh, {{"w", &restored.velocity, &restored.u}});
      },
      {path, "'w'", "phi", "u"});
  expect_error(
      [&] {
        read_checkpoint(path, restored.mesh, {{"p", &restored.velocity, &restored.u}});
      },
      {path, "'p'", "P2"});
  std::vector<double> wrong;
  expect_error(
      [&] {
        read_checkpoint(path, restored.mesh, {}, {{"stress", &wrong, 2}});
      },
      {path, "stress", "components"});

  const Mesh other = distribute(unit_box(2, 4), MPI_COMM_WORLD);
  Mesh other_copy = other;
  expect_error([&] { read_checkpoint(path, other_copy, {}); }, {path, "vertices"});

  std::vector<double> short_array(1);
  expect_error([&] { write_checkpoint(path, written.mesh, {}, {}, {{"short", &short_array, 1}}); }, {path, "short"});
  // The failed write left the good checkpoint alone.
  const CheckpointState state = read_checkpoint(path, restored.mesh, restored.vectors(), restored.cell_arrays());
  expect_same_state(state, example_state());
  expect_restored(restored, initial);
}

}  // namespace
}  // namespace fsilab
