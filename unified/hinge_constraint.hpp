#pragma once
/// The bileaflet mechanical valve in the unified continuum (issue 19 D, model (a), the paper's
/// §4.2): each plate is a very stiff elastic solid whose rotation axis is held at its hinge, the
/// same stops and rules as the rigid model (solid/hinged_leaflet.hpp), read from the case's
/// `hinges` section.
///
///  * The axis: in 2D zero velocity at the plate's vertex on its hinge point (the geometry
///    embeds the point in the plate; a vertex farther than 1e-6 of the plate's size is
///    refused); in 3D at every vertex of the plate on its hinge axis (hinges.points and
///    hinges.axes, solid/hinge_axis.hpp: the geometry embeds the hinge chord in the disc, whose
///    vertices are held — the paper fixes the chord's two end points; a line of them holds the
///    same axis without point constraints on a stiff solid). A plate with fewer than two apart
///    is refused.
///  * The angle: the least-squares rotation of the plate's vertices about the hinge (axis) from
///    the drawn mesh, theta = mesh_angle + sense phi with phi = atan2(sum a . (r0 x r), sum r0 . r),
///    r0 and r the levers across the axis (in 2D a = z); the angular velocity the least-squares
///    rate sum a . (r x u) / sum |r|^2 of the end-of-step velocity; the moment the fluid's nodal
///    forces (minus the fluid cells' residual) about the axis. All three in the opening sense, as
///    the rigid model reports them.
///  * The start: the plates turned rigidly from mesh_angle to initial_angle before the first
///    step (UnifiedContinuum::place_solid), the mesh motion's reference staying the drawn mesh,
///    as the partitioned model moves its fluid mesh (the smoother turns the mesh by at most
///    half the range either way).
///  * The stops: a plate found past a stop after a step is locked there — turned back onto the
///    stop, its velocity set to zero and held at every vertex (the fully inelastic impact);
///    the lock's time is the crossing interpolated within the step. Released from open when
///    the fluid moment turns towards closing, from closed at the next cycle start where the
///    moment pulls it open, or later once it does (with no cycle period: when it does) — the
///    rigid model's rules (solid/hinged_leaflet.cpp), seen at the ends of steps: a release takes
///    effect from the next step, the moment being that of the held plate. The rigid model looks
///    at the moment of the cycle start's own step; so that the unified one starts as early, the
///    first step from the cycle start is a trial: the plate is free, and if it ends below the
///    stop (pressed shut) it is put back there as if it had stayed, else it was released at the
///    start.
/// Reported per step, the rigid model's column names: <leaflet>_angle [deg], _rate [deg/s],
/// _lock (-1 closed, 0 free, +1 open), _moment [N m / m].

#include "core/time_loop.hpp"
#include "solid/hinge_axis.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace fsilab::unified {

class UnifiedContinuum;

class HingeConstraint {
 public:
  /// `hinges`: the case's section; `t0`: the start time. Places the plates at initial_angle
  /// and holds the axes (collective). Throws std::runtime_error naming the key on bad input.
  HingeConstraint(UnifiedContinuum& uc, const nlohmann::json& hinges, double t0 = 0.0);

  /// After the step that ended at t (of size dt): measures, locks and releases, sets the held
  /// vertices of the next step, adds the step's quantities (collective).
  void after_step(double t, double dt, StepQuantities& quantities);

  int size() const { return static_cast<int>(leaflets_.size()); }
  double angle(int k) const { return leaflets_[k].angle; }  ///< [deg]
  double rate(int k) const { return leaflets_[k].rate; }    ///< [deg/s]
  int lock(int k) const { return leaflets_[k].stop; }       ///< -1 closed, 0 free, +1 open
  /// The local vertices of plate k and its hinge vertex (2D; -1 where this rank has none, and
  /// in 3D), the owned vertices held as its axis (3D).
  const std::vector<int>& vertices(int k) const { return leaflets_[k].vertices; }
  int hinge_vertex(int k) const { return leaflets_[k].hinge_vertex; }
  const std::vector<int>& axis_vertices(int k) const { return leaflets_[k].axis_vertices; }
  const std::array<double, 3>& hinge(int k) const { return leaflets_[k].hinge; }
  const solid::HingeAxis& axis(int k) const { return leaflets_[k].axis; }

  /// Lock and release events per leaflet, as the rigid model's summary writes them.
  nlohmann::json events() const;
  /// The state a checkpoint carries (stops, release gates, angles, events), and back.
  nlohmann::json state() const;
  void restore(const nlohmann::json& state);

 private:
  struct Leaflet {
    std::string name;
    std::array<double, 3> hinge{0.0, 0.0, 0.0};
    solid::HingeAxis axis;
    std::vector<int> axis_vertices;  ///< owned, 3D
    int sense = 1;
    std::vector<int> vertices;  ///< local
    std::vector<double> drawn;  ///< their positions in the drawn mesh
    int hinge_vertex = -1;
    int stop = 0;  ///< -1 closed, 0 free, +1 open
    double release_gate = 0.0;
    double trial = std::numeric_limits<double>::quiet_NaN();  ///< a trial release's start time
    bool gate_tried = false;                                  ///< the trial for the present release gate has been made
    double angle = 0.0, rate = 0.0, moment = 0.0;
    nlohmann::json events = nlohmann::json::array();
  };

  double measure_angle(const Leaflet& l) const;
  double measure_rate(const Leaflet& l) const;
  double measure_moment(const Leaflet& l) const;
  /// Turns plate l rigidly about its hinge by `degrees` in its opening sense.
  void turn(Leaflet& l, double degrees);
  /// Back onto the stop (-1 closed, +1 open), at rest.
  void snap(Leaflet& l, int stop);
  void lock_at(Leaflet& l, int stop, double t);
  void begin_trial(Leaflet& l, double t);
  /// Turned from the drawn angle to angle0; locked there at a stop.
  void start(Leaflet& l, double angle0, double t0);
  /// 3D: the plate's vertices on its axis (refused unless two apart).
  void find_axis_vertices(Leaflet& l);
  void hold();

  UnifiedContinuum* uc_;
  std::vector<Leaflet> leaflets_;
  double mesh_angle_, closed_angle_, open_angle_, cycle_period_;
};

}  // namespace fsilab::unified
