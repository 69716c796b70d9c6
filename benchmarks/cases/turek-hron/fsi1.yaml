name: fsi1
description: >-
  Turek & Hron (2006) FSI1: steady flow (Re = 20, Ubar = 0.2 m/s) around the cylinder with
  the elastic flag (St. Venant-Kirchhoff, mu_s = 0.5 MPa, nu_s = 0.4, rho_s = rho_f = 1000,
  beta = 1). Solved for its steady state directly (time.steady): Newton on the unified
  continuum's steady system, or for a coupling scheme the steady fluid (P1-P1 GLS on the
  fluid region, linear smoother) and the static solid (total Lagrangian, P2) coupled by
  Dirichlet-Neumann iterations, with the inflow of time.end; `time.steady: false` marches to
  it in time instead (the inflow ramped over 2 s). ux_A, uy_A, drag and lift against the
  refined reference (featflow level 7+0: ux_A 2.2705e-5, uy_A 8.2088e-4, drag 14.2943, lift
  0.76375). The mesh is graded on the body (1 mm cells on the cylinder and the flag, 2 cm far
  away): the cheapest of the measured error-per-dof study within 1 % in all four
  (benchmarks/RESULTS.md, issue 21). The scheme is `strategy` (--strategy aitken | iqn-ils |
  constant | anderson | unified; explicit only when marching).
problem: fsi
strategy: aitken

geometry:
  file: ../../geometry/turek_hron.geo
  dim: 2
  level: 0
  parameters: {h: 0.02, h_body: 0.001}   # the marching tests' coarse mesh: h 0.04, h_body 0.008

fem:
  degree: 2                   # the solid's degree (the fluid is P1-P1)

time:
  steady: true                # FSI1 is steady: solve for it, no march
  dt: 0.05                    # s: the pseudo-time step when marching (steady: false)
  end: 6.0                    # s: the inflow of t = 6 (the ramp ends at 2 s)

fluid:
  rho: 1000.0
  mu: 1.0                     # Pa s (nu = 1e-3 m^2/s)
  inflow:
    boundaries: [inlet]
    profile: parabolic
    mean_velocity: 0.2
    waveform: cosine-ramp
    period: 2.0
  no_slip: [walls, cylinder]  # the interface's velocity comes from the coupling
  outflow: [outlet]
  body: [cylinder, interface]
  reference: {drag: 14.29426, lift: 0.763746}
  # The steady state is reached with a pseudo-time step of 0.25 s, and the paper's delta1 is
  # kappa1 k / rho where the velocity vanishes: at the walls of the cylinder and flag it would
  # be 25 times that of a steady solve, which moves the drag by +1.3 % on level 2 (CFD1 with
  # steady_k 0.25 against 0.01). The viscous limit removes the pseudo-step from delta1 at Re 20
  # (benchmarks/RESULTS.md, "FSI1: the time step in delta1").
  stabilization: {kappa_nu: 4}
  # The steady solve's delta1 takes k = steady_k: on this mesh 0.001 / 0.01 / 1 s give uy_A
  # +1.2 / +0.4 / -2.5 % (benchmarks/RESULTS.md, issue 21); the size of delta1 is what moves it.
  steady_k: 0.01

solid:
  law: stvk
  rho: 1000.0
  mu: 0.5e6
  nu: 0.4
  clamped: [clamp]
  scheme: generalized-alpha
  rho_infinity: 0.9
  probe: [0.6, 0.2]

coupling:
  interface: interface
  predictor_order: 1
  convergence: {relative_tolerance: 1.0e-6, absolute_tolerance: 1.0e-12, max_iterations: 50}
  aitken: {initial_omega: 0.5, omega_max: 10}
  iqn-ils: {initial_relaxation: 0.1, reused_steps: 2}
  reference: {ux_A: 2.270493e-5, uy_A: 8.208773e-4, drag: 14.29426, lift: 0.763746}
  reference_source: "featflow FSI1 level 7+0, the refined set (benchmarks/reference/turek_hron.yaml, refined)"

solver:
  type: auto                  # 2D: direct, UMFPACK (bitwise on any rank count; see solver.type)

output:
  fields: false
