name: cfd3
description: >-
  Turek & Hron (2006) CFD3: periodic vortex shedding (Re = 200, Ubar = 2 m/s) behind the
  cylinder with the flag held rigid. The inflow is ramped up by (1 - cos(pi t/2))/2 over
  the first 2 s, then the run continues until the shedding is periodic; drag and lift are
  reported as mean, amplitude and frequency over the last full period, against the featflow
  reference (drag 439.45 +- 5.6183, lift -11.893 +- 437.81, 4.3956 Hz). The wake sheds only
  with a light stabilization: at kappa1 = kappa2 = 1 the streamline diffusion and the grad-div
  term hold it steady, and lowering either alone does not free it (benchmarks/RESULTS.md,
  "CFD3 sheds once both stabilizations are light").
problem: fluid

geometry:
  file: ../../geometry/turek_hron.geo
  dim: 2
  level: 0
  regions: [fluid]
  parameters: {h: 0.02, h_body: 0.002}   # graded: 12,329 cells, fine at the cylinder and flag

time:
  dt: 0.005                   # s: about 45 steps per shedding period
  end: 12.0                   # s: periodic from about 8 s

fluid:
  rho: 1000.0                 # kg/m^3
  mu: 1.0                     # Pa s (nu = 1e-3 m^2/s)
  inflow:
    boundaries: [inlet]
    profile: parabolic
    mean_velocity: 2.0        # m/s
    waveform: cosine-ramp
    period: 2.0               # s
  nonlinear: {method: newton, tolerance: 1.0e-6, max_iterations: 15}
  stabilization: {kappa1: 0.05, kappa2: 0.05}
  no_slip: [walls, cylinder, interface]
  outflow: [outlet]
  body: [cylinder, interface]
  reference: {drag: [439.45, 5.6183, 4.3956], lift: [-11.893, 437.81, 4.3956]}
  reference_source: "Turek & Hron (2006), featflow (benchmarks/reference/turek_hron.yaml)"

solver:
  type: auto                  # 2D: direct, UMFPACK (bitwise on any rank count; see solver.type)

output:
  fields: true
  interval: 20
