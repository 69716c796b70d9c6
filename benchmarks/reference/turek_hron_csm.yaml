# Turek–Hron CSM benchmarks: the elastic flag (St. Venant–Kirchhoff, plane strain) under
# gravity g = 2 m/s^2, clamped at the cylinder. Point A = (0.6, 0.2) is the middle of the
# flag's free end in the reference configuration (it moves with the structure).
#
# Source: Turek & Hron (2006), "Proposal for numerical benchmarking of fluid-structure
# interaction between an elastic object and laminar incompressible flow", in Bungartz &
# Schäfer (eds.), Fluid-Structure Interaction, LNCSE 53, pp. 371-385,
# DOI 10.1007/3-540-34596-5_15; numbers as in ../shared/reference/turek_hron.yaml (quoted there
# from the featflow benchmark pages and public benchmark repositories). SI units.
# Periodic values (CSM3) as mean, amplitude and frequency [Hz] of the last period; the
# CSM3 numbers are the finest row "as recalled" in the shared file (a coarser published row
# gives uy_A -63.541e-3 +- 65.094e-3).
materials:
  CSM1: {rho_s: 1000, nu_s: 0.4, mu_s: 0.5e6, g: 2.0}
  CSM2: {rho_s: 1000, nu_s: 0.4, mu_s: 2.0e6, g: 2.0}
  CSM3: {rho_s: 1000, nu_s: 0.4, mu_s: 0.5e6, g: 2.0, start: rest}
CSM1:
  ux_A: -7.187e-3
  uy_A: -66.10e-3
CSM2:
  ux_A: -0.4690e-3
  uy_A: -16.97e-3
CSM3:
  ux_A: {mean: -14.305e-3, amplitude: 14.305e-3, frequency: 1.0995}
  uy_A: {mean: -63.607e-3, amplitude: 65.160e-3, frequency: 1.0995}
