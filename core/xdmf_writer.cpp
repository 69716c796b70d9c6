#include "core/xdmf_writer.hpp"

#include "core/collective.hpp"
#include "core/hdf5_file.hpp"
#include "core/lagrange.hpp"

#include <hdf5.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace fsilab {

static_assert(std::is_same_v<hid_t, std::int64_t>, "XdmfWriter keeps the HDF5 file id as int64");

// Shared with checkpoint.cpp: the parallel HDF5 plumbing (see hdf5_file.hpp).
using hdf5::block_offset;
using hdf5::Handle;
using hdf5::write_rows;

namespace {

// --- P2 node order --------------------------------------------------------------------------
// XDMF's Triangle_6 and Tetrahedron_10 are VTK's quadratic cells: vertices, then the edge
// midpoints in this order (pairs of cell vertices). Our P2 nodes follow lagrange.hpp's edge
// order; the permutation between the two is derived here at compile time, so the output stays
// right if either order changes.
constexpr int kXdmfTriangleEdges[3][2] = {{0, 1}, {1, 2}, {2, 0}};
constexpr int kXdmfTetrahedronEdges[6][2] = {{0, 1}, {1, 2}, {0, 2}, {0, 3}, {1, 3}, {2, 3}};

template <std::size_t N>
constexpr std::array<int, N> edge_permutation(const int (&xdmf)[N][2], const int (&ours)[N][2]) {
  std::array<int, N> p{};
  for (std::size_t i = 0; i < N; ++i) {
    p[i] = -1;
    for (std::size_t j = 0; j < N; ++j)
      if ((xdmf[i][0] == ours[j][0] && xdmf[i][1] == ours[j][1]) ||
          (xdmf[i][0] == ours[j][1] && xdmf[i][1] == ours[j][0]))
        p[i] = static_cast<int>(j);
  }
  return p;
}
template <std::size_t N>
constexpr bool is_permutation(const std::array<int, N>& p) {
  for (std::size_t i = 0; i < N; ++i) {
    if (p[i] < 0) return false;
    for (std::size_t j = 0; j < i; ++j)
      if (p[i] == p[j]) return false;
  }
  return true;
}
/// kXdmfFromOurs[i] = which of our edge nodes is XDMF's edge node i.
constexpr auto kTriangleXdmfFromOurs = edge_permutation(kXdmfTriangleEdges, kTriangleEdges);
constexpr auto kTetrahedronXdmfFromOurs = edge_permutation(kXdmfTetrahedronEdges, kTetrahedronEdges);
static_assert(is_permutation(kTriangleXdmfFromOurs), "lagrange.hpp triangle edges are not XDMF's");
static_assert(is_permutation(kTetrahedronXdmfFromOurs), "lagrange.hpp tetrahedron edges are not XDMF's");

/// Row of each owned entity in this rank's block; throws if the global numbers are not the
/// contiguous block [offset, offset + n) the Mesh contract promises.
std::vector<int> block_rows(const std::vector<GlobalIndex>& gids, GlobalIndex offset, const char* what) {
  const int n = static_cast<int>(gids.size());
  std::vector<int> rows(n);
  std::vector<char> seen(n, 0);
  for (int i = 0; i < n; ++i) {
    const GlobalIndex r = gids[i] - offset;
    if (r < 0 || r >= n || seen[r])
      throw std::runtime_error(std::string("XdmfWriter: owned ") + what +
                               " are not numbered contiguously per rank (global number " + std::to_string(gids[i]) +
                               " outside [" + std::to_string(offset) + ", " + std::to_string(offset + n) +
                               ") or repeated)");
    seen[r] = 1;
    rows[i] = static_cast<int>(r);
  }
  return rows;
}

/// How a field of `components` values per point is shown: XDMF type, stored columns, and
/// the column of each component (2D vectors padded to 3, 2D tensors to 3 x 3).
struct Layout {
  const char* type;
  int columns;
  std::vector<int> column_of;
};
Layout attribute_layout(int dim, int components) {
  Layout l{"Matrix", components, {}};
  for (int k = 0; k < components; ++k) l.column_of.push_back(k);
  if (components == 1) {
    l.type = "Scalar";
  } else if (components == dim) {
    l.type = "Vector";
    l.columns = 3;
  } else if (components == dim * dim) {
    l.type = "Tensor";
    l.columns = 9;
    for (int k = 0; k < components; ++k) l.column_of[k] = 3 * (k / dim) + k % dim;
  }
  return l;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

// --- fields ------------------------------------------------------------------------------------

XdmfWriter::Field XdmfWriter::Field::nodal(std::string name, const FunctionSpace& space, const la::Vector& values) {
  Field f;
  f.name = std::move(name);
  f.space = &space;
  f.values = &values;
  f.components = space.components();
  return f;
}

XdmfWriter::Field XdmfWriter::Field::cell(std::string name, std::vector<double> values, int components) {
  Field f;
  f.name = std::move(name);
  f.cell_values = std::move(values);
  f.components = components;
  return f;
}

XdmfWriter::Field XdmfWriter::rank_field(const Mesh& mesh) {
  return Field::cell("rank", std::vector<double>(mesh.num_cells(), static_cast<double>(mesh.rank())));
}

// --- files -------------------------------------------------------------------------------------

XdmfWriter::XdmfWriter(const Mesh& mesh, const std::string& directory, const std::string& base_name) : mesh_(&mesh) {
  const std::filesystem::path dir(directory);
  xdmf_path_ = (dir / (base_name + ".xdmf")).string();
  h5_path_ = (dir / (base_name + ".h5")).string();
  h5_name_ = base_name + ".h5";  // the .xdmf refers to its .h5 relative to itself

  std::string error;
  if (mesh.rank() == 0) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) error = "XdmfWriter: cannot create output directory " + directory + ": " + ec.message();
  }
  throw_on_every_rank(mesh.comm, error);

  Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, h5_path_, "make a file access list");
  H5Pset_fapl_mpio(access, mesh.comm, MPI_INFO_NULL);
  file_ = H5Fcreate(h5_path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access);
  if (file_ < 0) throw std::runtime_error(h5_path_ + ": HDF5 could not create the file for writing");

  try {
    vertex_offset_ = block_offset(mesh.comm, mesh.num_owned_vertices);
    const int nc = mesh.num_cells(), vpc = mesh.vertices_per_cell();
    const auto rows = block_rows(mesh.cell_gid, mesh.cell_offset, "cells");
    std::vector<GlobalIndex> topology(static_cast<std::size_t>(nc) * vpc);
    for (int c = 0; c < nc; ++c)
      for (int i = 0; i < vpc; ++i)
        topology[static_cast<std::size_t>(rows[c]) * vpc + i] = mesh.vertex_gid[mesh.cell_vertices(c)[i]];
    write_rows(file_, h5_path_, "/mesh/topology", mesh.num_global_cells, vpc, mesh.cell_offset, topology);
    H5Fflush(file_, H5F_SCOPE_GLOBAL);
    write_index();
  } catch (...) {
    H5Fclose(file_);
    throw;
  }
}

