#pragma once
/// Checkpoints: everything a run needs to resume, in one HDF5 file, readable on any rank count.
///
/// Every entity is stored under its rank-independent key (FunctionSpace::node_original_id,
/// Mesh::vertex_original_id, Mesh::cell_original_id), so a checkpoint written on 4 ranks is
/// read on 1 or 3 and every value lands on the same node. Values are stored as IEEE doubles
/// and come back bitwise identical. The current (moved) mesh coordinates are always saved and
/// restored, so that ALE runs resume on the mesh they stopped on.
///
/// The file is written beside its final name, synced to disk and renamed into place once
/// complete: a run that dies while checkpointing keeps its previous checkpoint. Every table
/// carries a checksum that reading verifies, and a file that is not HDF5, is cut short or
/// fails a checksum is refused naming the file and what is wrong (checkpoint_integrity.hpp).
///
/// HDF5 layout (rows in the writer's global order; readers never rely on that order):
///   attributes on /: format "fsilab-checkpoint", version (2), time, step, dim, ranks,
///                                   metadata_checksum
///   /metadata                       JSON text (CheckpointState::metadata)
///   /mesh/vertex_original_id (Nv)   /mesh/x (Nv x dim)   /mesh/cell_original_id (Nc),
///                                   attribute checksum on /mesh
///   /vectors/<name>/original_id (N) /vectors/<name>/values (N x components), attributes
///                                   degree, components, checksum
///   /cells/<name>/values (Nc x components) in /mesh/cell_original_id order, attributes
///                                   components, checksum
///
/// Every function is collective (over mesh.comm, or the comm it is given).

#include "core/function_space.hpp"
#include "core/linalg.hpp"
#include "core/mesh.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace fsilab {

/// Time-level data that is not a field: time, step, and anything else a strategy needs to
/// resume (output counters, relaxation factors, coupling history, case name...). The metadata
/// of rank 0 is the one saved.
struct CheckpointState {
  double time = 0.0;
  long long step = 0;
  nlohmann::json metadata = nlohmann::json::object();
};

/// A distributed vector of a space. Written: its owned values are read. Restored: its values
/// on every local dof are set. The vector may be on space.owned_map() or space.overlap_map()
/// (then ghost dofs are restored too). The space may be on another mesh than the checkpoint's
/// (same communicator): a partitioned run saves its solid beside the fluid mesh; only the
/// checkpoint's mesh has its coordinates saved.
struct CheckpointVector {
  std::string name;
  const FunctionSpace* space = nullptr;
  la::Vector* values = nullptr;
  /// Restored only where the file has it (a vector later versions added): else left as it is.
  bool optional = false;
};

/// Per-cell data (phase, solid stress state, deformation gradient...): `components` values
/// per local cell, cell-major. Restored arrays are resized to num_cells * components.
struct CheckpointCellArray {
  std::string name;
  std::vector<double>* values = nullptr;
  int components = 1;
};

/// Write `path` (an .h5 file; its directory must exist). Throws std::runtime_error naming the
/// path and the offending entry on bad input or an HDF5 failure.
void write_checkpoint(const std::string& path, const Mesh& mesh, const CheckpointState& state,
                      const std::vector<CheckpointVector>& vectors,
                      const std::vector<CheckpointCellArray>& cell_arrays = {});

/// Read `path` into `mesh` (coordinates), the vectors and the cell arrays, which must be on the
/// same mesh (same original ids) and spaces (degree, components) as when written; entries of
/// the file not asked for are ignored. Throws std::runtime_error naming the path and what
/// differs (missing file, missing name, other mesh or space).
CheckpointState read_checkpoint(const std::string& path, Mesh& mesh, const std::vector<CheckpointVector>& vectors,
                                const std::vector<CheckpointCellArray>& cell_arrays = {});

/// Only the time, step and metadata of `path` (to decide what to ask read_checkpoint for, or
/// to refuse a checkpoint of another case before touching any state). Collective over comm.
CheckpointState read_checkpoint_state(const std::string& path, MPI_Comm comm);

}  // namespace fsilab
