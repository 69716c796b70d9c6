// Assembly throughput of core/assembler (issue 2): cells per second for
//   * the 2D P1 vector Laplacian (two unknowns per vertex, interleaved; 6x6 element matrices),
//   * the 3D P1 scalar Laplacian (4x4 element matrices),
// each on >= 1M cells of a gmsh unit box, refined uniformly. Setup (mesh, distribute,
// FunctionSpace, Assembler graph) is timed apart from the assembly proper, which is what a
// time step repeats: new_matrix + add_cells + finish. The assembly runs several times; best
// and median are reported. Two cheap variants split its cost: the same loop with a kernel
// that copies a constant matrix (scatter + loop overhead only), and the kernel alone over
// all cells with no scatter (kernel evaluation only).
//
//   bench_assembly [JSON_PATH] [--quick] [--repetitions N] [--reorder]  (default bench_assembly.json)
//   mpirun -n P bench_assembly ...                           (per-rank throughput reported)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <functional>
#include <cstdint>
#include <iostream>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include <Teuchos_CommHelpers.hpp>
#include <nlohmann/json.hpp>

#include "benchmarks/stream_triad.hpp"
#include "core/assembler.hpp"
#include "core/function_space.hpp"
#include "core/gmsh_io.hpp"
#include "core/lagrange.hpp"
#include "core/partition.hpp"
#include "core/quadrature.hpp"
#include "core/stopwatch.hpp"

namespace {

using namespace fsilab;
using Clock = std::chrono::steady_clock;

/// Times `work` on every rank and returns the slowest rank's seconds (what a parallel
/// phase costs); the barrier keeps one rank's late start out of the others' clocks.
/// `local` receives this rank's own seconds, for per-rank throughput.
double timed(const la::Comm& comm, const std::function<void()>& work, double* local = nullptr) {
  comm.barrier();
  const auto t0 = Clock::now();
  work();
  const double t = seconds_since(t0);
  double slowest = t;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, t, Teuchos::outArg(slowest));
  if (local) *local = t;
  return slowest;
}

/// This process's CPU seconds: with the wall clock, it tells whether a run had its core to
/// itself (on a shared machine a run that got half a core reads CPU / wall ~ 0.5).
double cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// --- kernels, written as verification/elliptic.cpp writes them (reference tabulation,
// affine map, quadrature loop), so that their cost is what the project's solvers pay.

/// grad u : grad v for `Components` copies of a P1 scalar Laplacian, dofs interleaved
/// (dof = node * Components + component): the block pattern of the vector problems.
template <int D, int Components>
struct P1LaplacianKernel {
  static constexpr int nodes = D + 1;
  static constexpr int size = nodes * Components;
  const Mesh& mesh;
  const ReferenceTabulation& tab;

  void operator()(int c, ElementMatrix<size>& Ae) const {
    const auto map = cell_map<D>(mesh, c);
    for (int q = 0; q < tab.rule->size(); ++q) {
      const auto G = physical_gradients<D, D + 1>(tab, q, map.J_inv_T);
      const Eigen::Matrix<double, nodes, nodes> K = (tab.rule->weights[q] * std::abs(map.det)) * G * G.transpose();
      for (int i = 0; i < nodes; ++i)
        for (int j = 0; j < nodes; ++j)
          for (int a = 0; a < Components; ++a) Ae(i * Components + a, j * Components + a) += K(i, j);
    }
  }
};

// --- mesh locality experiment (--reorder)

/// Position of a point on a Morton (Z-order) curve through the bounding box [lo, hi].
std::uint64_t morton_key(const double* p, int dim, const double* lo, const double* hi) {
  const int bits = 63 / dim;
  std::uint64_t q[3] = {0, 0, 0}, key = 0;
  for (int k = 0; k < dim; ++k)
    q[k] = static_cast<std::uint64_t>((p[k] - lo[k]) / (hi[k] - lo[k]) *
                                      static_cast<double>((std::uint64_t(1) << bits) - 1));
  for (int b = bits - 1; b >= 0; --b)
    for (int k = 0; k < dim; ++k) key = (key << 1) | ((q[k] >> b) & 1);
  return key;
}