XdmfWriter::~XdmfWriter() {
  if (file_ >= 0) H5Fclose(file_);
}

// --- one step ----------------------------------------------------------------------------------

void XdmfWriter::write(double time, const std::vector<Field>& fields) {
  check_fields(fields);
  // Datasets are named by attempt, not by step, so that a step that failed half-way (its
  // datasets orphaned, never indexed) does not block the next one.
  const int k = attempts_++;
  Step step;
  step.time = time;

  if (geometry_changed() || last_geometry_.empty()) {
    last_geometry_ = write_geometry(k);
    const std::size_t n = static_cast<std::size_t>(mesh_->num_owned_vertices) * mesh_->dim;
    last_coordinates_.assign(mesh_->x.begin(), mesh_->x.begin() + static_cast<std::ptrdiff_t>(n));
    last_geometry_p2_.clear();  // stale now, even if this step has no P2 field
  }
  step.geometry = last_geometry_;

  const auto p2 = std::find_if(fields.begin(), fields.end(),
                               [](const Field& f) { return !f.is_cell_field() && f.space->degree() == 2; });
  if (p2 != fields.end()) {
    if (!p2_.space) write_topology_p2(*p2->space);
    if (last_geometry_p2_.empty()) last_geometry_p2_ = write_geometry_p2(k);
    step.geometry_p2 = last_geometry_p2_;
  }

  for (const Field& f : fields) step.attributes.push_back(f.is_cell_field() ? write_cell(f, k) : write_nodal(f, k));

  if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0)
    throw std::runtime_error(h5_path_ + ": HDF5 could not flush step " + std::to_string(k));
  steps_.push_back(std::move(step));
  write_index();
}

