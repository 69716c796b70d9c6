name: native-3d
description: >-
  The native aortic root in 3D (the valve paper, seeds/000, §4.1.1, Table 1: R_A 20 mm, R_S
  22 mm, h_l 20 mm, h_c 6 mm, t_l 1 mm): three leaflets on the paper's truncated cone, cut by
  the plane P_c and clamped along that cut, in an axisymmetric sinus of Valsalva, with the
  outflow tract below and the ascending aorta above (benchmarks/geometry/native_valve_3d.geo
  states what is assumed). The physics is the 2D section's (native-2d) but for a softer
  tissue: blood entering as plug flow with one heart cycle's waveform along the inlet's normal
  (+z), incompressible neo-Hookean leaflets of mu_s 20 kPa whose cells keep their volume (at
  100 kPa they then stay within 2.9 mm of the open position and do not close; the paper's
  --set solid.mu=3.3e9 --set solid.rho=1000),
  a closing surface across the orifice at the leaflets' free edges whose upstream cells switch
  to solid at contact (paper §3.6), released at the next systole. The default mesh has about
  33k vertices (the paper's coarsest: 37,631); geometry.parameters h 0.006, h_valve 0.0025,
  h_leaflet 0.0012 give about 10k for quick runs.
problem: fsi
strategy: unified

geometry:
  file: ../../geometry/native_valve_3d.geo
  dim: 3
  level: 0
  parameters: {h: 0.004, h_valve: 0.0016, h_leaflet: 0.0008}

time:
  dt: 0.001
  end: 1.2                    # one cycle and the start of the next (the release)

fluid:
  rho: 1060.0
  mu: 0.0027
  inflow:
    boundaries: [inlet]
    profile: plug
    direction: normal         # the root's axis is z (the paper's)
    mean_velocity: 1.0        # m/s: the systolic peak (healthy adults 1.0-1.3 m/s)
    waveform: cardiac
    period: 1.124             # s: one heart cycle (the paper's)
    cardiac:
      peak_time: 0.1          # s
      systole: 0.33           # s
      backflow_amplitude: 0.4 # of the peak: the 2D section's end-systolic reversal
      backflow_duration: 0.08 # s
  no_slip: [wall]
  outflow: [outlet]
  backflow_stabilization: 0.5 # the aorta's vortices re-enter through the outlet (as in 2D)
  body: [leaflet_1, leaflet_2, leaflet_3]

solid:
  law: incompressible-neo-hookean
  rho: 1060.0
  mu: 2.0e4                   # 100 kPa does not close the valve in 3D (benchmarks/RESULTS.md)
  nu: 0.49
  clamped: [annulus]          # the leaflets' attachment, where P_c cuts them
  scheme: generalized-alpha
  rho_infinity: 0.5

coupling:
  interface: [leaflet_1, leaflet_2, leaflet_3]
  fixed: [inlet, outlet, wall, annulus]
  quality_threshold: 0.75
  quality_steps: 8

valve:
  leaflets: [leaflet_1, leaflet_2, leaflet_3]
  closing: [closing]
  # The open leaflets' slit at the commissures is 3.7 mm (beta 110°) and stays above 2.8 mm, and
  # the switch arms only once d_min exceeds twice the threshold (contact.hpp): 1.5 mm, about
  # one cell of the root at h_valve 1.6 mm, arms it from the start (2 mm never would).
  contact_threshold: 1.5e-3
  # The march stops 10 mm from each leaflet: over the whole root it takes tens of rounds on
  # 2 ranks, each waiting on both, and the switch needs d_min only up to 2 thresholds.
  distance_band: 0.01
  closed_state: rigid
  # Closed, the leaflets swing back about their attachment and flatten the fluid cells in the
  # wedge between them and the wall, whose vertices all lie on the leaflet or the fixed wall (no
  # smoother can move them): without this, a cell there inverts 13 ms after the contact on the
  # 6.8k mesh (3 ms on 33k). A cell below a quarter of its volume closes with the valve instead.
  crush_ratio: 0.25
  inflow_stop: 0.002
  cycle: 1.124
  under: [0.0, 0.0, -1.0]     # the cells upstream of the closing disc close
  start_stress: 0.0
  start_duration: 0.05

unified:
  solid_incompressible: true
  solid_stress: deformation-gradient
  # The leaflets are one or two cells thick, so every solid vertex is on the interface and the
  # P1 constraint there is shared with the fluid's cells: without a penalty the leaflets gain
  # 13 % of their volume by 0.04 s and lose 25 % by the contact, where the bases invert. 10 mu_s
  # holds each cell within 3 %, and the motion is the same from 1 to 10 mu_s
  # (benchmarks/RESULTS.md, "The leaflets keep their volume").
  solid_volume_penalty: 2.0e5
  quality_threshold: 0.75
  quality_steps: 8
  max_cut_backs: 5
  # The preconditioner (or factorization) and its Jacobian are kept across iterations and
  # steps while each iteration shrinks the increment fourfold: a chord iteration, refreshed
  # before the kept Jacobian's iterations pile up.
  refactor_contraction: 0.25

solver:
  # auto: GMRES + Teko SIMPLEC-AMG on the default mesh (133k rows), MUMPS on the quick one;
  # smoothed aggregation stops on these blocks (benchmarks/RESULTS.md, "The native aortic root
  # in 3D").
  type: auto
  # Newton's steps need not be solved to 1e-8: the increments' test (1e-6) decides. At 1e-3
  # the steps take the same Newton iterations as at 1e-4 with a third fewer GMRES iterations,
  # and the opening area agrees to 1e-5 (benchmarks/RESULTS.md).
  tolerance: 1.0e-3

output:
  fields: true
  interval: 20
