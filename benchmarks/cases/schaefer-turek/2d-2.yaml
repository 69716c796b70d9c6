name: 2d-2
description: >-
  Schäfer & Turek (1996) 2D-2: periodic vortex shedding (Re = 100, Um = 1.5 m/s) behind the
  cylinder, rho = 1, nu = 1e-3. The inflow is ramped up over the first second; reported are
  the maxima of c_D and c_L over the run, the Strouhal number St = f D / Ubar from the lift's
  last period, and dp, against the reference c_D_max 3.2266, c_L_max 1.0, St 0.3018.
problem: fluid

geometry:
  file: ../../geometry/schaefer_turek.geo
  dim: 2
  level: 0
  parameters: {h: 0.02, h_body: 0.002}   # graded: 7,588 cells

time:
  dt: 0.01                    # s: about 33 steps per shedding period
  end: 15.0                   # s

fluid:
  rho: 1.0
  mu: 1.0e-3
  inflow:
    boundaries: [inlet]
    profile: parabolic
    mean_velocity: 1.0        # m/s (Um = 1.5)
    waveform: cosine-ramp
    period: 1.0               # s
  nonlinear: {method: newton, tolerance: 1.0e-6, max_iterations: 15}
  stabilization: {kappa1: 0.05, kappa2: 0.05}   # as CFD3's: at 1 the wake barely sheds
  no_slip: [walls, cylinder]
  outflow: [outlet]
  body: [cylinder]
  body_diameter: 0.1
  pressure_points: [0.15, 0.2, 0.25, 0.2]
  reference: {c_D_max: 3.2266, c_L_max: 1.0, St: 0.3018}
  reference_source: "Schäfer & Turek (1996) (benchmarks/reference/schaefer_turek.yaml)"

solver:
  type: auto                  # 2D: direct, UMFPACK (bitwise on any rank count; see solver.type)

output:
  fields: true
  interval: 10
