#include "core/hdf5_file.hpp"

namespace fsilab::hdf5 {

template <class T>
void write_rows(hid_t file, const std::string& path, const std::string& name, GlobalIndex global_rows, int columns,
                GlobalIndex offset, const std::vector<T>& local) {
  const int rank = columns == 1 ? 1 : 2;
  const hsize_t local_rows = local.size() / static_cast<std::size_t>(columns);
  const hsize_t global_dims[2] = {static_cast<hsize_t>(global_rows), static_cast<hsize_t>(columns)};
  const hsize_t local_dims[2] = {local_rows, static_cast<hsize_t>(columns)};
  const hsize_t start[2] = {static_cast<hsize_t>(offset), 0};
  const std::string what = "write dataset " + name;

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
