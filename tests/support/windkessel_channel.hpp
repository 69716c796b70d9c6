#pragma once
// The flow both Windkessel tests run (the fluid solver's and the unified continuum's): a
// channel of height H and length L with plug inflow U(t) on the left, a three-element
// Windkessel closing the right side, and blood's density and viscosity.
#include "core/gmsh_io.hpp"
#include "core/partition.hpp"
#include "fluid/fluid_parameters.hpp"

#include "support/world.hpp"

namespace fsilab::test {

constexpr double channel_H = 0.5, channel_L = 2.0, channel_U = 1.0;

inline Mesh windkessel_channel(double h) {
  GlobalMesh global;
  if (world_rank() == 0) global = unit_box_mesh(2, h, 0, {0, 0, 0}, {channel_L, channel_H, 0});
  return distribute(global, MPI_COMM_WORLD);
}

/// `slip`: the channel's sides are symmetry lines (the flow stays uniform), else no-slip walls.
inline fluid::FluidParameters windkessel_flow(fluid::Waveform waveform, bool slip) {
  fluid::FluidParameters p;
  p.rho = 1060.0;
  p.mu = 0.0027;
  p.nonlinear.tolerance = 1e-11;
  p.inflow.boundaries = {"left"};
  p.inflow.profile = fluid::InflowProfile::plug;
  p.inflow.mean_velocity = channel_U;
  p.inflow.waveform = waveform;
  p.inflow.period = 0.4;
  p.inflow.cardiac = {0.05, 0.15, 0.1, 0.04};
  (slip ? p.symmetry : p.no_slip) = {"bottom", "top"};
  p.windkessel.boundaries = {"right"};
  p.windkessel.R_p = 100.0;  // Pa s/m^2 (2D)
  p.windkessel.C = 5e-5;     // m^2/Pa: R_d C = 0.05 s
  p.windkessel.R_d = 1000.0;
  p.windkessel.p_distal = 1000.0;
  p.windkessel.p0 = 1200.0;
  return p;
}

}  // namespace fsilab::test