void XdmfWriter::check_fields(const std::vector<Field>& fields) const {
  std::string error;
  auto reject = [&](const Field& f, const std::string& why) {
    if (error.empty()) error = "XdmfWriter (" + xdmf_path_ + "): field '" + f.name + "' " + why;
  };
  const FunctionSpace* p2_reference = p2_.space;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const Field& f = fields[i];
    if (f.name.empty() || f.name.find('/') != std::string::npos || f.name == ".")
      reject(f, "has an unusable name (need a non-empty name without '/')");
    for (std::size_t j = 0; j < i; ++j)
      if (fields[j].name == f.name) reject(f, "appears twice in one step");
    if (f.is_cell_field()) {
      if (f.components < 1) reject(f, "has " + std::to_string(f.components) + " components (need >= 1)");
      const std::size_t expected = static_cast<std::size_t>(mesh_->num_cells()) * std::max(f.components, 0);
      if (f.cell_values.size() != expected)
        reject(f, "has " + std::to_string(f.cell_values.size()) + " cell values, expected " + std::to_string(expected) +
                      " (cells x components)");
      continue;
    }
    const FunctionSpace& V = *f.space;
    if (&V.mesh() != mesh_) {
      reject(f, "lives on a space of another mesh than the writer's");
      continue;
    }
    if (!f.values) {
      reject(f, "has no vector");
      continue;
    }
    const std::size_t length = f.values->getLocalLength();
    const std::size_t owned = V.num_owned_dofs(), overlap = static_cast<std::size_t>(V.num_nodes()) * V.components();
    if (length != owned && length != overlap)
      reject(f, "has a vector of local length " + std::to_string(length) + ", expected " + std::to_string(owned) +
                    " (owned map) or " + std::to_string(overlap) + " (overlap map)");
    if (V.degree() == 2) {
      // One P2 grid serves all P2 fields: their node numbering must be the same.
      if (!p2_reference) p2_reference = &V;
      bool same = V.num_nodes() == p2_reference->num_nodes();
      for (int n = 0; same && n < V.num_nodes(); ++n) same = V.node_gid(n) == p2_reference->node_gid(n);
      if (!same) reject(f, "is on a P2 space whose node numbering differs from the first P2 field's");
    }
  }
  throw_on_every_rank(mesh_->comm, error);
}

bool XdmfWriter::geometry_changed() const {
  const std::size_t n = static_cast<std::size_t>(mesh_->num_owned_vertices) * mesh_->dim;
  const bool same =
      last_coordinates_.size() == n && std::equal(last_coordinates_.begin(), last_coordinates_.end(), mesh_->x.begin());
  int local = same ? 0 : 1, any = 0;
  MPI_Allreduce(&local, &any, 1, MPI_INT, MPI_MAX, mesh_->comm);
  return any != 0;
}

std::string XdmfWriter::write_geometry(int step) {
  const Mesh& m = *mesh_;
  const int nov = m.num_owned_vertices, d = m.dim;
  const auto rows = block_rows({m.vertex_gid.begin(), m.vertex_gid.begin() + nov}, vertex_offset_, "vertices");
  std::vector<double> xyz(static_cast<std::size_t>(nov) * 3, 0.0);
  for (int v = 0; v < nov; ++v)
    for (int k = 0; k < d; ++k) xyz[static_cast<std::size_t>(rows[v]) * 3 + k] = m.vertex(v)[k];
  const std::string name = "/mesh/geometry/" + std::to_string(step);
  write_rows(file_, h5_path_, name, m.num_global_vertices, 3, vertex_offset_, xyz);
  return name;
}

