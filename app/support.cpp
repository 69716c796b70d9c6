#include "app/commands.hpp"

#include <mpi.h>

#include <cstdlib>
#include <iostream>

namespace fsilab::app {

std::filesystem::path cases_directory() {
  // The environment variable lets an installed binary, or a test, point elsewhere.
  if (const char* dir = std::getenv("FSILAB_CASES_DIR"); dir != nullptr && *dir != '\0') return dir;
  return FSILAB_CASES_DIR;
}

std::string display_path(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::path relative = std::filesystem::relative(path, ec);
  if (ec || relative.empty() || *relative.begin() == "..") return path.string();
  return relative.string();
}

void report_error(const std::string& message) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) std::cerr << "fsilab: error: " << message << std::endl;
}

}  // namespace fsilab::app
