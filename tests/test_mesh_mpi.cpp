// Meshes from gmsh and their distribution over ranks: every cell, vertex and marked facet
// belongs to exactly one rank, numbers are contiguous per owner, measures add up, and mesh
// levels refine uniformly.
#include "core/gmsh_io.hpp"
#include "core/mesh_region.hpp"
#include "core/mesh_source.hpp"
#include "core/partition.hpp"
#include "core/probe.hpp"
#include "support/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

using namespace fsilab;
using test::world_rank;

namespace {

Mesh box(int dim, double h, int level) {
  GlobalMesh g;
  if (world_rank() == 0) g = unit_box_mesh(dim, h, level);
  return distribute(g, MPI_COMM_WORLD);
}

long long sum(long long v) {
  long long s = 0;
  MPI_Allreduce(&v, &s, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  return s;
}

double sum(double v) {
  double s = 0;
  MPI_Allreduce(&v, &s, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return s;
}

}  // namespace

TEST(Mesh, DistributionCoversEveryEntityOnce) {
  for (int dim : {2, 3}) {
    Mesh m = box(dim, dim == 2 ? 0.1 : 0.3, 1);
    EXPECT_EQ(sum(static_cast<long long>(m.num_cells())), m.num_global_cells);
    EXPECT_EQ(sum(static_cast<long long>(m.num_owned_vertices)), m.num_global_vertices);
    EXPECT_EQ(sum(static_cast<long long>(m.num_owned_edges)), m.num_global_edges);
    double volume = 0.0;
    for (int c = 0; c < m.num_cells(); ++c) {
      EXPECT_GT(m.cell_volume(c), 0.0) << "cell " << c << " is inverted";
      volume += m.cell_volume(c);
      EXPECT_EQ(m.cell_gid[c], m.cell_offset + c);
    }
    EXPECT_NEAR(sum(volume), 1.0, 1e-12);
    // owned vertices have contiguous global numbers, ghosts belong to another rank
    for (int v = 1; v < m.num_owned_vertices; ++v) EXPECT_EQ(m.vertex_gid[v], m.vertex_gid[v - 1] + 1);
    for (int v = m.num_owned_vertices; v < m.num_vertices(); ++v) EXPECT_NE(m.vertex_owner[v], m.rank());
    // each side of the unit box has measure 1, counted once over all ranks
    for (const auto& [name, tag] : m.names.facet_groups) EXPECT_NEAR(boundary_measure(m, {tag}), 1.0, 1e-12) << name;
    EXPECT_EQ(static_cast<int>(m.names.facet_groups.size()), 2 * dim);
  }
}

TEST(Mesh, LevelsRefineUniformly) {
  if (world_rank() != 0) GTEST_SKIP() << "serial check";
  for (int dim : {2, 3}) {
    const double h = dim == 2 ? 0.25 : 0.5;
    const auto coarse = unit_box_mesh(dim, h, 0), fine = unit_box_mesh(dim, h, 1);
    EXPECT_EQ(fine.num_cells(), coarse.num_cells() * (dim == 2 ? 4 : 8));
    EXPECT_EQ(fine.num_facets(), coarse.num_facets() * (dim == 2 ? 2 : 4));
  }
}

TEST(Mesh, GeoAndMshFilesGiveTheSameMesh) {
  const std::filesystem::path dir = FSILAB_TEST_OUTPUT_DIR;
  const auto geo = dir / "square.geo", msh = dir / "square.msh";
  if (world_rank() == 0) {
    std::filesystem::create_directories(dir);
    std::ofstream out(geo);
    out << "SetFactory(\"OpenCASCADE\");\n"
           "DefineConstant[ h = {0.5, Name \"Parameters/h\"} ];\n"
           "Rectangle(1) = {0, 0, 0, 2, 1};\n"
           "Physical Surface(\"plate\", 7) = {1};\n"
           "Physical Curve(\"edge\", 8) = {1, 2, 3, 4};\n"
           "Mesh.MeshSizeMax = h; Mesh.MeshSizeMin = h;\n";
    out.close();
    const auto from_geo = mesh_geo(geo.string(), 0, {{"h", 0.25}});
    ASSERT_EQ(
        std::system(("gmsh -2 -setnumber h 0.25 " + geo.string() + " -o " + msh.string() + " > /dev/null").c_str()), 0);
    const auto from_msh = read_msh(msh.string(), 1);
    EXPECT_EQ(from_msh.num_cells(), 4 * from_geo.num_cells());
    EXPECT_EQ(from_geo.names.cell_tag("plate"), 7);
    EXPECT_EQ(from_msh.names.facet_tag("edge"), 8);
    EXPECT_EQ(from_geo.num_facets() * 2, from_msh.num_facets());
    // the .geo parameter changes the mesh
    EXPECT_LT(mesh_geo(geo.string(), 0, {{"h", 0.5}}).num_cells(), from_geo.num_cells());
  }
  // through the case-file path, distributed: area 2, perimeter 6
  nlohmann::json geometry = {
      {"file", geo.string()}, {"dim", 2}, {"level", 1}, {"parameters", nlohmann::json::object({{"h", 0.25}})}};
  MPI_Barrier(MPI_COMM_WORLD);
  Mesh m = load_mesh(geometry, MPI_COMM_WORLD);
  double area = 0.0;
  for (int c = 0; c < m.num_cells(); ++c) area += m.cell_volume(c);
  EXPECT_NEAR(sum(area), 2.0, 1e-12);
  EXPECT_NEAR(boundary_measure(m, {8}), 6.0, 1e-12);
}

TEST(Mesh, MissingFileIsNamedOnEveryRank) {
  nlohmann::json geometry = {{"file", "/nonexistent/flag.msh"}, {"dim", 2}};
  try {
    load_mesh(geometry, MPI_COMM_WORLD);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/flag.msh"), std::string::npos) << e.what();
  }
}

TEST(Mesh, RegionsOfTheTurekHronMeshShareTheInterface) {
  GlobalMesh whole;
  const std::string geo = std::string(FSILAB_SOURCE_DIR) + "/benchmarks/geometry/turek_hron.geo";
  if (world_rank() == 0) whole = mesh_geo(geo, 0, {{"h", 0.05}, {"h_body", 0.012}});
  GlobalMesh fluid, solid;
  if (world_rank() == 0) {
    fluid = restrict_to_regions(whole, {"fluid"});
    solid = restrict_to_regions(whole, {"solid"});
    EXPECT_EQ(fluid.num_cells() + solid.num_cells(), whole.num_cells());
  }
  Mesh mf = distribute(fluid, MPI_COMM_WORLD), ms = distribute(solid, MPI_COMM_WORLD);
  const int interface = mf.names.facet_tag("interface");
  // both sides see the same interface: 2 x (0.6 - 0.2 - sqrt(0.05^2 - 0.01^2)) + 0.02
  const double expected = 2.0 * (0.4 - std::sqrt(0.05 * 0.05 - 0.01 * 0.01)) + 0.02;
  EXPECT_NEAR(boundary_measure(mf, {interface}), expected, 1e-9);
  EXPECT_NEAR(boundary_measure(ms, {interface}), expected, 1e-9);
  EXPECT_NEAR(boundary_measure(mf, {mf.names.facet_tag("inlet")}), 0.41, 1e-12);
  double area = 0.0;
  for (int c = 0; c < ms.num_cells(); ++c) area += ms.cell_volume(c);
  EXPECT_NEAR(sum(area), 0.02 * (0.4 - std::sqrt(0.05 * 0.05 - 0.01 * 0.01)), 2e-5);  // arc vs chord
}

TEST(Mesh, ARegionKeepsOnlyTheFacetsOfItsCells) {
  // The unit square cut into four triangles at its centre 4, alternately of regions a and b:
  // the facet 1-2 (x = 1) bounds a b cell only, though both its vertices are a's — the
  // clamped strip of a thin 3D leaflet, whose every vertex the fluid touches.
  GlobalMesh square;
  square.dim = 2;
  square.x = {0, 0, 1, 0, 1, 1, 0, 1, 0.5, 0.5};
  square.cells = {0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4};
  square.cell_marker = {1, 2, 1, 2};
  square.names.cell_groups = {{"a", 1}, {"b", 2}};
  square.facets = {0, 1, 1, 2};
  square.facet_marker = {5, 6};
  square.names.facet_groups = {{"bottom", 5}, {"right", 6}};
  const GlobalMesh a = restrict_to_regions(square, {"a"}), b = restrict_to_regions(square, {"b"});
  EXPECT_EQ(a.facet_marker, std::vector<int>{5});
  EXPECT_EQ(b.facet_marker, std::vector<int>{6});
  EXPECT_EQ(a.num_cells(), 2);
}
