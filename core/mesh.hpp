#pragma once
/// Simplicial meshes (triangles in 2D, tetrahedra in 3D).
///
/// Two views of a mesh exist. `GlobalMesh` is the whole mesh as gmsh produced it, held by one
/// process while it is built and partitioned. `Mesh` is one MPI rank's part after
/// `distribute()` (partition.hpp): the cells it owns, every vertex and edge those cells touch
/// (owned ones first, then ghosts owned by a neighbour), and the boundary facets of its cells.
///
/// Global numbers of vertices, edges and cells are contiguous per owning rank (rank r owns
/// [offset_r, offset_r + n_r)), which makes the Tpetra maps contiguous and lets each rank write
/// its block of an HDF5 dataset as one hyperslab. `original_id` keeps the number the entity had
/// in the GlobalMesh, which is independent of the rank count: checkpoints and cross-rank
/// comparisons use it.
///
/// Coordinates are mutable: the ALE solvers move the vertices; everything geometric (volumes,
/// diameters, reference maps) is computed from the current coordinates on demand.

#include <mpi.h>

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace fsilab {

using GlobalIndex = long long;  // matches Tpetra's default global ordinal

/// Physical group names from gmsh, by (dimension, tag).
struct PhysicalNames {
  std::map<std::string, int> cell_groups;   ///< name -> tag of a dim-dimensional group
  std::map<std::string, int> facet_groups;  ///< name -> tag of a (dim-1)-dimensional group
  std::map<std::string, int> point_groups;  ///< name -> tag of a 0-dimensional group (probes)

  /// Tag of a group by name; throws std::runtime_error naming the group and the known ones.
  int cell_tag(const std::string& name) const;
  int facet_tag(const std::string& name) const;
};

/// The whole mesh on one process (what gmsh produced).
struct GlobalMesh {
  int dim = 2;
  std::vector<double> x;          ///< dim * num_vertices coordinates
  std::vector<int> cells;         ///< (dim+1) * num_cells vertex indices
  std::vector<int> cell_marker;   ///< physical tag per cell (0 if none)
  std::vector<int> facets;        ///< dim * num_facets vertex indices (marked boundary facets)
  std::vector<int> facet_marker;  ///< physical tag per facet
  PhysicalNames names;

  int num_vertices() const { return static_cast<int>(x.size()) / dim; }
  int num_cells() const { return static_cast<int>(cells.size()) / (dim + 1); }
  int num_facets() const { return static_cast<int>(facets.size()) / dim; }
  int vertices_per_cell() const { return dim + 1; }
};

/// One rank's part of a distributed mesh.
struct Mesh {
  MPI_Comm comm = MPI_COMM_WORLD;
  int dim = 2;

  // --- vertices: [0, num_owned_vertices) owned, the rest ghosts
  std::vector<double> x;                ///< dim * num_vertices, current coordinates
  std::vector<GlobalIndex> vertex_gid;  ///< global number (contiguous per owner)
  std::vector<GlobalIndex> vertex_original_id;
  std::vector<int> vertex_owner;  ///< owning rank
  int num_owned_vertices = 0;
  GlobalIndex num_global_vertices = 0;

  // --- edges (needed by P2): [0, num_owned_edges) owned, the rest ghosts
  std::vector<int> edges;  ///< 2 * num_edges local vertex indices
  std::vector<GlobalIndex> edge_gid;
  std::vector<int> edge_owner;
  int num_owned_edges = 0;
  GlobalIndex num_global_edges = 0;
  std::vector<int> cell_edges;  ///< edges_per_cell() local edge indices per cell,
                                ///< in the reference order of lagrange.hpp

  // --- cells: all owned by this rank
  std::vector<int> cells;             ///< (dim+1) * num_cells local vertex indices
  std::vector<GlobalIndex> cell_gid;  ///< global number (contiguous per rank)
  std::vector<GlobalIndex> cell_original_id;
  std::vector<int> cell_marker;
  GlobalIndex num_global_cells = 0;
  GlobalIndex cell_offset = 0;  ///< first global cell number of this rank

  // --- boundary facets of this rank's cells that carry a physical tag
  std::vector<int> facets;  ///< dim * num_facets local vertex indices
  std::vector<int> facet_marker;
  std::vector<int> facet_cell;         ///< the local cell the facet belongs to
  std::vector<int> facet_local_index;  ///< which facet of that cell (opposite vertex index)

  PhysicalNames names;

  int num_vertices() const { return static_cast<int>(vertex_gid.size()); }
  int num_edges() const { return static_cast<int>(edge_gid.size()); }
  int num_cells() const { return static_cast<int>(cells.size()) / (dim + 1); }
  int num_facets() const { return static_cast<int>(facet_marker.size()); }
  int vertices_per_cell() const { return dim + 1; }
  int edges_per_cell() const { return dim == 2 ? 3 : 6; }

  const int* cell_vertices(int c) const { return &cells[static_cast<size_t>(c) * (dim + 1)]; }
  const double* vertex(int v) const { return &x[static_cast<size_t>(v) * dim]; }

  /// Signed volume (area in 2D) of a cell from the current coordinates; negative = inverted.
  double cell_volume(int c) const;
  /// Longest edge of a cell (the h of the stabilization parameters).
  double cell_diameter(int c) const;
  /// Mean of a cell's vertices, from the current coordinates (component 2 is 0 in 2D).
  std::array<double, 3> cell_centroid(int c) const;
  /// Measure (length in 2D, area in 3D) of a boundary facet.
  double facet_measure(int f) const;

  int rank() const;
  int size() const;
};

}  // namespace fsilab
