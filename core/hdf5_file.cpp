#include "core/hdf5_file.hpp"

#include <fmt/format.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>

namespace fsilab::hdf5 {

namespace {

/// Room for what HDF5 adds to a dataset's values (its object header, attributes, the groups'
/// heaps and trees), with a wide margin: benchmarks/RESULTS.md, "Reliability".
constexpr hsize_t kMetadataRoom = 16 * 1024;

/// The communicator `file` was opened on (MPI-IO); MPI_COMM_SELF for another driver.
MPI_Comm file_comm(hid_t file) {
  MPI_Comm comm = MPI_COMM_NULL;
  MPI_Info info = MPI_INFO_NULL;
  const hid_t access = H5Fget_access_plist(file);
  const bool mpio = access >= 0 && H5Pget_driver(access) == H5FD_MPIO && H5Pget_fapl_mpio(access, &comm, &info) >= 0;
  if (access >= 0) H5Pclose(access);
  if (info != MPI_INFO_NULL) MPI_Info_free(&info);
  if (!mpio) MPI_Comm_dup(MPI_COMM_SELF, &comm);
  return comm;  // a duplicate: the caller frees it
}

}  // namespace

void reserve(hid_t file, const std::string& path, hsize_t bytes) {
  MPI_Comm comm = file_comm(file);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string error;
  if (rank == 0) {
    // From the file's end: the end of the last reservation, or of HDF5's allocation, to which
    // HDF5 cuts the file back at every flush and close. Each reservation so covers one
    // dataset's values and metadata beyond everything allocated before it.
    const int fd = open(path.c_str(), O_WRONLY);
    struct stat file_status {};
    int e = fd < 0 || fstat(fd, &file_status) != 0 ? errno : 0;
    if (e == 0) e = posix_fallocate(fd, 0, file_status.st_size + static_cast<off_t>(bytes + kMetadataRoom));
    if (fd >= 0) close(fd);
    if (e != 0)
      error = fmt::format("{}: cannot store {} more bytes (the disk's room is asked for first): {}", path,
                          bytes + kMetadataRoom, std::strerror(e));
  }
  try {
    throw_on_every_rank(comm, error);
  } catch (...) {
    MPI_Comm_free(&comm);
    throw;
  }
  MPI_Comm_free(&comm);
}

template <class T>
void write_rows(hid_t file, const std::string& path, const std::string& name, GlobalIndex global_rows, int columns,
                GlobalIndex offset, const std::vector<T>& local) {
  const int rank = columns == 1 ? 1 : 2;
  const hsize_t local_rows = local.size() / static_cast<std::size_t>(columns);
  const hsize_t global_dims[2] = {static_cast<hsize_t>(global_rows), static_cast<hsize_t>(columns)};
  const hsize_t local_dims[2] = {local_rows, static_cast<hsize_t>(columns)};
  const hsize_t start[2] = {static_cast<hsize_t>(offset), 0};
  const std::string what = "write dataset " + name;
  reserve(file, path, global_dims[0] * global_dims[1] * sizeof(T));

  Handle link_props(H5Pcreate(H5P_LINK_CREATE), H5Pclose, path, what);
  H5Pset_create_intermediate_group(link_props, 1);
  Handle file_space(H5Screate_simple(rank, global_dims, nullptr), H5Sclose, path, what);
  Handle dataset(H5Dcreate2(file, name.c_str(), file_type<T>(), file_space, link_props, H5P_DEFAULT, H5P_DEFAULT),
                 H5Dclose, path, "create dataset " + name);
  Handle memory_space(H5Screate_simple(rank, local_dims, nullptr), H5Sclose, path, what);
  // A rank without rows still takes part in the collective write, selecting nothing.
  if (local_rows == 0) {
    H5Sselect_none(file_space);
    H5Sselect_none(memory_space);
  } else {
    H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, local_dims, nullptr);
  }
  Handle transfer(H5Pcreate(H5P_DATASET_XFER), H5Pclose, path, what);
  H5Pset_dxpl_mpio(transfer, H5FD_MPIO_COLLECTIVE);
  if (H5Dwrite(dataset, memory_type<T>(), memory_space, file_space, transfer, local.data()) < 0)
    throw std::runtime_error(path + ": HDF5 could not " + what);
}

template void write_rows<double>(hid_t, const std::string&, const std::string&, GlobalIndex, int, GlobalIndex,
                                 const std::vector<double>&);
template void write_rows<GlobalIndex>(hid_t, const std::string&, const std::string&, GlobalIndex, int, GlobalIndex,
                                      const std::vector<GlobalIndex>&);
template void write_rows<char>(hid_t, const std::string&, const std::string&, GlobalIndex, int, GlobalIndex,
                               const std::vector<char>&);

GlobalIndex block_offset(MPI_Comm comm, GlobalIndex local_count) {
  GlobalIndex offset = 0;
  MPI_Exscan(&local_count, &offset, 1, MPI_LONG_LONG, MPI_SUM, comm);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank == 0 ? 0 : offset;  // MPI_Exscan leaves rank 0's result undefined
}

}  // namespace fsilab::hdf5