void XdmfWriter::write_topology_p2(const FunctionSpace& V) {
  const Mesh& m = *mesh_;
  P2Layout layout;
  layout.space = &V;
  layout.num_global_nodes = V.num_global_nodes();
  layout.node_offset = block_offset(m.comm, V.num_owned_nodes());
  layout.node_gid.resize(V.num_nodes());
  for (int n = 0; n < V.num_nodes(); ++n) layout.node_gid[n] = V.node_gid(n);

  const int nc = m.num_cells(), vpc = m.vertices_per_cell(), npc = V.nodes_per_cell();
  const int* edge_order = m.dim == 2 ? kTriangleXdmfFromOurs.data() : kTetrahedronXdmfFromOurs.data();
  const auto rows = block_rows(m.cell_gid, m.cell_offset, "cells");
  std::vector<GlobalIndex> topology(static_cast<std::size_t>(nc) * npc);
  for (int c = 0; c < nc; ++c) {
    const int* nodes = V.cell_nodes(c);
    GlobalIndex* out = &topology[static_cast<std::size_t>(rows[c]) * npc];
    for (int i = 0; i < vpc; ++i) out[i] = V.node_gid(nodes[i]);
    for (int e = 0; e < npc - vpc; ++e) out[vpc + e] = V.node_gid(nodes[vpc + edge_order[e]]);
  }
  write_rows(file_, h5_path_, "/mesh/topology_p2", m.num_global_cells, npc, m.cell_offset, topology);
  p2_ = std::move(layout);  // only once the topology is in the file
}

std::string XdmfWriter::write_geometry_p2(int step) {
  const FunctionSpace& V = *p2_.space;
  const int no = V.num_owned_nodes();
  const auto rows = block_rows({p2_.node_gid.begin(), p2_.node_gid.begin() + no}, p2_.node_offset, "P2 nodes");
  std::vector<double> xyz(static_cast<std::size_t>(no) * 3);
  for (int n = 0; n < no; ++n) {
    const auto p = V.node_coordinates(n);
    std::copy(p.begin(), p.end(), xyz.begin() + static_cast<std::ptrdiff_t>(rows[n]) * 3);
  }
  const std::string name = "/mesh/geometry_p2/" + std::to_string(step);
  write_rows(file_, h5_path_, name, p2_.num_global_nodes, 3, p2_.node_offset, xyz);
  return name;
}

XdmfWriter::Attribute XdmfWriter::write_nodal(const Field& f, int step) {
  const FunctionSpace& V = *f.space;
  const int no = V.num_owned_nodes(), nc = V.components();
  const Layout layout = attribute_layout(mesh_->dim, nc);

  // P1 rows are the P1 grid's vertices; P2 rows are the P2 grid's nodes.
  std::vector<GlobalIndex> gids(no);
  GlobalIndex offset = 0, global_rows = 0;
  if (V.degree() == 1) {
    for (int n = 0; n < no; ++n) gids[n] = mesh_->vertex_gid[V.node_vertex(n)];
    offset = vertex_offset_;
    global_rows = mesh_->num_global_vertices;
  } else {
    for (int n = 0; n < no; ++n) gids[n] = V.node_gid(n);
    offset = p2_.node_offset;
    global_rows = p2_.num_global_nodes;
  }
  const auto rows = block_rows(gids, offset, V.degree() == 1 ? "P1 nodes" : "P2 nodes");

  const auto values = f.values->getData(0);
  std::vector<double> data(static_cast<std::size_t>(no) * layout.columns, 0.0);
  for (int n = 0; n < no; ++n)
    for (int k = 0; k < nc; ++k)
      data[static_cast<std::size_t>(rows[n]) * layout.columns + layout.column_of[k]] =
          values[static_cast<std::size_t>(n) * nc + k];

  Attribute a{f.name,      "Node",         layout.type,    "/fields/" + f.name + "/" + std::to_string(step),
              global_rows, layout.columns, V.degree() == 2};
  write_rows(file_, h5_path_, a.dataset, a.rows, a.columns, offset, data);
  return a;
}

