#pragma once
/// Restart of the partitioned FSI solver (coupling/partitioned_fsi.hpp): everything that one
/// step t^{n-1} -> t^n reads, in one core/checkpoint.hpp file, so that N steps = N/2 steps +
/// restart + N/2 steps to round-off, on the same or on another number of ranks.
///
/// The file (core/checkpoint.hpp layout; the fluid mesh is its mesh):
///   /mesh/x              the fluid mesh as it stands at t^n (x^n, which the next step moves from)
///   vector "fluid"       U^n, P^n
///   "solid_u", "solid_v", "solid_a"   the solid's generalized-α state at t^n
///   "predictor_<i>"      the predictor's converged interface states, i = 0 the newest
///   "scheme_<j>"         the scheme's carried vectors (fixed_point::CarriedState::vectors: IQN-ILS's columns)
///   metadata             "kind" (fsi-partitioned), "case" (what must match on restart),
///                        "scheme" (fixed_point::CarriedState::values), the vector counts, and "run": what
///                        the time loop adds (its counters and series, for the summary).
/// An interface vector is rank-local (InterfaceMap: an entry lives on the rank owning its solid
/// vertex), so it is stored as a field of the solid's space, nonzero at the interface vertices
/// only: the checkpoint stores it by node number like any field, and on restart each entry
/// comes back on the rank that now owns its vertex, whatever the number of ranks.
///
/// Not stored, because the next step recomputes it before reading it: the mesh velocity and
/// the interface velocity (from x^n and the first iterate's mesh motion), the fluid residual
/// and forces (from the fluid step), the interface traction (set before every solid step), the
/// scheme's in-step iterates (begin_step forgets them).
///
/// A checkpoint of another case is refused before any state is touched, naming the file and
/// each setting that differs: strategy, dt, the fluid, solid and interface sizes, the solid's
/// degree, the predictor order, the scheme's settings.

#include "core/checkpoint.hpp"
#include "fixed_point/acceleration.hpp"
#include "coupling/interface_map.hpp"
#include "coupling/predictor.hpp"
#include "fluid/navier_stokes.hpp"
#include "solid/coupling_interface.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace fsilab::coupling {

/// The partitioned solver's state, by reference to the objects of its time loop.
class PartitionedCheckpoint {
 public:
  PartitionedCheckpoint(Mesh& fluid_mesh, fluid::NavierStokes& fluid, solid::CouplingInterface& solid,
                        const InterfaceMap& interface, InterfacePredictor& predictor, fixed_point::Acceleration& scheme,
                        double dt);

  /// Writes the state after step `step` (time `time`) to `path`, with `run` (the time loop's
  /// counters) in the metadata. Collective.
  void write(const std::string& path, long step, double time, const nlohmann::json& run) const;

  /// Puts the state of `path` back into the solvers, predictor and scheme; the returned
  /// metadata holds "run" as written. Throws std::runtime_error "coupling.restart: <path> ..."
  /// for a missing file, a checkpoint of another kind or case, or another mesh. Collective.
  ///
  /// With `new_dt_allowed`, a checkpoint written with another dt resumes too (a time-step study
  /// from a settled state): the fluid's and the solid's states are the same at any step, but
  /// the predictor keeps only its newest state (the older ones are spaced by the old step) and
  /// the scheme starts afresh (what it carried, IQN-ILS's columns or Aitken's omega, was learnt
  /// on the old step's fixed-point map). `*new_dt`, when given, says whether that happened (the
  /// checkpoint's dt is in the returned metadata, "case"/"dt").
  CheckpointState read(const std::string& path, bool new_dt_allowed = false, bool* new_dt = nullptr);

 private:
  /// The settings a checkpoint must share with this case to resume it.
  nlohmann::json identity() const;

  Mesh* fluid_mesh_;
  fluid::NavierStokes* fluid_;
  solid::CouplingInterface* solid_;
  const InterfaceMap* interface_;
  InterfacePredictor* predictor_;
  fixed_point::Acceleration* scheme_;
  double dt_;
};

}  // namespace fsilab::coupling
