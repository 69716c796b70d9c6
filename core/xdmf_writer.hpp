#pragma once
/// Time series of fields for ParaView: one XDMF 3 file (`<base>.xdmf`, the index) and one
/// HDF5 file (`<base>.h5`, the data), written in parallel.
///
/// Every rank writes the block of rows it owns (vertices, P2 nodes, cells) as one collective
/// hyperslab. Rows are global numbers (Mesh::vertex_gid, FunctionSpace::node_gid,
/// Mesh::cell_gid), which follow the partition: the datasets have the same shapes on any rank
/// count, their row order differs. The topology lists global vertex (P2: node) numbers.
///
/// Two grids: "mesh" (the P1 mesh: P1 fields and cell fields) and, from the first step that
/// has a P2 field, "mesh_p2" (Triangle_6 / Tetrahedron_10 cells on the P2 nodes; cell fields
/// appear on it too). The geometry is written at every step whose coordinates differ from the
/// last written ones (ALE), otherwise the previous geometry is referenced.
///
/// Crash safety: after every step the .h5 is flushed and rank 0 rewrites the .xdmf (through a
/// temporary file and a rename), so a run that dies leaves a valid file of all steps so far.
///
/// HDF5 layout: /mesh/topology, /mesh/topology_p2, /mesh/geometry/<k>, /mesh/geometry_p2/<k>,
/// /fields/<name>/<k>, k = the number of the write() call (the step, unless one failed).
/// Vectors are padded to 3 components and dim x dim tensors to 3 x 3 in 2D, which is what
/// ParaView expects; other component counts are written as an XDMF "Matrix".
///
/// Every method is collective over mesh.comm and every rank must pass the same list of fields
/// (names, kinds, spaces) in the same order. The writer keeps a pointer to the mesh: the mesh
/// must outlive it.

#include "core/function_space.hpp"
#include "core/linalg.hpp"
#include "core/mesh.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace fsilab {

class XdmfWriter {
 public:
  /// One field of a step: nodal (a vector of a P1 or P2 space) or cellwise.
  struct Field {
    std::string name;
    /// Nodal field: values on space->owned_map() (an overlap-map vector is accepted too; its
    /// owned dofs come first). dof = node * components + component.
    const FunctionSpace* space = nullptr;
    const la::Vector* values = nullptr;
    /// Cell field (space == nullptr): `components` values per local cell, cell-major.
    /// (A nodal field's components are its space's; this member is then ignored.)
    std::vector<double> cell_values;
    int components = 1;

    static Field nodal(std::string name, const FunctionSpace& space, const la::Vector& values);
    static Field cell(std::string name, std::vector<double> values, int components = 1);
    bool is_cell_field() const { return space == nullptr; }
  };

  /// Cell field "rank": the rank that owns each cell (to see the partition in ParaView).
  static Field rank_field(const Mesh& mesh);

  /// Creates (truncates) `directory/base_name.h5` and `.xdmf`; creates the directory if needed.
  XdmfWriter(const Mesh& mesh, const std::string& directory, const std::string& base_name = "fields");
  ~XdmfWriter();
  XdmfWriter(const XdmfWriter&) = delete;
  XdmfWriter& operator=(const XdmfWriter&) = delete;

  /// Append a time step. Throws std::runtime_error on a bad field (unknown space, wrong
  /// vector length, duplicate or unusable name) or an HDF5 failure; the files stay valid.
  void write(double time, const std::vector<Field>& fields);

  int num_steps() const { return static_cast<int>(steps_.size()); }
  const std::string& xdmf_path() const { return xdmf_path_; }
  const std::string& h5_path() const { return h5_path_; }

 private:
  /// What the .xdmf says about one dataset (kept to rewrite the index after every step).
  struct Attribute {
    std::string name, center, type, dataset;  ///< center "Node" or "Cell"; type Scalar/Vector/...
    GlobalIndex rows = 0;
    int columns = 1;  ///< 1 means a one-dimensional dataset
    bool on_p2 = false;
  };
  struct Step {
    double time = 0.0;
    std::string geometry, geometry_p2;  ///< datasets; geometry_p2 empty without P2 fields
    std::vector<Attribute> attributes;
  };
  /// The P2 node numbering the "mesh_p2" grid was written with.
  struct P2Layout {
    const FunctionSpace* space = nullptr;
    std::vector<GlobalIndex> node_gid;
    GlobalIndex num_global_nodes = 0, node_offset = 0;
  };

  void check_fields(const std::vector<Field>& fields) const;
  bool geometry_changed() const;
  std::string write_geometry(int step);
  std::string write_geometry_p2(int step);
  void write_topology_p2(const FunctionSpace& space);
  Attribute write_nodal(const Field& field, int step);
  Attribute write_cell(const Field& field, int step);
  void write_index() const;

  const Mesh* mesh_;
  std::string xdmf_path_, h5_path_, h5_name_;
  std::int64_t file_ = -1;  // hid_t, kept out of this header
  GlobalIndex vertex_offset_ = 0;
  std::vector<double> last_coordinates_;
  std::string last_geometry_, last_geometry_p2_;
  P2Layout p2_;
  std::vector<Step> steps_;
  int attempts_ = 0;
};

}  // namespace fsilab
