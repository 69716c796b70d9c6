name: poisson-3d
description: >-
  Poisson's equation -Δu = f on the unit cube with a manufactured (sine) solution,
  source and Dirichlet data from the exact u: the 3D counterpart of poisson-2d, on
  tetrahedra, with larger and less sparse systems and hence an iterative (Krylov)
  solver. Raise --level to watch the errors fall at the element's rate.
problem: poisson

geometry:
  generator: unit-box
  dim: 3
  h: 0.25           # 4 cells per side on level 0
  level: 0

manufactured:
  solution: sine

fem:
  degree: 1

solver:
  type: krylov
