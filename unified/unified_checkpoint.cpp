// UnifiedContinuum's checkpoint (unified_continuum.hpp): what a step reads, written and
// restored on any rank count.
#include "unified/unified_continuum.hpp"

#include "core/collective.hpp"

#include <mpi.h>

#include <algorithm>
#include <string>
#include <vector>

namespace fsilab::unified {

namespace {

/// Coordinates in Mesh::x layout as a vector of the P1 vector space V, on its owned nodes.
la::Vector as_vector(const FunctionSpace& V, const std::vector<double>& x) {
  la::Vector v(V.owned_map());
  const int d = V.components();
  auto w = v.getDataNonConst(0);
  for (int n = 0; n < V.num_owned_nodes(); ++n)
    for (int a = 0; a < d; ++a) w[n * d + a] = x[static_cast<std::size_t>(V.node_vertex(n)) * d + a];
  return v;
}

/// The inverse, on every local vertex: `v` is on V's overlap map.
std::vector<double> as_coordinates(const FunctionSpace& V, const la::Vector& v) {
  const int d = V.components();
  std::vector<double> x(static_cast<std::size_t>(V.num_nodes()) * d);
  auto w = v.getData(0);
  for (int n = 0; n < V.num_nodes(); ++n)
    for (int a = 0; a < d; ++a) x[static_cast<std::size_t>(V.node_vertex(n)) * d + a] = w[n * d + a];
  return x;
}

/// The per-cell tables of the checkpoint, on buffers of their own.
struct CellTables {
  std::vector<double> F, tau, phase, G0_inv, h0, carries;
  std::vector<CheckpointCellArray> list() {
    return {{"deformation_gradient", &F, 9},   {"solid_stress", &tau, 9},      {"phase", &phase, 1},
            {"reference_inverse", &G0_inv, 9}, {"reference_diameter", &h0, 1}, {"carries_state", &carries, 1}};
  }
};

}  // namespace

std::vector<CheckpointVector> UnifiedContinuum::vectors(la::Vector& motion_reference) const {
  // The extrapolated start's trend, so that a restart starts its first step as the run did;
  // a checkpoint from before it was kept restarts from the constant start once.
  return {{"solution", &space_, solution_.get()},
          {"motion_reference", &motion_->space(), &motion_reference},
          {"solution_rate", &space_, rate_.get(), true}};
}

void UnifiedContinuum::write_checkpoint(const std::string& path, const CheckpointState& state) const {
  CellTables cells;
  solid_state_.to_arrays(cells.F, cells.tau);
  solid_state_.references_to_arrays(cells.G0_inv, cells.h0, cells.carries);
  for (int c = 0; c < mesh_->num_cells(); ++c) cells.phase.push_back(static_cast<double>(phase_[c]));
  la::Vector reference = as_vector(motion_->space(), motion_->reference());
  fsilab::write_checkpoint(path, *mesh_, state, vectors(reference), cells.list());
}

CheckpointState UnifiedContinuum::read_checkpoint(const std::string& path) {
  CellTables cells;
  la::Vector reference(motion_->space().overlap_map());
  const CheckpointState state = fsilab::read_checkpoint(path, *mesh_, vectors(reference), cells.list());
  // The leaflets must be this case's; only contact may have closed fluid cells since.
  bool same_solid = true, changed = false;
  for (int c = 0; c < mesh_->num_cells(); ++c) {
    const Phase written = static_cast<Phase>(static_cast<int>(cells.phase[c]));
    same_solid = same_solid && (written == Phase::elastic_solid) == (phase_[c] == Phase::elastic_solid);
    changed = changed || written != phase_[c];
    phase_[c] = written;
  }
  throw_on_every_rank(mesh_->comm,
                      same_solid ? "" : path + ": the checkpoint's phase (fluid/solid cells) is not this case's");
  solid_state_.from_arrays(cells.F, cells.tau);
  solid_state_.references_from_arrays(cells.G0_inv, cells.h0, cells.carries);
  // The mesh motion as the run had it: built on the mesh of the last phase change (a contact,
  // a release), not on the restored mesh of a later step.
  const std::vector<double> motion_reference = as_coordinates(motion_->space(), reference);
  int rebuild = changed || motion_reference != motion_->reference() ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &rebuild, 1, MPI_INT, MPI_MAX, mesh_->comm);
  if (rebuild) {
    const std::vector<double> x = mesh_->x;
    mesh_->x = motion_reference;
    follow_phases();
    mesh_->x = x;
  }
  std::fill(mesh_velocity_.begin(), mesh_velocity_.end(), 0.0);  // recomputed by the next step's first move
  return state;
}

}  // namespace fsilab::unified
