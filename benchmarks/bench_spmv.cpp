// Sparse matrix-vector throughput of Tpetra's CrsMatrix::apply against the memory bandwidth
// of the machine, measured in the same run (a single-thread STREAM-like triad). The two
// matrices have the sparsity the solvers will see: a 2D P1 vector Laplacian (two unknowns
// per vertex, ~14 nonzeros per row) and a 3D P1 scalar Laplacian (~15 per row), with their
// graphs built from structured simplicial meshes here, not by an assembler.
//
//   bench_spmv [JSON_PATH] [--quick]     (JSON_PATH defaults to bench_spmv.json)
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include <Teuchos_CommHelpers.hpp>
#include <nlohmann/json.hpp>

#include "benchmarks/stream_triad.hpp"
#include "core/linalg.hpp"

namespace {

namespace la = fsilab::la;
using Teuchos::RCP;

/// Vertex-to-vertex adjacency (each vertex its own neighbour) of a simplicial mesh, in
/// sorted rows of fixed capacity: P1 meshes here have at most 15 neighbours.
struct Adjacency {
  static constexpr int capacity = 32;
  std::vector<int> count;
  std::vector<int> neighbours;

  explicit Adjacency(std::size_t vertices) : count(vertices, 0), neighbours(vertices * capacity) {}
  void link(int u, int v) {
    int* row = &neighbours[static_cast<std::size_t>(u) * capacity];
    if (std::find(row, row + count[u], v) == row + count[u]) row[count[u]++] = v;
  }
  template <std::size_t K>
  void add_cells(const std::vector<std::array<int, K>>& cells) {
    for (const auto& cell : cells)
      for (int a : cell)
        for (int b : cell) link(a, b);
    for (std::size_t v = 0; v < count.size(); ++v)
      std::sort(&neighbours[v * capacity], &neighbours[v * capacity] + count[v]);
  }
};

/// n x n squares on the unit square, each cut into two triangles along one diagonal.
std::vector<std::array<int, 3>> structured_triangles(int n) {
  auto id = [n](int i, int j) { return i + (n + 1) * j; };
  std::vector<std::array<int, 3>> cells;
  cells.reserve(2 * static_cast<std::size_t>(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      cells.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      cells.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return cells;
}

/// n^3 cubes, each cut into the six Kuhn tetrahedra around its main diagonal (the
/// triangulation that gmsh's structured meshes and most FE codes use).
std::vector<std::array<int, 4>> structured_tetrahedra(int n) {
  auto id = [n](int i, int j, int k) { return i + (n + 1) * (j + (n + 1) * k); };
  const std::array<std::array<int, 3>, 6> orders = {{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  std::vector<std::array<int, 4>> cells;
  cells.reserve(6 * static_cast<std::size_t>(n) * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& order : orders) {
          std::array<int, 3> p = {i, j, k};
          std::array<int, 4> tet;
          tet[0] = id(p[0], p[1], p[2]);
          for (int s = 0; s < 3; ++s) {
            ++p[order[s]];
            tet[s + 1] = id(p[0], p[1], p[2]);
          }
          cells.push_back(tet);
        }
  return cells;
}

/// The matrix of a P1 Laplacian with `components` unknowns per vertex, interleaved
/// (row components * v + c), every component coupled to every one of each neighbour as in
/// a vector operator. Values are a diagonally dominant stand-in: SpMV speed does not
/// depend on them.
RCP<la::CrsMatrix> p1_matrix(const Adjacency& adjacency, int components, const RCP<const la::Comm>& comm) {
  const auto vertices = static_cast<la::GlobalOrdinal>(adjacency.count.size());
  auto map = Teuchos::rcp(new la::Map(components * vertices, 0, comm));
  const auto rows = map->getNodeElementList();
  std::vector<size_t> entries(rows.size());
  for (std::size_t r = 0; r < entries.size(); ++r)
    entries[r] = static_cast<size_t>(components) * adjacency.count[rows[r] / components];
  auto graph = Teuchos::rcp(new la::CrsGraph(map, Teuchos::ArrayView<const size_t>(entries)));
  std::vector<la::GlobalOrdinal> columns;
  for (const auto row : rows) {
    const auto v = row / components;
    const int* nbr = &adjacency.neighbours[static_cast<std::size_t>(v) * Adjacency::capacity];
    columns.clear();
    for (int k = 0; k < adjacency.count[v]; ++k)
      for (int c = 0; c < components; ++c) columns.push_back(static_cast<la::GlobalOrdinal>(components) * nbr[k] + c);
    graph->insertGlobalIndices(row, Teuchos::ArrayView<const la::GlobalOrdinal>(columns));
  }
  graph->fillComplete();

  auto A = Teuchos::rcp(new la::CrsMatrix(graph));
  std::vector<double> values;
  std::vector<la::LocalOrdinal> local;
  for (std::size_t r = 0; r < entries.size(); ++r) {
    la::CrsGraph::local_inds_host_view_type cols;
    graph->getLocalRowView(static_cast<la::LocalOrdinal>(r), cols);
    local.assign(cols.data(), cols.data() + cols.extent(0));
    const la::LocalOrdinal diagonal = graph->getColMap()->getLocalElement(rows[r]);
    values.assign(local.size(), -1.0);
    for (std::size_t k = 0; k < local.size(); ++k)
      if (local[k] == diagonal) values[k] = static_cast<double>(local.size());
    A->replaceLocalValues(static_cast<la::LocalOrdinal>(r), Teuchos::ArrayView<const la::LocalOrdinal>(local),
                          Teuchos::ArrayView<const double>(values));
  }
  A->fillComplete();
  return A;
}

struct SpmvResult {
  std::string name;
  Tpetra::global_size_t rows = 0, nonzeros = 0;
  double best_seconds = 0.0, mean_seconds = 0.0, gflops = 0.0, gb_per_s = 0.0, fraction = 0.0;
  double bytes = 0.0;
  double plain_seconds = 0.0, plain_gb_per_s = 0.0;  // plain CSR loop, rank 0's local part
};

/// Bytes one y = A x must move at least: values (8) and column indices (4) per nonzero,
/// the row offsets, x once (its column-map copy) and y once.
double spmv_bytes(const la::CrsMatrix& A) {
  using Offset = la::CrsMatrix::local_matrix_device_type::row_map_type::non_const_value_type;
  const double nnz = static_cast<double>(A.getNodeNumEntries());
  const double rows = static_cast<double>(A.getNodeNumRows());
  const double cols = static_cast<double>(A.getColMap()->getNodeNumElements());
  return nnz * (sizeof(la::Scalar) + sizeof(la::LocalOrdinal)) + (rows + 1) * sizeof(Offset) +
         (cols + rows) * sizeof(la::Scalar);
}

/// The local product as a plain CSR loop over Tpetra's own arrays (no halo exchange, no
/// Kokkos dispatch): what this layout allows on this machine, so that Tpetra's overhead can
/// be told apart from the memory system's.
double plain_csr_seconds(const la::CrsMatrix& A, int repetitions) {
  const auto local = A.getLocalMatrixHost();
  const auto* offsets = local.graph.row_map.data();
  const auto* columns = local.graph.entries.data();
  const auto* values = local.values.data();
  const auto rows = static_cast<std::size_t>(local.numRows());
  std::vector<double> x(static_cast<std::size_t>(local.numCols()), 1.0), y(rows, 0.0);
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < repetitions; ++r) {
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < rows; ++i) {
      double sum = 0.0;
      for (auto k = offsets[i]; k < offsets[i + 1]; ++k) sum += values[k] * x[columns[k]];
      y[i] = sum;
    }
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    x[r % x.size()] += y[(r * 7919) % rows] * 1e-30;  // keeps every pass live
  }
  return best;
}

SpmvResult time_spmv(const std::string& name, const la::CrsMatrix& A, int repetitions, double triad_gb_per_s) {
  la::Vector x(A.getDomainMap()), y(A.getRangeMap());
  x.putScalar(1.0);
  A.apply(x, y);  // warm-up: first-touch of y and any lazily built apply data
  const auto& comm = *A.getComm();
  double best = std::numeric_limits<double>::infinity(), total = 0.0;
  for (int r = 0; r < repetitions; ++r) {
    comm.barrier();
    const auto start = std::chrono::steady_clock::now();
    A.apply(x, y);
    double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    double slowest = t;
    Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, t, Teuchos::outArg(slowest));
    best = std::min(best, slowest);
    total += slowest;
  }
  double bytes = spmv_bytes(A), all_bytes = 0.0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, bytes, Teuchos::outArg(all_bytes));
  SpmvResult result;
  result.name = name;
  result.rows = A.getGlobalNumRows();
  result.nonzeros = A.getGlobalNumEntries();
  result.best_seconds = best;
  result.mean_seconds = total / repetitions;
  result.gflops = 2.0 * static_cast<double>(result.nonzeros) / best * 1e-9;
  result.bytes = all_bytes;
  result.gb_per_s = all_bytes / best * 1e-9;
  result.fraction = result.gb_per_s / triad_gb_per_s;
  result.plain_seconds = plain_csr_seconds(A, repetitions);
  result.plain_gb_per_s = spmv_bytes(A) / result.plain_seconds * 1e-9;
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  Tpetra::ScopeGuard mpi(&argc, &argv);
  std::string json_path = "bench_spmv.json";
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--quick") {
      quick = true;
    } else if (arg == "-h" || arg == "--help") {
      std::cout << "usage: bench_spmv [JSON_PATH] [--quick]\n";
      return 0;
    } else {
      json_path = arg;
    }
  }
  auto comm = la::make_comm(MPI_COMM_WORLD);
  const bool root = comm->getRank() == 0;
  // >= 1M rows each: 721^2 vertices x 2 components, 101^3 vertices.
  const int n2d = quick ? 100 : 720, n3d = quick ? 20 : 100, repetitions = quick ? 5 : 30;

  // Every rank runs the triad at once, so that the bound is the node's shared bandwidth.
  comm->barrier();
  const auto triad = fsilab::bench::stream_triad(quick ? (std::size_t(1) << 22) : (std::size_t(1) << 25));
  double triad_total = 0.0;
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, triad.gb_per_s, Teuchos::outArg(triad_total));

  std::vector<SpmvResult> results;
  {
    Adjacency adjacency(static_cast<std::size_t>(n2d + 1) * (n2d + 1));
    adjacency.add_cells(structured_triangles(n2d));
    auto A = p1_matrix(adjacency, 2, comm);
    results.push_back(time_spmv("2D P1 vector Laplacian", *A, repetitions, triad_total));
  }
  {
    Adjacency adjacency(static_cast<std::size_t>(n3d + 1) * (n3d + 1) * (n3d + 1));
    adjacency.add_cells(structured_tetrahedra(n3d));
    auto A = p1_matrix(adjacency, 1, comm);
    results.push_back(time_spmv("3D P1 scalar Laplacian", *A, repetitions, triad_total));
  }

  if (!root) return 0;
  std::printf("\n| kernel | rows | nnz/row | best time [ms] | GFlop/s | GB/s | of triad |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|\n");
  std::printf("| STREAM triad (%d rank%s, 24 B/elem) | %zu | - | %.2f | %.2f | %.2f | 100 %% |\n", comm->getSize(),
              comm->getSize() > 1 ? "s" : "", triad.elements, 1e3 * triad.best_seconds,
              2.0 * triad.elements / triad.best_seconds * 1e-9, triad_total);
  nlohmann::json spmv = nlohmann::json::array();
  bool meets_target = true;
  for (const auto& r : results) {
    const double per_row = static_cast<double>(r.nonzeros) / static_cast<double>(r.rows);
    std::printf("| %s | %llu | %.2f | %.2f | %.2f | %.2f | %.0f %% |\n", r.name.c_str(),
                static_cast<unsigned long long>(r.rows), per_row, 1e3 * r.best_seconds, r.gflops, r.gb_per_s,
                100.0 * r.fraction);
    std::printf("| %s, plain CSR loop (rank 0) | | | %.2f | | %.2f | %.0f %% |\n", r.name.c_str(),
                1e3 * r.plain_seconds, r.plain_gb_per_s, 100.0 * r.plain_gb_per_s / triad.gb_per_s);
    meets_target = meets_target && r.fraction >= 0.5;
    spmv.push_back({{"name", r.name},
                    {"rows", r.rows},
                    {"nonzeros", r.nonzeros},
                    {"nonzeros_per_row", per_row},
                    {"repetitions", repetitions},
                    {"best_seconds", r.best_seconds},
                    {"mean_seconds", r.mean_seconds},
                    {"bytes_per_apply", r.bytes},
                    {"gflops", r.gflops},
                    {"gb_per_s", r.gb_per_s},
                    {"fraction_of_triad", r.fraction},
                    {"plain_csr_best_seconds_rank0", r.plain_seconds},
                    {"plain_csr_gb_per_s_rank0", r.plain_gb_per_s}});
  }
  std::printf("\nSpMV target: >= 50 %% of the triad bandwidth: %s\n", meets_target ? "met" : "NOT met");

  const nlohmann::json out = {{"benchmark", "spmv"},
                              {"mpi_ranks", comm->getSize()},
                              {"quick", quick},
                              {"bytes_counted", "values 8 + column indices 4 per nonzero, row offsets, x and y once"},
                              {"triad",
                               {{"elements", triad.elements},
                                {"repetitions", triad.repetitions},
                                {"best_seconds_rank0", triad.best_seconds},
                                {"gb_per_s_rank0", triad.gb_per_s},
                                {"gb_per_s_all_ranks", triad_total}}},
                              {"spmv", spmv},
                              {"target_fraction", 0.5},
                              {"meets_target", meets_target}};
  std::ofstream(json_path) << out.dump(2) << "\n";
  std::printf("wrote %s\n", json_path.c_str());
  return 0;
}
