#include "core/checkpoint.hpp"

#include "core/checkpoint_integrity.hpp"
#include "core/collective.hpp"
#include "core/hdf5_file.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <type_traits>
#include <unordered_map>

namespace fsilab {

using hdf5::block_offset;
using hdf5::file_type;
using hdf5::Handle;
using hdf5::memory_type;
using hdf5::write_rows;

namespace {

namespace integrity = checkpoint_integrity;

constexpr const char* kFormat = "fsilab-checkpoint";
constexpr long long kVersion = 2;  // 2: checksums (checkpoint_integrity.hpp)

// --- HDF5 ----------------------------------------------------------------------------------------
// Writing rows, the handle and the type mapping are shared with xdmf_writer.cpp (hdf5_file.hpp);
// reading and attributes below only checkpoints need.

/// The whole dataset `name` (every rank reads all of it: checkpoints are small next to the
/// run), with its row count and columns (1 for a one-dimensional dataset).
template <class T>
std::vector<T> read_all(hid_t file, const std::string& path, const std::string& name, GlobalIndex& rows, int& columns) {
  const std::string what = "read dataset " + name;
  Handle dataset(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose, path, what);
  Handle space(H5Dget_space(dataset), H5Sclose, path, what);
  hsize_t dims[2] = {0, 1};
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 1 || rank > 2) throw std::runtime_error(path + ": dataset " + name + " is not a table");
  H5Sget_simple_extent_dims(space, dims, nullptr);
  rows = static_cast<GlobalIndex>(dims[0]);
  columns = rank == 1 ? 1 : static_cast<int>(dims[1]);
  std::vector<T> data(static_cast<std::size_t>(dims[0] * (rank == 1 ? 1 : dims[1])));
  if (!data.empty() && H5Dread(dataset, memory_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
    throw std::runtime_error(path + ": HDF5 could not " + what);
  return data;
}

/// Collective (every rank passes the same value): a scalar attribute of `object`.
template <class T>
void write_attribute(hid_t object, const std::string& path, const char* name, const T& value) {
  const std::string what = std::string("write attribute ") + name;
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, path, what);
  if constexpr (std::is_same_v<T, std::string>) {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose, path, what);
    H5Tset_size(type, std::max<std::size_t>(value.size(), 1));
    Handle attribute(H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, path, what);
    std::string padded = value;
    padded.resize(std::max<std::size_t>(value.size(), 1), '\0');
    if (H5Awrite(attribute, type, padded.data()) < 0) throw std::runtime_error(path + ": HDF5 could not " + what);
  } else {
    Handle attribute(H5Acreate2(object, name, file_type<T>(), space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, path, what);
    if (H5Awrite(attribute, memory_type<T>(), &value) < 0) throw std::runtime_error(path + ": HDF5 could not " + what);
  }
}

template <class T>
T read_attribute(hid_t object, const std::string& path, const std::string& where, const char* name) {
  if (H5Aexists(object, name) <= 0)
    throw std::runtime_error(path + ": " + where + " has no attribute '" + name + "' (not an fsilab checkpoint?)");
  const std::string what = std::string("read attribute ") + name;
  Handle attribute(H5Aopen(object, name, H5P_DEFAULT), H5Aclose, path, what);
  T value{};
  if constexpr (std::is_same_v<T, std::string>) {
    Handle type(H5Aget_type(attribute), H5Tclose, path, what);
    if (H5Tget_class(type) != H5T_STRING) throw std::runtime_error(path + ": attribute " + name + " is not text");
    std::string buffer(H5Tget_size(type), '\0');
    if (H5Aread(attribute, type, buffer.data()) < 0) throw std::runtime_error(path + ": HDF5 could not " + what);
    value = buffer.substr(0, buffer.find('\0'));
  } else {
    if (H5Aread(attribute, memory_type<T>(), &value) < 0) throw std::runtime_error(path + ": HDF5 could not " + what);
  }
  return value;
}

/// Checksums are stored as the bits of a signed 64-bit attribute (the type the file has).
void write_checksum(hid_t object, const std::string& path, const char* name, std::uint64_t sum) {
  long long bits = 0;
  std::memcpy(&bits, &sum, sizeof bits);
  write_attribute(object, path, name, bits);
}

/// Throws unless `computed` is the checksum stored as attribute `name` of `object`.
void verify_checksum(hid_t object, const std::string& path, const std::string& what, const char* name,
                     std::uint64_t computed) {
  const long long bits = read_attribute<long long>(object, path, what, name);
  std::uint64_t stored = 0;
  std::memcpy(&stored, &bits, sizeof stored);
  if (stored != computed)
    throw std::runtime_error(
        fmt::format("{}: {} fails its checksum (stored {:016x}, its data give {:016x}): the "
                    "file is damaged; it is not resumed",
                    path, what, stored, computed));
}

/// Whether the object `name` ("/a/b/c") exists, checking each level (H5Lexists does not).
bool exists(hid_t file, const std::string& name) {
  for (std::size_t end = name.find('/', 1);; end = name.find('/', end + 1)) {
    if (H5Lexists(file, name.substr(0, end).c_str(), H5P_DEFAULT) <= 0) return false;
    if (end == std::string::npos) return true;
  }
}

std::vector<std::string> children(hid_t file, const std::string& group) {
  std::vector<std::string> names;
  if (!exists(file, group)) return names;
  H5Literate_by_name(
      file, group.c_str(), H5_INDEX_NAME, H5_ITER_INC, nullptr,
      [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
        static_cast<std::vector<std::string>*>(out)->push_back(name);
        return 0;
      },
      &names, H5P_DEFAULT);
  return names;
}

// --- MPI helpers -------------------------------------------------------------------------------

GlobalIndex global_sum(MPI_Comm comm, GlobalIndex local) {
  GlobalIndex total = 0;
  MPI_Allreduce(&local, &total, 1, MPI_LONG_LONG, MPI_SUM, comm);
  return total;
}

template <class T>
void broadcast(T& value, MPI_Comm comm) {
  MPI_Bcast(&value, sizeof(T), MPI_BYTE, 0, comm);
}
void broadcast(std::string& s, MPI_Comm comm) {
  long long n = static_cast<long long>(s.size());
  broadcast(n, comm);
  s.resize(static_cast<std::size_t>(n));
  MPI_Bcast(s.data(), static_cast<int>(n), MPI_CHAR, 0, comm);
}

/// The local nodes a vector covers: the owned ones (owned map) or all (overlap map); -1 when
/// its length fits neither.
int nodes_covered(const FunctionSpace& V, const la::Vector& u) {
  const std::size_t length = u.getLocalLength();
  if (length == static_cast<std::size_t>(V.num_owned_dofs())) return V.num_owned_nodes();
  if (length == static_cast<std::size_t>(V.num_nodes()) * V.components()) return V.num_nodes();
  return -1;
}

/// The reason the request lists cannot be used, or "".
std::string check_request(const std::string& path, const Mesh& mesh, const std::vector<CheckpointVector>& vectors,
                          const std::vector<CheckpointCellArray>& cell_arrays, bool writing) {
  auto usable = [](const std::string& name) {
    return !name.empty() && name.find('/') == std::string::npos && name != ".";
  };
  const std::string where = path + ": ";
  for (std::size_t i = 0; i < vectors.size(); ++i) {
    const auto& v = vectors[i];
    const std::string what = where + "vector '" + v.name + "' ";
    if (!usable(v.name)) return what + "has an unusable name (need a non-empty name without '/')";
    for (std::size_t j = 0; j < i; ++j)
      if (vectors[j].name == v.name) return what + "is listed twice";
    if (!v.space || !v.values) return what + "has no space or no vector";
    // Another mesh of the same ranks is fine (a partitioned run's solid): a vector is matched
    // by its own space's node ids, never by the vertices of `mesh`.
    if (v.space->mesh().comm != mesh.comm) return what + "lives on a mesh of another communicator";
    if (nodes_covered(*v.space, *v.values) < 0)
      return what + "has local length " + std::to_string(v.values->getLocalLength()) + ", expected " +
             std::to_string(v.space->num_owned_dofs()) + " (owned map) or " +
             std::to_string(v.space->num_nodes() * v.space->components()) + " (overlap map)";
  }
  for (std::size_t i = 0; i < cell_arrays.size(); ++i) {
    const auto& a = cell_arrays[i];
    const std::string what = where + "cell array '" + a.name + "' ";
    if (!usable(a.name)) return what + "has an unusable name (need a non-empty name without '/')";
    for (std::size_t j = 0; j < i; ++j)
      if (cell_arrays[j].name == a.name) return what + "is listed twice";
    if (!a.values || a.components < 1) return what + "has no array or fewer than 1 component";
    const std::size_t expected = static_cast<std::size_t>(mesh.num_cells()) * a.components;
    if (writing && a.values->size() != expected)
      return what + "has " + std::to_string(a.values->size()) + " values, expected " + std::to_string(expected) +
             " (cells x components)";
  }
  return "";
}

/// Row of each original id in a stored id list.
std::unordered_map<GlobalIndex, std::size_t> index_of(const std::vector<GlobalIndex>& ids) {
  std::unordered_map<GlobalIndex, std::size_t> index;
  index.reserve(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) index.emplace(ids[i], i);
  return index;
}

/// The mesh: owned vertices with their current coordinates, all (owned) cells, their checksum.
void write_mesh(hid_t file, const std::string& partial, const Mesh& mesh) {
  const MPI_Comm comm = mesh.comm;
  const int nov = mesh.num_owned_vertices, nc = mesh.num_cells(), d = mesh.dim;
  const GlobalIndex vertex_offset = block_offset(comm, nov), cell_offset = block_offset(comm, nc);
  const GlobalIndex num_vertices = global_sum(comm, nov), num_cells = global_sum(comm, nc);
  write_rows(file, partial, "/mesh/vertex_original_id", num_vertices, 1, vertex_offset,
             std::vector<GlobalIndex>(mesh.vertex_original_id.begin(), mesh.vertex_original_id.begin() + nov));
  write_rows(file, partial, "/mesh/x", num_vertices, d, vertex_offset,
             std::vector<double>(mesh.x.begin(), mesh.x.begin() + static_cast<std::ptrdiff_t>(nov) * d));
  write_rows(file, partial, "/mesh/cell_original_id", num_cells, 1, cell_offset, mesh.cell_original_id);
  {
    const std::uint64_t sum =
        integrity::rows_checksum(mesh.vertex_original_id.data(), mesh.x.data(), nov, d) +
        integrity::rows_checksum(mesh.cell_original_id.data(), nullptr, static_cast<std::size_t>(nc), 0);
    Handle group(H5Oopen(file, "/mesh", H5P_DEFAULT), H5Oclose, partial, "open /mesh");
    write_checksum(group, partial, "checksum", integrity::summed(sum, comm));
  }
}

}  // namespace

// --- writing -----------------------------------------------------------------------------------

void write_checkpoint(const std::string& path, const Mesh& mesh, const CheckpointState& state,
                      const std::vector<CheckpointVector>& vectors,
                      const std::vector<CheckpointCellArray>& cell_arrays) {
  const MPI_Comm comm = mesh.comm;
  throw_on_every_rank(comm, check_request(path, mesh, vectors, cell_arrays, true));

  // Rank 0's state is the one saved; every rank must write the same attributes.
  double time = state.time;
  long long step = state.step;
  std::string metadata = state.metadata.dump();
  broadcast(time, comm);
  broadcast(step, comm);
  broadcast(metadata, comm);

  const std::string partial = path + ".partial";
  try {
    Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, partial, "make a file access list");
    H5Pset_fapl_mpio(access, comm, MPI_INFO_NULL);
    Handle file(H5Fcreate(partial.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access), H5Fclose, partial,
                "create the file for writing (does its directory exist?)");

    write_attribute(file, partial, "format", std::string(kFormat));
    write_attribute(file, partial, "version", kVersion);
    write_attribute(file, partial, "time", time);
    write_attribute(file, partial, "step", step);
    write_attribute(file, partial, "dim", static_cast<long long>(mesh.dim));
    write_attribute(file, partial, "ranks", static_cast<long long>(mesh.size()));
    const std::vector<char> text =
        mesh.rank() == 0 ? std::vector<char>(metadata.begin(), metadata.end()) : std::vector<char>();
    write_rows(file, partial, "/metadata", static_cast<GlobalIndex>(metadata.size()), 1, 0, text);
    write_checksum(file, partial, "metadata_checksum", integrity::text_hash(metadata));

    write_mesh(file, partial, mesh);
    const int nc = mesh.num_cells();
    const GlobalIndex cell_offset = block_offset(comm, nc), num_cells = global_sum(comm, nc);
    for (const auto& v : vectors) {
      const FunctionSpace& V = *v.space;
      const int no = V.num_owned_nodes(), nc_v = V.components();
      std::vector<GlobalIndex> ids(no);
      for (int n = 0; n < no; ++n) ids[n] = V.node_original_id(n);
      const auto data = v.values->getData(0);
      const std::vector<double> values(data.begin(), data.begin() + static_cast<std::ptrdiff_t>(no) * nc_v);
      const GlobalIndex offset = block_offset(comm, no);
      const std::string group = "/vectors/" + v.name;
      write_rows(file, partial, group + "/original_id", V.num_global_nodes(), 1, offset, ids);
      write_rows(file, partial, group + "/values", V.num_global_nodes(), nc_v, offset, values);
      Handle object(H5Oopen(file, group.c_str(), H5P_DEFAULT), H5Oclose, partial, "open " + group);
      write_attribute(object, partial, "degree", static_cast<long long>(V.degree()));
      write_attribute(object, partial, "components", static_cast<long long>(nc_v));
      write_checksum(object, partial, "checksum",
                     integrity::summed(integrity::rows_checksum(ids.data(), values.data(), no, nc_v), comm));
    }
    for (const auto& a : cell_arrays) {
      const std::string group = "/cells/" + a.name;
      write_rows(file, partial, group + "/values", num_cells, a.components, cell_offset, *a.values);
      Handle object(H5Oopen(file, group.c_str(), H5P_DEFAULT), H5Oclose, partial, "open " + group);
      write_attribute(object, partial, "components", static_cast<long long>(a.components));
      const std::uint64_t sum = integrity::rows_checksum(mesh.cell_original_id.data(), a.values->data(),
                                                         static_cast<std::size_t>(nc), a.components);
      write_checksum(object, partial, "checksum", integrity::summed(sum, comm));
    }
    // Closed (collectively) before it takes the final name; its metadata is written here.
    throw_on_every_rank(comm, file.close() ? "" : partial + ": HDF5 could not close the file (its last writes failed)");
  } catch (const std::runtime_error& e) {  // a full disk: the previous checkpoint stays, no .partial fills it more
    if (mesh.rank() == 0) std::remove(partial.c_str());
    throw std::runtime_error(fmt::format("write_checkpoint: {} (the checkpoint {} is not replaced)", e.what(), path));
  }

