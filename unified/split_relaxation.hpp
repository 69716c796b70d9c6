#pragma once
/// The split iteration's update (split_iteration.hpp), accelerated by a fixed-point scheme.
///
/// Why it needs one. The pressure-first sweep propagates an error as
///   e_p <- J_pp^{-1} J_pu J_uu^{-1} J_up e_p,
/// so it converges only where the PSPG block J_pp outweighs the true Schur complement. In a
/// rigid channel it does; next to a compliant solid it does not, since J_pp is a Neumann
/// problem at the interface while the Schur complement feels the wall give way — the
/// added-mass effect of Dirichlet–Neumann coupling, inside one solver. The sweep's error map
/// has a real, negative dominant eigenvalue -L of modulus above one next to the flag
/// (benchmarks/RESULTS.md, "Coupled (U, P) solve against the split iteration"), so the swept
/// system's eigenvalues 1 - lambda lie in [1, 1 + L]: a relaxed update w += omega dw
/// converges for omega < 2/(1 + L), and a Krylov-like accelerator better still.
///
/// So the sweep is treated as the fixed-point map H(w) = w + dw of the step and handed to the
/// schemes the partitioned solver uses too (fixed_point/acceleration.hpp) — constant relaxation, Aitken's
/// Δ², IQN-ILS — on the whole (U, P) vector instead of the interface. Their vectors are the
/// iterate scaled by the step's start (velocity by its rms U, pressure by max(rms p, rho U²)),
/// so that the least squares and Aitken's inner product do not depend on the units.
/// Nothing carries across steps (each starts afresh), so a restart reproduces a whole run.

#include "core/linalg.hpp"

#include <mpi.h>

#include <memory>
#include <string>

namespace fsilab::fixed_point {
class Acceleration;
}

namespace fsilab::unified {

struct SplitRelaxationSettings {
  std::string scheme = "iqn-ils";  ///< "none", "constant", "aitken" or "iqn-ils"
  double omega = 0.5;              ///< constant omega; Aitken's and IQN-ILS's first; in (0, 1]
};

class SplitRelaxation {
 public:
  SplitRelaxation(const SplitRelaxationSettings& settings, int dim, double rho, MPI_Comm comm);
  ~SplitRelaxation();

  /// A step starts at iterate w0 (Dirichlet values in place): fixes the scales.
  void begin_step(const la::Vector& w0);
  /// w becomes the next iterate from the sweep's increment dw at w (collective).
  void update(la::Vector& w, const la::Vector& dw);

 private:
  int dim_;
  double rho_;
  MPI_Comm comm_;
  double velocity_scale_ = 1.0, pressure_scale_ = 1.0;
  std::unique_ptr<fixed_point::Acceleration> scheme_;  ///< null for "none"
};

}  // namespace fsilab::unified
