# Turek & Hron (2006), "Proposal for numerical benchmarking of fluid-structure interaction
# between an elastic object and laminar incompressible flow", in Bungartz & Schäfer (eds.),
# Fluid-Structure Interaction, LNCSE 53, pp. 371-385. DOI 10.1007/3-540-34596-5_15.
# Values as quoted in the featflow benchmark pages (TU Dortmund); copied from the project's
# shared reference file (../shared/reference/turek_hron.yaml). Drag and lift act on the whole
# body (cylinder + flag), per unit depth [N/m]. Periodic: [mean, amplitude, frequency_Hz],
# mean = (max+min)/2, amplitude = (max-min)/2 over the last full period.
geometry:
  channel: {length: 2.5, height: 0.41}
  cylinder: {centre: [0.2, 0.2], radius: 0.05}
  flag: {length: 0.35, height: 0.02, y_range: [0.19, 0.21], tip_x: 0.6}
inflow:
  profile: "u(0,y) = 1.5 * Ubar * y * (H - y) / (H/2)^2"
  ramp: "u(t,0,y) = u(0,y) * (1 - cos(pi*t/2)) / 2 for t < 2"
  outflow: do-nothing
CFD1: {rho_f: 1000, nu_f: 1.0e-3, Ubar: 0.2, Re: 20, drag: 14.29, lift: 1.119}     # featflow finest: 1.42929e+01, 1.11905e+00
CFD2: {rho_f: 1000, nu_f: 1.0e-3, Ubar: 1.0, Re: 100, drag: 136.7, lift: 10.53}    # featflow finest: 1.36700e+02, 1.05343e+01
CFD3: {rho_f: 1000, nu_f: 1.0e-3, Ubar: 2.0, Re: 200, drag: [439.45, 5.6183, 4.3956], lift: [-11.893, 437.81, 4.3956]}
# FSI (same source; materials in the shared file): steady values for FSI1, [mean, amplitude,
# frequency_Hz] for FSI2 and FSI3; the benchmark cases under benchmarks/cases/turek-hron/ copy them.
FSI1: {ux_A: 0.0227e-3, uy_A: 0.8209e-3, drag: 14.295, lift: 0.7638}
FSI2: {ux_A: [-14.58e-3, 12.44e-3, 3.8], uy_A: [1.23e-3, 80.6e-3, 2.0], drag: [208.83, 73.75, 3.8], lift: [0.88, 234.2, 2.0]}
FSI3: {ux_A: [-2.69e-3, 2.53e-3, 10.9], uy_A: [1.48e-3, 34.38e-3, 5.3], drag: [457.3, 22.66, 10.9], lift: [2.22, 149.78, 5.3]}
# Refined values (the targets from issue 21 on; the 2006 values above stay for comparison): the
# featflow benchmark tables (TU Dortmund, "FSI tests"), level 4+0 (304 128 dofs; FSI3 dt 2.5e-4,
# FSI2 dt 5e-4) and FSI1 level 7+0 (19.3M dofs), which the page lists as its results; copied
# from ../shared/reference/turek_hron.yaml, which says where they were read and how far the
# reference itself moves between its levels.
refined:
  FSI1: {ux_A: 2.270493e-5, uy_A: 8.208773e-4, drag: 14.29426, lift: 0.763746}
  FSI2: {ux_A: [-14.85e-3, 12.70e-3, 3.86], uy_A: [1.30e-3, 81.6e-3, 1.93], drag: [215.06, 77.65, 3.86], lift: [0.61, 237.8, 1.93]}
  FSI3: {ux_A: [-2.88e-3, 2.72e-3, 10.93], uy_A: [1.47e-3, 34.99e-3, 5.46], drag: [460.5, 27.74, 10.93], lift: [2.50, 153.91, 5.46]}
