name: elasticity-3d
description: >-
  Linear elasticity on the unit cube with a manufactured (sine) displacement field,
  E = 1 and ν = 0.3, body force and Dirichlet data from the exact u: the 3D vector
  problem on tetrahedra, solved iteratively (Krylov). Raise --level to watch the
  errors fall at the element's rate.
problem: linear-elasticity

geometry:
  generator: unit-box
  dim: 3
  h: 0.25
  level: 0

manufactured:
  solution: sine
  E: 1.0            # Pa
  nu: 0.3

fem:
  degree: 1

solver:
  type: krylov