/// Renumbers the vertices and cells of a mesh along a Z-order curve, so that the cells
/// visited one after the other touch nearby matrix rows. gmsh's uniform refinement
/// appends each level's new vertices after the old ones, so a cell's vertices (and thus
/// its matrix rows) lie far apart in memory; this measures what that costs the scatter.
void reorder_z_curve(GlobalMesh& g) {
  const int d = g.dim, nv = g.num_vertices(), nc = g.num_cells(), vpc = d + 1;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (int v = 0; v < nv; ++v)
    for (int k = 0; k < d; ++k) {
      lo[k] = std::min(lo[k], g.x[v * d + k]);
      hi[k] = std::max(hi[k], g.x[v * d + k]);
    }
  auto sorted_by = [](const std::vector<std::uint64_t>& key) {
    std::vector<int> order(key.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
    return order;
  };
  std::vector<std::uint64_t> key(nv);
  for (int v = 0; v < nv; ++v) key[v] = morton_key(&g.x[v * d], d, lo, hi);
  const auto vertex_order = sorted_by(key);
  std::vector<int> new_vertex(nv);
  std::vector<double> x(g.x.size());
  for (int i = 0; i < nv; ++i) {
    new_vertex[vertex_order[i]] = i;
    std::copy_n(&g.x[vertex_order[i] * d], d, &x[i * d]);
  }
  key.assign(nc, 0);
  for (int c = 0; c < nc; ++c) {
    double centroid[3] = {0, 0, 0};
    for (int i = 0; i < vpc; ++i)
      for (int k = 0; k < d; ++k) centroid[k] += g.x[g.cells[c * vpc + i] * d + k] / vpc;
    key[c] = morton_key(centroid, d, lo, hi);
  }
  const auto cell_order = sorted_by(key);
  std::vector<int> cells(g.cells.size()), markers(nc);
  for (int i = 0; i < nc; ++i) {
    for (int j = 0; j < vpc; ++j) cells[i * vpc + j] = new_vertex[g.cells[cell_order[i] * vpc + j]];
    markers[i] = g.cell_marker[cell_order[i]];
  }
  for (int& v : g.facets) v = new_vertex[v];
  g.x.swap(x);
  g.cells.swap(cells);
  g.cell_marker.swap(markers);
}

// --- one benchmark case

struct Settings {
  std::string name;
  int dim = 2, components = 1;
  double h = 0.1;
  int level = 0;
};

struct Sample {  // one assembly: seconds per phase (slowest rank) and this rank's own total
  double new_matrix = 0, add_cells = 0, finish = 0, total = 0, local_total = 0, cpu = 0;
};

struct Summary {
  double best = 0, median = 0;
  std::vector<double> all;
};

Summary summarize(const std::vector<double>& all) {
  return {*std::min_element(all.begin(), all.end()), median(all), all};
}

nlohmann::json to_json(const Summary& s) {
  return {{"best_seconds", s.best}, {"median_seconds", s.median}, {"all_seconds", s.all}};
}

struct CaseResult {
  Settings settings;
  long long cells = 0, vertices = 0, dofs = 0, nonzeros = 0;
  long long min_rank_cells = 0, max_rank_cells = 0;
  double mesh_s = 0, distribute_s = 0, space_s = 0, assembler_s = 0;
  Summary total, new_matrix, add_cells, finish, scatter_only, kernel_only;
  Summary cpu;                                                // CPU seconds of the assembly, slowest rank
  double cpu_over_wall = 0;                                   // of the repetition with the best wall time
  double min_rank_cells_per_s = 0, max_rank_cells_per_s = 0;  // best repetition, own clock
  double row_sum_error = 0, frobenius = 0;
  double csr_bytes = 0;  // values + column indices + row offsets of the global matrix
};

template <int D, int Components>
CaseResult run_case(const Settings& s, int repetitions, bool reorder, const Teuchos::RCP<const la::Comm>& comm) {
  using Kernel = P1LaplacianKernel<D, Components>;
  constexpr int N = Kernel::size;
  CaseResult r;
  r.settings = s;
  const bool root = comm->getRank() == 0;

  // --- setup: built once per mesh, shared by every matrix of a run
  GlobalMesh global;
  r.mesh_s = timed(*comm, [&] {
    if (!root) return;
    global = unit_box_mesh(D, s.h, s.level);
    if (reorder) reorder_z_curve(global);
  });
  Mesh mesh;
  r.distribute_s = timed(*comm, [&] { mesh = distribute(global, MPI_COMM_WORLD); });
  global = GlobalMesh();  // the rank-local mesh is all that assembly needs
  std::unique_ptr<FunctionSpace> space;
  r.space_s = timed(*comm, [&] { space = std::make_unique<FunctionSpace>(mesh, 1, Components); });
  std::unique_ptr<Assembler> assembler;
  r.assembler_s = timed(*comm, [&] { assembler = std::make_unique<Assembler>(*space); });

  r.cells = mesh.num_global_cells;
  r.vertices = mesh.num_global_vertices;
  r.dofs = space->num_global_dofs();
  const long long my_cells = mesh.num_cells();
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_MIN, my_cells, Teuchos::outArg(r.min_rank_cells));
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, my_cells, Teuchos::outArg(r.max_rank_cells));

  const ReferenceTabulation tab(D, 1, 0);  // P1 stiffness: one point is exact
  const Kernel kernel{mesh, tab};

  // --- the assembly proper, repeated; one matrix alive at a time
  Teuchos::RCP<la::FECrsMatrix> A;
  std::vector<double> total, new_matrix, add_cells, finish, local_total, cpu;
  for (int rep = 0; rep < repetitions; ++rep) {
    A = Teuchos::null;  // freeing the previous matrix is not part of assembling this one
    Sample t;
    comm->barrier();
    const auto t0 = Clock::now();
    const double cpu0 = cpu_seconds();
    t.new_matrix = timed(*comm, [&] { A = assembler->new_matrix(); });
    t.add_cells = timed(*comm, [&] { assembler->add_cells<N>(*A, kernel); });
    t.finish = timed(*comm, [&] { Assembler::finish(*A); });
    t.local_total = seconds_since(t0);
    const double my_cpu = cpu_seconds() - cpu0;
    Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, my_cpu, Teuchos::outArg(t.cpu));
    Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, t.local_total, Teuchos::outArg(t.total));
    total.push_back(t.total);
    new_matrix.push_back(t.new_matrix);
    add_cells.push_back(t.add_cells);
    finish.push_back(t.finish);
    local_total.push_back(t.local_total);
    cpu.push_back(t.cpu);
  }
  r.total = summarize(total);
  r.new_matrix = summarize(new_matrix);
  r.add_cells = summarize(add_cells);
  r.finish = summarize(finish);
  r.cpu = summarize(cpu);
  const auto fastest = std::min_element(total.begin(), total.end()) - total.begin();
  r.cpu_over_wall = cpu[fastest] / total[fastest];

  // Per-rank throughput: each rank's own cells over its own clock (best repetition); with
  // one rank this is the single-core number the target is about. The per-phase barriers
  // make a fast rank wait for a slow one, so its clock includes that wait.
  const double my_rate = static_cast<double>(my_cells) / *std::min_element(local_total.begin(), local_total.end());
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_MIN, my_rate, Teuchos::outArg(r.min_rank_cells_per_s));
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, my_rate, Teuchos::outArg(r.max_rank_cells_per_s));

  // Sanity of what was timed: a Laplacian without boundary conditions maps constants to
  // zero, so max |A 1| must be round-off relative to a typical row (||A||_F / sqrt(rows)).
  {
    la::Vector ones(A->getDomainMap()), y(A->getRangeMap());
    ones.putScalar(1.0);
    A->apply(ones, y);
    r.frobenius = A->getFrobeniusNorm();
    r.row_sum_error = y.normInf() / (r.frobenius / std::sqrt(static_cast<double>(r.dofs)));
    r.nonzeros = static_cast<long long>(A->getGlobalNumEntries());
    r.csr_bytes = static_cast<double>(r.nonzeros) * (sizeof(double) + sizeof(la::LocalOrdinal)) +
                  static_cast<double>(r.dofs + 1) * sizeof(std::size_t);
  }

  // Split of add_cells: (a) scatter only: the same loop with a kernel that copies a fixed
  // element matrix (loop, setZero, copy and sum_into); (b) kernel only: every cell's
  // element matrix computed, summed into a sink instead of the matrix.
  ElementMatrix<N> fixed;
  fixed.setZero();
  kernel(0, fixed);
  std::vector<double> scatter_only, kernel_only;
  double sink = 0.0;
  for (int rep = 0; rep < repetitions; ++rep) {
    A = Teuchos::null;
    A = assembler->new_matrix();
    scatter_only.push_back(
        timed(*comm, [&] { assembler->add_cells<N>(*A, [&](int, ElementMatrix<N>& Ae) { Ae = fixed; }); }));
    kernel_only.push_back(timed(*comm, [&] {
      ElementMatrix<N> Ae;
      const int nc = mesh.num_cells();
      for (int c = 0; c < nc; ++c) {
        Ae.setZero();
        kernel(c, Ae);
        sink += Ae.sum();  // keeps every entry live
      }
    }));
    Assembler::finish(*A);
  }
  A = Teuchos::null;
  if (sink == 42.0) std::printf("(sink)\n");  // never true in practice; defeats elimination
  r.scatter_only = summarize(scatter_only);
  r.kernel_only = summarize(kernel_only);
  return r;
}

