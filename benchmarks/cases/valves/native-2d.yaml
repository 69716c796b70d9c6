name: native-2d
description: >-
  A native aortic valve in 2D: a section through two opposite leaflets of the aortic root of
  the valve paper (seeds/000, Table 1: R_A 20 mm, R_S 22 mm, h_l 20 mm, t_l 1 mm) with the
  sinus of Valsalva behind each leaflet. Blood (mu 0.0027 Pa s, rho 1060) enters as plug flow
  with one heart cycle's waveform; the leaflets are incompressible neo-Hookean. The valve opens
  in systole, closes with the end-systolic backflow, the leaflets' contact switches the cells
  under the closing segment to solid (paper §3.6), and they are released at the next systole.
  Two material sets: soft tissue (mu_s 1 MPa, rho_s 1060, the default: the leaflets bend as
  tissue does, rho_s/rho_f = 1, where partitioned coupling meets its added mass) and the
  paper's (--set solid.mu=3.3e9 --set solid.rho=1000, which the paper states is not realistic;
  a 1 mm leaflet that stiff hardly bends in 2D).
problem: fsi
strategy: unified

geometry:
  file: ../../geometry/native_valve_2d.geo
  dim: 2
  level: 0
  parameters: {h: 0.0015, h_valve: 0.0008, h_leaflet: 0.0003}

time:
  dt: 0.0005
  end: 1.124

fluid:
  rho: 1060.0
  mu: 0.0027
  inflow:
    boundaries: [inlet]
    profile: plug
    mean_velocity: 1.0
    waveform: cosine-ramp
    period: 0.1
  no_slip: [wall]
  outflow: [outlet]
  body: [leaflet_1, leaflet_2]

solid:
  law: incompressible-neo-hookean
  rho: 1060.0
  mu: 1.0e6
  nu: 0.49
  clamped: [annulus]
  scheme: generalized-alpha
  rho_infinity: 0.5

coupling:
  interface: [leaflet_1, leaflet_2]
  fixed: [inlet, outlet, wall, annulus]

valve:
  leaflets: [leaflet_1, leaflet_2]
  closing: [closing]
  contact_threshold: 5.0e-4   # m: about two leaflet cells
  cycle: 1.124                # s: released at the next systole
  under: [-1.0, 0.0]          # the cells upstream of the closing segment close
  start_stress: 1.5e4         # Pa: bends the open leaflets about 5 mm inwards at rest (paper §4.1.3)
  start_duration: 0.05        # s

unified:
  solid_incompressible: true
  solid_stress: deformation-gradient
  quality_threshold: 0.75
  max_cut_backs: 5

solver:
  type: direct

output:
  fields: true
  interval: 20
