#pragma once
/// Internal to the linear-solver facade (core/linear_solver*.cpp): the validated form of its
/// parameter list, from which every package's own parameters are derived. The keys and their
/// meaning are documented in core/linear_solver.hpp.

#include <string>
#include <vector>

#include <Teuchos_ParameterList.hpp>

namespace fsilab::linear_solver {

enum class Preconditioner { none, ilu, relaxation, schwarz, muelu, teko };

/// The validated settings; everything a package sees is derived from these.
struct Options {
  bool direct = false;
  std::string direct_package;
  std::string method;  // the facade's spelling: GMRES, BiCGStab, CG
  double tolerance = 1e-8;
  int max_iterations = 1000;
  int restart = 50;
  Preconditioner preconditioner = Preconditioner::ilu;
  std::string preconditioner_name;
  bool right_preconditioning = true;
  int fill_level = 0;
  int overlap = 0;
  std::string relaxation_type;  // Ifpack2's spelling
  int sweeps = 1;
  double damping = 1.0;
  Teuchos::ParameterList belos, ifpack2, amesos2, muelu, teko;
  std::string teko_inverse = "SIMPLEC";
  std::vector<int> block_sizes;      // the interleaved unknowns per node, for Teko
  bool teko_without_blocks = false;  // Teko asked for on a system of one kind of unknown
};

/// Every key the facade's parameter list accepts, in the order error messages list them.
const std::vector<std::string>& known_keys();

/// Throws std::runtime_error("linear solver: " + what).
[[noreturn]] void fail(const std::string& what);

/// Checks every key and value of `p` (see core/linear_solver.hpp); throws through fail()
/// naming the key and what is allowed.
Options read_options(const Teuchos::ParameterList& p);

/// e.g. "krylov GMRES(50) + ILU(1)".
std::string describe(const Options& o);

}  // namespace fsilab::linear_solver
