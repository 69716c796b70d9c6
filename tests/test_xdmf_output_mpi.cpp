// XdmfWriter end to end: fields of known functions of the coordinates are written on a mesh
// that moves between steps, then read back the way a viewer reads them — the XDMF parsed by
// xml.etree, its datasets opened by h5py (tests/support/read_xdmf.py) — and every value is
// compared with the function at the coordinates the file itself gives for that row. That
// checks the parallel block layout, the topology numbering, the P2 node order of
// Triangle_6 / Tetrahedron_10, the 3-component padding and the ALE geometry at once.
#include "core/function_space.hpp"
#include "core/partition.hpp"
#include "core/xdmf_writer.hpp"

#include "support/json_file.hpp"
#include "support/structured_box.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <set>
#include <string>

namespace fsilab {
namespace {

// The functions written, evaluated wherever the file says a row is.
double scalar_p1(const double* x, double t) { return x[0] + 2 * x[1] + 3 * x[2] + t; }
double vector_p1(const double* x, double t, int k) {
  return k == 0 ? 1 + x[0] * x[1] : k == 1 ? x[1] - t : x[2] * x[0];
}
double scalar_p2(const double* x, double t) { return x[0] * x[0] + x[1] * x[2] - x[1] + t; }

void fill(const FunctionSpace& V, la::Vector& u, const std::function<double(const double*, int)>& f) {
  auto values = u.getDataNonConst(0);
  for (int n = 0; n < V.num_owned_nodes(); ++n) {
    const auto p = V.node_coordinates(n);
    for (int k = 0; k < V.components(); ++k) values[n * V.components() + k] = f(p.data(), k);
  }
}

/// ALE motion: a smooth displacement that keeps the box's corners in place.
void move(Mesh& mesh) {
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    double* x = &mesh.x[static_cast<std::size_t>(v) * mesh.dim];
    x[0] += 0.05 * std::sin(M_PI * x[0]) * std::sin(M_PI * x[1]);
  }
}

/// Rank 0: the file as read_xdmf.py sees it (nullopt and a test failure if it cannot).
std::optional<nlohmann::json> read_back(const std::string& xdmf) {
  const std::string json_path = xdmf + ".json";
  const std::string command =
      "/usr/bin/python3 " FSILAB_SOURCE_DIR "/tests/support/read_xdmf.py '" + xdmf + "' > '" + json_path + "'";
  const int status = std::system(command.c_str());
  EXPECT_EQ(status, 0) << command;
  if (status != 0) return std::nullopt;
  return fsilab::test::read_json(json_path);
}

std::array<double, 3> row3(const nlohmann::json& values, std::size_t i) {
  return {values[i][0].get<double>(), values[i][1].get<double>(), values[i][2].get<double>()};
}

constexpr double kTol = 1e-13;

/// Everything about one step of the "mesh" (P1) grid.
void check_p1_step(const nlohmann::json& s, const Mesh& mesh, double t, int ranks) {
  const std::size_t nv = mesh.num_global_vertices, nc = mesh.num_global_cells, vpc = mesh.dim + 1;
  EXPECT_EQ(s["time"].get<double>(), t);
  EXPECT_EQ(s["topology"]["type"], mesh.dim == 2 ? "Triangle" : "Tetrahedron");
  EXPECT_EQ(s["topology"]["shape"], nlohmann::json({nc, vpc}));
  EXPECT_EQ(s["geometry"]["type"], "XYZ");
  ASSERT_EQ(s["geometry"]["shape"], nlohmann::json({nv, std::size_t{3}}));
  const auto& x = s["geometry"]["values"];
  const auto& cells = s["topology"]["values"];
  const auto& a = s["attributes"];
  ASSERT_TRUE(a.contains("f") && a.contains("u") && a.contains("centroid_x") && a.contains("rank"));
  EXPECT_EQ(a["f"]["center"], "Node");
  EXPECT_EQ(a["f"]["type"], "Scalar");
  EXPECT_EQ(a["f"]["shape"], nlohmann::json({nv}));
  EXPECT_EQ(a["u"]["type"], "Vector");
  ASSERT_EQ(a["u"]["shape"], nlohmann::json({nv, std::size_t{3}}));  // padded in 2D
  EXPECT_EQ(a["centroid_x"]["center"], "Cell");
  EXPECT_EQ(a["centroid_x"]["shape"], nlohmann::json({nc}));

  for (std::size_t i = 0; i < nv; ++i) {
    const auto p = row3(x, i);
    EXPECT_NEAR(a["f"]["values"][i].get<double>(), scalar_p1(p.data(), t), kTol) << "vertex row " << i;
    for (int k = 0; k < 3; ++k) {
      const double expected = k < mesh.dim ? vector_p1(p.data(), t, k) : 0.0;
      EXPECT_NEAR(a["u"]["values"][i][k].get<double>(), expected, kTol) << "vertex row " << i << " comp " << k;
    }
  }
  std::set<int> ranks_seen;
  for (std::size_t c = 0; c < nc; ++c) {
    double centroid = 0.0;
    for (std::size_t i = 0; i < vpc; ++i) {
      const long long v = cells[c][i].get<long long>();
      ASSERT_TRUE(v >= 0 && static_cast<std::size_t>(v) < nv) << "cell " << c;
      centroid += x[v][0].get<double>() / vpc;
    }
    EXPECT_NEAR(a["centroid_x"]["values"][c].get<double>(), centroid, kTol) << "cell row " << c;
    ranks_seen.insert(a["rank"]["values"][c].get<int>());
  }
  EXPECT_EQ(static_cast<int>(ranks_seen.size()), ranks);
}

/// The "mesh_p2" grid: its cells are the P1 grid's cells (same rows), its edge nodes sit at
/// the midpoints of XDMF's edge order, and the P2 field is exact at every node.
void check_p2_step(const nlohmann::json& s, const nlohmann::json& p1, const Mesh& mesh, double t) {
  const std::size_t nn = mesh.num_global_vertices + mesh.num_global_edges, nc = mesh.num_global_cells;
  const std::size_t vpc = mesh.dim + 1, npc = mesh.dim == 2 ? 6 : 10;
  const int xdmf_edges[6][2] = {{0, 1}, {1, 2}, {0, 2}, {0, 3}, {1, 3}, {2, 3}};  // VTK order
  EXPECT_EQ(s["time"].get<double>(), t);
  EXPECT_EQ(s["topology"]["type"], mesh.dim == 2 ? "Triangle_6" : "Tetrahedron_10");
  ASSERT_EQ(s["topology"]["shape"], nlohmann::json({nc, npc}));
  ASSERT_EQ(s["geometry"]["shape"], nlohmann::json({nn, std::size_t{3}}));
  ASSERT_TRUE(s["attributes"].contains("g") && s["attributes"].contains("centroid_x"));
  const auto& g = s["attributes"]["g"];
  ASSERT_EQ(g["shape"], nlohmann::json({nn}));
  const auto& x2 = s["geometry"]["values"];
  const auto& x1 = p1["geometry"]["values"];
  for (std::size_t c = 0; c < nc; ++c) {
    const auto& nodes = s["topology"]["values"][c];
    for (std::size_t i = 0; i < vpc; ++i) {
      const auto q = row3(x2, nodes[i].get<std::size_t>());
      const auto p = row3(x1, p1["topology"]["values"][c][i].get<std::size_t>());
      for (int k = 0; k < 3; ++k) EXPECT_EQ(q[k], p[k]) << "cell " << c << " vertex " << i;
    }
    for (std::size_t e = 0; e < npc - vpc; ++e) {
      const auto a = row3(x2, nodes[xdmf_edges[e][0]].get<std::size_t>());
      const auto b = row3(x2, nodes[xdmf_edges[e][1]].get<std::size_t>());
      const auto m = row3(x2, nodes[vpc + e].get<std::size_t>());
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(m[k], 0.5 * (a[k] + b[k]), kTol) << "cell " << c << " edge " << e;
    }
  }
  for (std::size_t n = 0; n < nn; ++n) {
    const auto p = row3(x2, n);
    EXPECT_NEAR(g["values"][n].get<double>(), scalar_p2(p.data(), t), kTol) << "P2 node row " << n;
  }
}

class XdmfTimeSeries : public ::testing::TestWithParam<int> {};

TEST_P(XdmfTimeSeries, MovingMeshReadsBackAsWritten) {
  const int dim = GetParam();
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  Mesh mesh = distribute(rank == 0 ? unit_box(dim, dim == 2 ? 4 : 2) : GlobalMesh{}, MPI_COMM_WORLD);
  const std::string dir =
      std::string(FSILAB_TEST_OUTPUT_DIR) + "/np" + std::to_string(size) + "/dim" + std::to_string(dim);

  FunctionSpace S(mesh, 1, 1), V(mesh, 1, dim), Q(mesh, 2, 1);
  la::Vector f(S.owned_map()), u(V.owned_map()), g(Q.owned_map());
  auto fields_at = [&](double t) {
    fill(S, f, [t](const double* x, int) { return scalar_p1(x, t); });
    fill(V, u, [t](const double* x, int k) { return vector_p1(x, t, k); });
    fill(Q, g, [t](const double* x, int) { return scalar_p2(x, t); });
    std::vector<double> centroid_x(mesh.num_cells(), 0.0);
    for (int c = 0; c < mesh.num_cells(); ++c)
      for (int i = 0; i <= dim; ++i) centroid_x[c] += mesh.vertex(mesh.cell_vertices(c)[i])[0] / (dim + 1);
    return std::vector<XdmfWriter::Field>{
        XdmfWriter::Field::nodal("f", S, f), XdmfWriter::Field::nodal("u", V, u), XdmfWriter::Field::nodal("g", Q, g),
        XdmfWriter::Field::cell("centroid_x", centroid_x), XdmfWriter::rank_field(mesh)};
  };

  const double times[3] = {0.0, 0.5, 1.0};
  std::vector<Mesh> snapshots;  // the mesh as it was at each step, to check against
  std::string xdmf;
  {
    XdmfWriter writer(mesh, dir);
    xdmf = writer.xdmf_path();
    writer.write(times[0], fields_at(times[0]));
    snapshots.push_back(mesh);

    // A run that dies now must leave a readable file of the steps so far.
    if (rank == 0) {
      const auto partial = read_back(xdmf);
      if (partial) {
        EXPECT_EQ((*partial)["grids"]["mesh"].size(), 1u);
        EXPECT_EQ((*partial)["grids"]["mesh_p2"].size(), 1u);
      }
    }

    move(mesh);
    writer.write(times[1], fields_at(times[1]));
    snapshots.push_back(mesh);
    writer.write(times[2], fields_at(times[2]));  // not moved: geometry reused
    snapshots.push_back(mesh);
    EXPECT_EQ(writer.num_steps(), 3);
  }
  if (rank != 0) return;

  const auto file = read_back(xdmf);
  ASSERT_TRUE(file);
  EXPECT_EQ((*file)["version"], "3.0");
  const auto& p1 = (*file)["grids"]["mesh"];
  const auto& p2 = (*file)["grids"]["mesh_p2"];
  ASSERT_EQ(p1.size(), 3u);
  ASSERT_EQ(p2.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    SCOPED_TRACE("step " + std::to_string(k));
    check_p1_step(p1[k], snapshots[k], times[k], size);
    check_p2_step(p2[k], p1[k], snapshots[k], times[k]);
  }
  EXPECT_NE(p1[0]["geometry"]["dataset"], p1[1]["geometry"]["dataset"]);
  EXPECT_EQ(p1[1]["geometry"]["dataset"], p1[2]["geometry"]["dataset"]);
  EXPECT_NE(p2[0]["geometry"]["dataset"], p2[1]["geometry"]["dataset"]);
  EXPECT_EQ(p2[1]["geometry"]["dataset"], p2[2]["geometry"]["dataset"]);
  EXPECT_NE(p1[0]["geometry"]["values"], p1[1]["geometry"]["values"]);
}

INSTANTIATE_TEST_SUITE_P(Dimensions, XdmfTimeSeries, ::testing::Values(2, 3),
                         [](const auto& info) { return std::to_string(info.param) + "d"; });

TEST(XdmfOutput, BadFieldIsRejectedOnEveryRankAndLeavesTheFileValid) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  Mesh mesh = distribute(rank == 0 ? unit_box(2, 3) : GlobalMesh{}, MPI_COMM_WORLD);
  FunctionSpace S(mesh, 1, 1);
  la::Vector f(S.owned_map());
  la::Vector tiny(Teuchos::rcp(new la::Map(size, 1, 0, la::make_comm(MPI_COMM_WORLD))));
  std::string xdmf;
  {
    XdmfWriter writer(mesh, std::string(FSILAB_TEST_OUTPUT_DIR) + "/np" + std::to_string(size) + "/bad");
    xdmf = writer.xdmf_path();
    writer.write(0.0, {XdmfWriter::Field::nodal("f", S, f)});

    EXPECT_THROW(writer.write(1.0, {XdmfWriter::Field::nodal("f", S, tiny)}), std::runtime_error);
    EXPECT_THROW(writer.write(1.0, {XdmfWriter::Field::nodal("f", S, f), XdmfWriter::Field::nodal("f", S, f)}),
                 std::runtime_error);
    EXPECT_THROW(writer.write(1.0, {XdmfWriter::Field::nodal("a/b", S, f)}), std::runtime_error);
    EXPECT_THROW(writer.write(1.0, {XdmfWriter::Field::cell("short", std::vector<double>(1), 2)}), std::runtime_error);
    EXPECT_EQ(writer.num_steps(), 1);
    writer.write(2.0, {XdmfWriter::Field::nodal("f", S, f)});  // and it goes on
  }
  if (rank != 0) return;
  const auto file = read_back(xdmf);
  ASSERT_TRUE(file);
  ASSERT_EQ((*file)["grids"]["mesh"].size(), 2u);
  EXPECT_EQ((*file)["grids"]["mesh"][1]["time"].get<double>(), 2.0);
  EXPECT_FALSE((*file)["grids"].contains("mesh_p2"));
}

TEST(XdmfOutput, UnwritableDirectoryNamesThePath) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  Mesh mesh = distribute(rank == 0 ? unit_box(2, 2) : GlobalMesh{}, MPI_COMM_WORLD);
  const std::string blocker = std::string(FSILAB_TEST_OUTPUT_DIR) + "/not_a_directory";
  if (rank == 0) {
    std::filesystem::create_directories(FSILAB_TEST_OUTPUT_DIR);
    std::ofstream(blocker) << "a file where a directory should be\n";
  }
  MPI_Barrier(MPI_COMM_WORLD);
  try {
    XdmfWriter writer(mesh, blocker + "/out");
    ADD_FAILURE() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(blocker), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fsilab