  // Only a complete file takes the name: a process killed before this leaves the previous
  // checkpoint, and at most a stale .partial the next write truncates.
  std::string error;
  if (mesh.rank() == 0) error = integrity::sync_and_rename(partial, path);
  throw_on_every_rank(comm, error.empty() ? "" : "write_checkpoint: " + error);
}

// --- reading -----------------------------------------------------------------------------------

namespace {

/// The reason `path` cannot be read ("" when it can), decided on rank 0 for all.
std::string missing_file(const std::string& path, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank == 0 ? integrity::file_problem(path) : "";
}

/// The file's format check, time, step and metadata.
CheckpointState read_state(hid_t file, const std::string& path) {
  const std::string format = read_attribute<std::string>(file, path, "the file", "format");
  if (format != kFormat) throw std::runtime_error(path + ": format '" + format + "', expected '" + kFormat + "'");
  const long long version = read_attribute<long long>(file, path, "the file", "version");
  if (version != kVersion)
    throw std::runtime_error(path + ": checkpoint version " + std::to_string(version) + ", this build reads " +
                             std::to_string(kVersion));
  CheckpointState state;
  state.time = read_attribute<double>(file, path, "the file", "time");
  state.step = read_attribute<long long>(file, path, "the file", "step");
  GlobalIndex rows = 0;
  int columns = 0;
  const auto text = read_all<char>(file, path, "/metadata", rows, columns);
  try {
    state.metadata = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": /metadata is not JSON: " + e.what());
  }
  verify_checksum(file, path, "the metadata", "metadata_checksum",
                  integrity::text_hash(std::string(text.begin(), text.end())));
  return state;
}

}  // namespace

