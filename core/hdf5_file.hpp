#pragma once
/// The parallel-HDF5 plumbing shared by the files fsilab writes (xdmf_writer.cpp,
/// checkpoint.cpp). Internal to core/: it includes <hdf5.h>, so public headers must not
/// include it (they keep hid_t out, see XdmfWriter::file_).
///
/// Both writers follow the same scheme: every rank owns a contiguous block of global rows
/// (Mesh's numbering contract), finds where its block starts with block_offset(), and writes
/// it with write_rows() as one collective hyperslab. HDF5 dataset and file calls are
/// collective, so a rank must not skip them on its own: checks that can fail on one rank
/// only go through throw_on_every_rank() (core/collective.hpp) before the first HDF5 call.
///
/// Every function throws std::runtime_error starting with the file's path.

#include "core/collective.hpp"
#include "core/mesh.hpp"  // GlobalIndex

#include <hdf5.h>
#include <mpi.h>

#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace fsilab::hdf5 {

/// Owns an HDF5 id and closes it on scope exit, so that ids do not leak when an error
/// unwinds (an unclosed file id keeps the file open and its data unflushed). Construction
/// throws "<file>: HDF5 could not <what>" when the id is invalid, which turns every HDF5
/// call's return code into an exception at the place it was made.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle(hid_t id, Closer close, const std::string& file, const std::string& what) : id_(id), close_(close) {
    if (id_ < 0) throw std::runtime_error(file + ": HDF5 could not " + what);
  }
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  /// Closes now and returns whether that succeeded: a file's last writes (its metadata) happen
  /// in its close, which the destructor cannot report.
  bool close() {
    const bool closed = close_(id_) >= 0;
    id_ = -1;
    return closed;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
  Closer close_;
};

/// The element types stored: doubles, global indices, and chars (text such as JSON).
template <class T>
inline constexpr bool is_stored_type =
    std::is_same_v<T, double> || std::is_same_v<T, GlobalIndex> || std::is_same_v<T, char>;

/// HDF5 type of T in memory.
template <class T>
hid_t memory_type() {
  static_assert(is_stored_type<T>, "hdf5: unsupported element type");
  if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
  else if constexpr (std::is_same_v<T, char>) return H5T_NATIVE_CHAR;
  else return H5T_NATIVE_LLONG;
}
/// HDF5 type of T in the file: fixed little-endian types, so that files do not depend on
/// the machine that wrote them.
template <class T>
hid_t file_type() {
  static_assert(is_stored_type<T>, "hdf5: unsupported element type");
  if constexpr (std::is_same_v<T, double>) return H5T_IEEE_F64LE;
  else if constexpr (std::is_same_v<T, char>) return H5T_STD_I8LE;
  else return H5T_STD_I64LE;
}

/// Collective: before `bytes` more are written to `file` (its path `path`), the disk space to
/// the end of its allocation, those bytes and their metadata's room, reserved (posix_fallocate
/// on rank 0); throws on every rank, naming the file and the cause, when the disk lacks it
/// (full). So HDF5 itself never meets a full disk: a write that fails inside HDF5 1.10 leaves
/// a file whose close fails, and whose id the library closes again at exit, which crashes
/// the process (a segmentation fault in MPI_Finalize) after the run's error was reported.
void reserve(hid_t file, const std::string& path, hsize_t bytes);

/// Collective: creates dataset `name` (intermediate groups too) of global_rows x columns
/// (one-dimensional when columns == 1) and writes this rank's `local` rows (row-major) at row
/// `offset`, its room reserved first. Every rank must call it, also one with no rows. `path`
/// is the file's (for the reservation and the messages).
/// T is one of is_stored_type (instantiated in hdf5_file.cpp).
template <class T>
void write_rows(hid_t file, const std::string& path, const std::string& name, GlobalIndex global_rows, int columns,
                GlobalIndex offset, const std::vector<T>& local);

/// First global row of this rank's block when blocks follow rank order (an exclusive scan of
/// the local counts). Collective.
GlobalIndex block_offset(MPI_Comm comm, GlobalIndex local_count);

}  // namespace fsilab::hdf5
