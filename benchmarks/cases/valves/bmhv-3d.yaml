name: bmhv-3d
description: >-
  Bileaflet mechanical heart valve in 3D (valve paper §4.2, issue 23): two semicircular discs
  (radius 7.5 mm, thickness 0.8 mm, rho_s 1000) in a straight idealized aorta (radius 12.5 mm,
  1 D upstream and 3 D downstream of the hinge plane), each on a hinge axis along z through
  (0, +-7 mm, 0), 2 mm from the disc's arc, with no housing and no contact between the discs
  (benchmarks/geometry/bmhv_3d.geo says why the disc and the hinge differ from the 2D plate's:
  the 2D values put an open disc through the wall). The section z = 0 follows the 2D case
  (bmhv-2d): the same angle from the valve plane, stops (30 deg closed, 85 deg open), rules
  (locked at a stop, released from open when the fluid moment turns towards closing, from
  closed at the next cycle), the same drawn angle 57.5 deg and start at 30 deg, the same blood
  and the same sine stand-in for systole (plug inflow along +x, peak 1 m/s, period 0.3 s),
  p = 0 at the outlet. Model (b), the default: the rigid one-degree-of-freedom discs (ARKODE)
  as the Neumann side of the partitioned Dirichlet-Neumann coupling (IQN-ILS), the moment about
  each axis from the fluid's nodal forces, the fluid mesh moved with each disc's exact rotation
  and the linear smoother beyond. Model (a), --strategy unified: the paper's very stiff
  incompressible elastic discs (solid.mu 6.5e11 Pa) in the unified continuum on the same mesh,
  every disc vertex on its hinge chord held (the paper fixes the chord's two ends), turned to
  initial_angle before the first step, with the same stops and rules. Reported per step: each
  disc's angle [deg], rate [deg/s], lock (-1 closed, 0 free, +1 open) and moment [N m], the
  inlet flow rate (outward positive), dp (partitioned: the mean pressure on y at z = 0, 0.5 D
  upstream minus 2 D downstream), the minimum mesh quality.
problem: fsi
strategy: iqn-ils

geometry:
  file: ../../geometry/bmhv_3d.geo
  dim: 3
  level: 0
  parameters:
    half_width: 0.0125        # m: the aorta's radius R (D = 25 mm), as in 2D
    upstream: 0.025           # m: 1 D (2D: 2 D)
    downstream: 0.075         # m: 3 D (2D: 6 D)
    hinge_x: 0.0
    hinge_y: 0.007            # m: leaflet_1's axis; leaflet_2's at -hinge_y (2D: 9.5 mm)
    leaflet_radius: 0.0075    # m: the disc's radius, its length at z = 0 (2D plate: 10 mm)
    leaflet_thickness: 0.0008 # as in 2D
    hinge_offset: 0.002       # m: from the arc to the axis at z = 0, as in 2D
    angle: 57.5               # deg: drawn half-way between the stops (= hinges.mesh_angle)
    h: 0.003                  # m: the cell size away from the discs
    h_leaflet: 0.0008         # m: on the discs (one cell across the thickness)
    h_distance: 0.006         # m: over which the size grows from h_leaflet to h

time:
  dt: 1.0e-3                  # at 2 ms the models' angles part by 3.7° in the opening, at 1 ms by 1.9°
  end: 0.3                    # systole of the sine stand-in

fluid:
  rho: 1060.0
  mu: 0.0027
  inflow:
    boundaries: [inlet]
    profile: plug
    waveform: sine            # u = mean_velocity sin(pi t / period), as bmhv-2d
    period: 0.3               # s: systole
    mean_velocity: 1.0        # m/s: the systolic peak
  no_slip: [wall]             # the discs' velocity comes from the coupling
  outflow: [outlet]           # do-nothing: p = 0
  flow_rate: [inlet]

solid:                        # the discs (for model (a), the stiff elastic leaflet of the paper)
  law: incompressible-neo-hookean
  rho: 1000.0
  mu: 6.5e11                  # Pa: the paper's 6.5e5 MPa
  nu: 0.4999
  clamped: []                 # the discs are held on their hinge axes (model (a)), not clamped

hinges:
  leaflets: [leaflet_1, leaflet_2]
  points: [0.0, 0.007, 0.0, 0.0, -0.007, 0.0]
  axes: [0.0, 0.0, 1.0, 0.0, 0.0, 1.0]
  opening_sense: [1, -1]      # leaflet_1 opens counterclockwise about +z, leaflet_2 clockwise
  mesh_angle: 57.5
  initial_angle: 30.0         # the cycle starts closed; the mesh is moved there first
  closed_angle: 30.0
  open_angle: 85.0
  cycle_period: 1.124
  max_step: 1.0e-4
  reset_coupling_at_stops: true  # a lock or release restarts the predictor and the scheme (hinged_stepper.hpp)
  pressure_lines: [-0.0125, 0.05]
  pressure_points: 5

coupling:
  fluid_regions: [fluid]
  solid_regions: [solid]
  fixed: [inlet, outlet, wall]
  predictor_order: 1
  convergence: {relative_tolerance: 1.0e-6, absolute_tolerance: 1.0e-12, max_iterations: 100}
  constant: {omega: 0.05}
  aitken: {initial_omega: 0.05, omega_max: 10}
  iqn-ils: {initial_relaxation: 0.05, reused_steps: 2}

unified:                      # model (a), --strategy unified: the paper's stiff elastic discs
  solid_incompressible: true

solver:
  type: auto                  # 3D below 100k rows: MUMPS

output:
  fields: false