nlohmann::json to_json(const CaseResult& r, int ranks) {
  const double cells = static_cast<double>(r.cells);
  return {{"name", r.settings.name},
          {"dim", r.settings.dim},
          {"components", r.settings.components},
          {"element_matrix", std::to_string((r.settings.dim + 1) * r.settings.components) + "x" +
                                 std::to_string((r.settings.dim + 1) * r.settings.components)},
          {"mesh", {{"generator", "unit_box_mesh"}, {"h", r.settings.h}, {"level", r.settings.level}}},
          {"cells", r.cells},
          {"vertices", r.vertices},
          {"dofs", r.dofs},
          {"nonzeros", r.nonzeros},
          {"cells_per_rank_min", r.min_rank_cells},
          {"cells_per_rank_max", r.max_rank_cells},
          {"setup_seconds",
           {{"mesh", r.mesh_s},
            {"distribute", r.distribute_s},
            {"function_space", r.space_s},
            {"assembler", r.assembler_s},
            {"total", r.mesh_s + r.distribute_s + r.space_s + r.assembler_s}}},
          {"assembly", to_json(r.total)},
          {"new_matrix", to_json(r.new_matrix)},
          {"add_cells", to_json(r.add_cells)},
          {"finish", to_json(r.finish)},
          {"assembly_cpu", to_json(r.cpu)},
          {"cpu_over_wall_best", r.cpu_over_wall},
          {"add_cells_scatter_only", to_json(r.scatter_only)},
          {"kernel_only", to_json(r.kernel_only)},
          {"cells_per_s_best", cells / r.total.best},
          {"cells_per_s_median", cells / r.total.median},
          {"cells_per_s_per_rank_best", cells / r.total.best / ranks},
          {"cells_per_s_rank_min", r.min_rank_cells_per_s},
          {"cells_per_s_rank_max", r.max_rank_cells_per_s},
          {"ns_per_cell_per_rank_best", 1e9 * r.total.best * ranks / cells},
          {"csr_bytes", r.csr_bytes},
          {"csr_bytes_per_s_best", r.csr_bytes / r.total.best},
          {"check_row_sum_error_relative", r.row_sum_error},
          {"check_frobenius_norm", r.frobenius}};
}

}  // namespace