XdmfWriter::Attribute XdmfWriter::write_cell(const Field& f, int step) {
  const Mesh& m = *mesh_;
  const int nc = m.num_cells(), comps = f.components;
  const Layout layout = attribute_layout(m.dim, comps);
  const auto rows = block_rows(m.cell_gid, m.cell_offset, "cells");
  std::vector<double> data(static_cast<std::size_t>(nc) * layout.columns, 0.0);
  for (int c = 0; c < nc; ++c)
    for (int k = 0; k < comps; ++k)
      data[static_cast<std::size_t>(rows[c]) * layout.columns + layout.column_of[k]] =
          f.cell_values[static_cast<std::size_t>(c) * comps + k];

  Attribute a{f.name,         "Cell", layout.type, "/fields/" + f.name + "/" + std::to_string(step), m.num_global_cells,
              layout.columns, false};
  write_rows(file_, h5_path_, a.dataset, a.rows, a.columns, m.cell_offset, data);
  return a;
}

// --- the index ---------------------------------------------------------------------------------

void XdmfWriter::write_index() const {
  std::string error;
  if (mesh_->rank() == 0) {
    const Mesh& m = *mesh_;
    const GlobalIndex cells = m.num_global_cells;
    auto data_item = [&](std::ostream& out, const std::string& dataset, GlobalIndex rows, int columns, bool integer) {
      out << "<DataItem Dimensions=\"" << rows;
      if (columns > 1) out << ' ' << columns;
      out << "\" NumberType=\"" << (integer ? "Int" : "Float") << "\" Precision=\"8\" Format=\"HDF\">"
          << xml_escape(h5_name_) << ':' << dataset << "</DataItem>\n";
    };
    auto grid = [&](std::ostream& out, const Step& s, bool p2) {
      const int npc = p2 ? lagrange_nodes_per_cell(m.dim, 2) : m.vertices_per_cell();
      const char* type = m.dim == 2 ? (p2 ? "Triangle_6" : "Triangle") : (p2 ? "Tetrahedron_10" : "Tetrahedron");
      out << "      <Grid Name=\"" << (p2 ? "mesh_p2" : "mesh") << "\" GridType=\"Uniform\">\n"
          << "        <Time Value=\"" << s.time << "\"/>\n"
          << "        <Topology TopologyType=\"" << type << "\" NumberOfElements=\"" << cells << "\" NodesPerElement=\""
          << npc << "\">\n          ";
      data_item(out, p2 ? "/mesh/topology_p2" : "/mesh/topology", cells, npc, true);
      out << "        </Topology>\n        <Geometry GeometryType=\"XYZ\">\n          ";
      data_item(out, p2 ? s.geometry_p2 : s.geometry, p2 ? p2_.num_global_nodes : m.num_global_vertices, 3, false);
      out << "        </Geometry>\n";
      for (const Attribute& a : s.attributes) {
        if (a.center == "Node" && a.on_p2 != p2) continue;
        out << "        <Attribute Name=\"" << xml_escape(a.name) << "\" AttributeType=\"" << a.type << "\" Center=\""
            << a.center << "\">\n          ";
        data_item(out, a.dataset, a.rows, a.columns, false);
        out << "        </Attribute>\n";
      }
      out << "      </Grid>\n";
    };

    std::ostringstream out;
    out.precision(17);  // times exactly as computed
    out << "<?xml version=\"1.0\"?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
        << "<Xdmf Version=\"3.0\">\n  <Domain>\n"
        << "    <Grid Name=\"mesh\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const Step& s : steps_) grid(out, s, false);
    out << "    </Grid>\n";
    if (p2_.space) {
      out << "    <Grid Name=\"mesh_p2\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
      for (const Step& s : steps_)
        if (!s.geometry_p2.empty()) grid(out, s, true);
      out << "    </Grid>\n";
    }
    out << "  </Domain>\n</Xdmf>\n";

    // Write aside and rename, so that a reader (or a crash) never sees half a file.
    const std::string partial = xdmf_path_ + ".partial";
    {
      std::ofstream file(partial, std::ios::trunc);
      file << out.str();
      file.close();
      if (!file) error = "XdmfWriter: cannot write " + partial;
    }
    if (error.empty() && std::rename(partial.c_str(), xdmf_path_.c_str()) != 0)
      error = "XdmfWriter: cannot rename " + partial + " to " + xdmf_path_;
  }
  throw_on_every_rank(mesh_->comm, error);
}

}  // namespace fsilab