CheckpointState read_checkpoint_state(const std::string& path, MPI_Comm comm) {
  throw_on_every_rank(comm, missing_file(path, comm));
  Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, path, "make a file access list");
  H5Pset_fapl_mpio(access, comm, MPI_INFO_NULL);
  Handle file(integrity::open_quietly(path, access), H5Fclose, path, integrity::opening(path));
  return read_state(file, path);
}

namespace {

/// The mesh coordinates, by vertex original id (ghosts too: they are someone's owned
/// vertex); returns the file's cell original ids, by row. Collective.
std::vector<GlobalIndex> read_coordinates(hid_t file, const std::string& path, Mesh& mesh) {
  GlobalIndex rows = 0;
  int columns = 0;
  const auto vertex_ids = read_all<GlobalIndex>(file, path, "/mesh/vertex_original_id", rows, columns);
  if (rows != mesh.num_global_vertices)
    throw std::runtime_error(path + ": written for a mesh of " + std::to_string(rows) + " vertices, this one has " +
                             std::to_string(mesh.num_global_vertices));
  const auto x = read_all<double>(file, path, "/mesh/x", rows, columns);
  if (rows != mesh.num_global_vertices || columns != mesh.dim)
    throw std::runtime_error(path + ": /mesh/x is " + std::to_string(rows) + " x " + std::to_string(columns) +
                             ", expected " + std::to_string(mesh.num_global_vertices) + " x " +
                             std::to_string(mesh.dim));
  auto cell_ids = read_all<GlobalIndex>(file, path, "/mesh/cell_original_id", rows, columns);
  if (rows != mesh.num_global_cells)
    throw std::runtime_error(path + ": written for a mesh of " + std::to_string(rows) + " cells, this one has " +
                             std::to_string(mesh.num_global_cells));
  {
    Handle group(H5Oopen(file, "/mesh", H5P_DEFAULT), H5Oclose, path, "open /mesh");
    verify_checksum(group, path, "/mesh", "checksum",
                    integrity::rows_checksum(vertex_ids.data(), x.data(), vertex_ids.size(), mesh.dim) +
                        integrity::rows_checksum(cell_ids.data(), nullptr, cell_ids.size(), 0));
  }
  const auto row = index_of(vertex_ids);
  const int d = mesh.dim;
  std::vector<double> moved(mesh.x.size());
  std::string error;
  for (int v = 0; v < mesh.num_vertices() && error.empty(); ++v) {
    const auto it = row.find(mesh.vertex_original_id[v]);
    if (it == row.end())
      error = path + ": has no vertex with original id " + std::to_string(mesh.vertex_original_id[v]) +
              " (written for another mesh?)";
    else std::memcpy(&moved[static_cast<std::size_t>(v) * d], &x[it->second * d], sizeof(double) * d);
  }
  throw_on_every_rank(mesh.comm, error);
  mesh.x = std::move(moved);
  return cell_ids;
}

/// "a, b" of the groups under `parent`, or "none".
std::string listing(hid_t file, const std::string& parent) {
  std::string known;
  for (const auto& n : children(file, parent)) known += (known.empty() ? "" : ", ") + n;
  return known.empty() ? "none" : known;
}

/// One vector's values at this rank's nodes, by node original id. Collective.
void read_vector(hid_t file, const std::string& path, const CheckpointVector& v, MPI_Comm comm) {
  const FunctionSpace& V = *v.space;
  const std::string group = "/vectors/" + v.name;
  if (!exists(file, group)) {
    if (v.optional) return;
    throw std::runtime_error(path + ": has no vector '" + v.name + "' (it has: " + listing(file, "/vectors") + ")");
  }
  Handle object(H5Oopen(file, group.c_str(), H5P_DEFAULT), H5Oclose, path, "open " + group);
  const long long degree = read_attribute<long long>(object, path, group, "degree");
  const long long components = read_attribute<long long>(object, path, group, "components");
  if (degree != V.degree() || components != V.components())
    throw std::runtime_error(path + ": vector '" + v.name + "' was written from a P" + std::to_string(degree) +
                             " space of " + std::to_string(components) + " components, the target is P" +
                             std::to_string(V.degree()) + " with " + std::to_string(V.components()));
  GlobalIndex rows = 0;
  int columns = 0;
  const auto ids = read_all<GlobalIndex>(file, path, group + "/original_id", rows, columns);
  const auto values = read_all<double>(file, path, group + "/values", rows, columns);
  if (rows != V.num_global_nodes() || columns != V.components() || ids.size() != static_cast<std::size_t>(rows))
    throw std::runtime_error(path + ": vector '" + v.name + "' has " + std::to_string(rows) + " x " +
                             std::to_string(columns) + " values, the target space " +
                             std::to_string(V.num_global_nodes()) + " x " + std::to_string(V.components()));

  verify_checksum(object, path, group, "checksum",
                  integrity::rows_checksum(ids.data(), values.data(), ids.size(), V.components()));
  const auto row = index_of(ids);
  const int nn = nodes_covered(V, *v.values), nc_v = V.components();
  auto target = v.values->getDataNonConst(0);
  std::string error;
  for (int n = 0; n < nn && error.empty(); ++n) {
    const auto it = row.find(V.node_original_id(n));
    if (it == row.end())
      error = path + ": vector '" + v.name + "' has no node with original id " + std::to_string(V.node_original_id(n)) +
              " (written for another mesh?)";
    else std::memcpy(&target[static_cast<std::size_t>(n) * nc_v], &values[it->second * nc_v], sizeof(double) * nc_v);
  }
  throw_on_every_rank(comm, error);
}

/// One cell array's values at this rank's cells, by cell original id (`cell_row`: the file's
/// row of each). Collective.
void read_cell_array(hid_t file, const std::string& path, const CheckpointCellArray& a, const Mesh& mesh,
                     const std::vector<GlobalIndex>& cell_ids,
                     const std::unordered_map<GlobalIndex, std::size_t>& cell_row) {
  const std::string group = "/cells/" + a.name;
  if (!exists(file, group))
    throw std::runtime_error(path + ": has no cell array '" + a.name + "' (it has: " + listing(file, "/cells") + ")");
  GlobalIndex rows = 0;
  int columns = 0;
  const auto values = read_all<double>(file, path, group + "/values", rows, columns);
  if (columns != a.components)
    throw std::runtime_error(path + ": cell array '" + a.name + "' has " + std::to_string(columns) +
                             " components, expected " + std::to_string(a.components));
  if (static_cast<std::size_t>(rows) != cell_ids.size())
    throw std::runtime_error(path + ": cell array '" + a.name + "' has " + std::to_string(rows) + " rows, the mesh " +
                             std::to_string(cell_ids.size()) + " cells");
  {
    Handle object(H5Oopen(file, group.c_str(), H5P_DEFAULT), H5Oclose, path, "open " + group);
    verify_checksum(object, path, group, "checksum",
                    integrity::rows_checksum(cell_ids.data(), values.data(), cell_ids.size(), a.components));
  }
  const int nc = mesh.num_cells(), k = a.components;
  a.values->assign(static_cast<std::size_t>(nc) * k, 0.0);
  std::string error;
  for (int c = 0; c < nc && error.empty(); ++c) {
    const auto it = cell_row.find(mesh.cell_original_id[c]);
    if (it == cell_row.end())
      error = path + ": has no cell with original id " + std::to_string(mesh.cell_original_id[c]) +
              " (written for another mesh?)";
    else std::memcpy(&(*a.values)[static_cast<std::size_t>(c) * k], &values[it->second * k], sizeof(double) * k);
  }
  throw_on_every_rank(mesh.comm, error);
}

}  // namespace

CheckpointState read_checkpoint(const std::string& path, Mesh& mesh, const std::vector<CheckpointVector>& vectors,
                                const std::vector<CheckpointCellArray>& cell_arrays) {
  const MPI_Comm comm = mesh.comm;
  throw_on_every_rank(comm, missing_file(path, comm));
  throw_on_every_rank(comm, check_request(path, mesh, vectors, cell_arrays, false));

  Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, path, "make a file access list");
  H5Pset_fapl_mpio(access, comm, MPI_INFO_NULL);
  Handle file(integrity::open_quietly(path, access), H5Fclose, path, integrity::opening(path));
  CheckpointState state = read_state(file, path);
  const long long dim = read_attribute<long long>(file, path, "the file", "dim");
  if (dim != mesh.dim)
    throw std::runtime_error(path + ": written for a " + std::to_string(dim) + "D mesh, this mesh is " +
                             std::to_string(mesh.dim) + "D");
  const auto cell_ids = read_coordinates(file, path, mesh);
  const auto cell_row = index_of(cell_ids);
  for (const auto& v : vectors) read_vector(file, path, v, comm);
  for (const auto& a : cell_arrays) read_cell_array(file, path, a, mesh, cell_ids, cell_row);
  return state;
}

}  // namespace fsilab