int main(int argc, char** argv) {
  Tpetra::ScopeGuard mpi(&argc, &argv);
  std::string json_path = "bench_assembly.json";
  bool quick = false, reorder = false;
  int repetitions = 5;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--quick") {
      quick = true;
    } else if (arg == "--reorder") {
      reorder = true;
    } else if (arg == "--repetitions" && i + 1 < argc) {
      repetitions = std::max(1, std::atoi(argv[++i]));
    } else if (arg == "-h" || arg == "--help") {
      std::cout << "usage: bench_assembly [JSON_PATH] [--quick] [--repetitions N] [--reorder]\n";
      return 0;
    } else {
      json_path = arg;
    }
  }
  auto comm = la::make_comm(MPI_COMM_WORLD);
  const bool root = comm->getRank() == 0;
  const int ranks = comm->getSize();

  // Coarse gmsh meshes refined uniformly (fast to make): 2D h = 0.01, level 3 gives about
  // 1.5M triangles; 3D h = 0.07, level 2 about 1.2M tetrahedra. --quick: two levels fewer.
  const int fewer = quick ? 2 : 0;
  const std::vector<Settings> settings = {
      {"2D P1 vector Laplacian", 2, 2, 0.01, 3 - fewer},
      {"3D P1 scalar Laplacian", 3, 1, 0.07, 2 - fewer},
  };

  // The memory bandwidth of this machine, in the same run, for context (bench_spmv's triad):
  // assembly of a large system streams the whole matrix at least once.
  comm->barrier();
  const auto triad = bench::stream_triad(quick ? (std::size_t(1) << 22) : (std::size_t(1) << 24), 5);

  std::vector<CaseResult> results;
  results.push_back(run_case<2, 2>(settings[0], repetitions, reorder, comm));
  results.push_back(run_case<3, 1>(settings[1], repetitions, reorder, comm));

  if (!root) return 0;
  std::printf("\nAssembly throughput: %d rank%s, %d repetitions%s; times are the slowest rank's\n\n", ranks,
              ranks > 1 ? "s" : "", repetitions, reorder ? ", mesh Z-order renumbered" : "");
  std::printf(
      "| case | cells | dofs | setup [s] | assembly best / median [ms] | cells/s per rank (best) "
      "| new_matrix / add_cells / finish [ms] | kernel only / scatter only [ms] | CPU / wall |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  nlohmann::json cases = nlohmann::json::array();
  for (const auto& r : results) {
    const double setup = r.mesh_s + r.distribute_s + r.space_s + r.assembler_s;
    std::printf("| %s | %lld | %lld | %.2f | %.0f / %.0f | %.2fM | %.0f / %.0f / %.0f | %.0f / %.0f | %.2f |\n",
                r.settings.name.c_str(), r.cells, r.dofs, setup, 1e3 * r.total.best, 1e3 * r.total.median,
                static_cast<double>(r.cells) / r.total.best / ranks * 1e-6, 1e3 * r.new_matrix.best,
                1e3 * r.add_cells.best, 1e3 * r.finish.best, 1e3 * r.kernel_only.best, 1e3 * r.scatter_only.best,
                r.cpu_over_wall);
    if (r.cpu_over_wall < 0.9) std::printf("  (warning: CPU / wall < 0.9, the core was shared)\n");
    if (!quick && r.cells < 1000000) std::printf("  (warning: fewer than 1M cells)\n");
    cases.push_back(to_json(r, ranks));
  }
  std::printf("\nsetup split [s] (mesh / distribute / FunctionSpace / Assembler graph):\n");
  for (const auto& r : results)
    std::printf("  %s: %.2f / %.2f / %.2f / %.2f\n", r.settings.name.c_str(), r.mesh_s, r.distribute_s, r.space_s,
                r.assembler_s);
  if (ranks > 1) {
    std::printf("per-rank throughput, each rank's cells over its own clock (min / max over ranks):\n");
    for (const auto& r : results)
      std::printf("  %s: %.2fM / %.2fM cells/s (cells per rank %lld..%lld)\n", r.settings.name.c_str(),
                  1e-6 * r.min_rank_cells_per_s, 1e-6 * r.max_rank_cells_per_s, r.min_rank_cells, r.max_rank_cells);
  }
  std::printf("check max|A 1| / (||A||_F / sqrt(rows)), round-off expected:");
  for (const auto& r : results) std::printf(" %.1e", r.row_sum_error);
  std::printf("\nSTREAM triad (rank 0): %.2f GB/s\n", triad.gb_per_s);

  const double rate_2d = static_cast<double>(results[0].cells) / results[0].total.best / ranks;
  const bool meets = rate_2d >= 1e6;
  std::printf("target >= 1M 2D P1 cells/s per core: %.3g cells/s per rank -> %s\n", rate_2d, meets ? "met" : "NOT met");

  const nlohmann::json out = {
      {"benchmark", "assembly"},
      {"mpi_ranks", ranks},
      {"quick", quick},
      {"reorder_z_curve", reorder},
      {"repetitions", repetitions},
      {"timing", "slowest rank per phase, after a barrier; assembly = new_matrix + add_cells + finish"},
      {"triad",
       {{"elements", triad.elements}, {"best_seconds_rank0", triad.best_seconds}, {"gb_per_s_rank0", triad.gb_per_s}}},
      {"cases", cases},
      {"target_cells_per_s_per_core_2d", 1e6},
      {"cells_per_s_per_rank_2d", rate_2d},
      {"meets_target", meets}};
  std::ofstream(json_path) << out.dump(2) << "\n";
  std::printf("wrote %s\n", json_path.c_str());
  return 0;
}
