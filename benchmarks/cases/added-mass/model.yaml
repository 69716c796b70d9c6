name: model
description: >-
  The added-mass model problem (Causin, Gerbeau & Nobile 2005): the pressure-wave channel
  (L 0.05 m, half-height 0.005 m, wall 1 mm, E 3e5, nu 0.3, rho_f 1000) with the fluid reduced to
  its potential flow and the wall to 32 sine modes of a generalized string, so that the fluid
  acts on the wall only through the added mass m_a,i = rho_f L / (i pi tanh(i pi R / L)) of
  each mode. Every strategy runs it in milliseconds, and what each does can be computed by
  hand first: summary.json's `prediction` holds the slopes sigma_i of the Dirichlet-Neumann
  map, the critical density ratio (52.3 for dt -> 0), the best constant omega and the
  amplification of one explicit step. Reported: the wall displacement at mid-length (w_mid)
  against the monolithic solution of the same steps, and the coupling iterations per step.
  Change the density ratio with --set model.density_ratio=... and the scheme with --strategy.
problem: added-mass-model
strategy: aitken

model:
  density_ratio: 1.2          # rho_s / rho_f, as in the pressure-wave case
  modes: 32

time:
  dt: 1.0e-4
  end: 0.02

coupling:
  predictor_order: 1
  convergence: {relative_tolerance: 1.0e-6, absolute_tolerance: 1.0e-15, max_iterations: 500}
  constant: {omega: 0.05}
  aitken: {initial_omega: 0.05, omega_max: 10}
  iqn-ils: {initial_relaxation: 0.05, reused_steps: 0}

output:
  fields: false
