#include "fluid/fluid_parameters.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace fsilab::fluid {

double InflowSettings::value(double t) const {
  switch (waveform) {
    case Waveform::constant:
      return 1.0;
    case Waveform::cosine_ramp:
      return t < period ? 0.5 * (1.0 - std::cos(M_PI * t / period)) : 1.0;
    case Waveform::sine:
      return std::sin(M_PI * t / period);
  }
  return 1.0;
}

double TractionSettings::value(double t) const {
  if (shape == PulseShape::constant || t <= duration) return pressure;
  if (t >= duration + ramp) return 0.0;
  return pressure * (1.0 - (t - duration) / ramp);
}

FluidParameters fluid_parameters_from_json(const nlohmann::json& f) {
  FluidParameters p;
  p.rho = f.at("rho");
  p.mu = f.at("mu");
  p.viscous_form = f.at("viscous_form") == "laplacian" ? ViscousForm::laplacian : ViscousForm::symmetric;
  p.steady = f.at("steady");
  p.steady_k = f.at("steady_k");
  p.stabilization.kappa1 = f.at("stabilization").at("kappa1");
  p.stabilization.kappa2 = f.at("stabilization").at("kappa2");
  p.stabilization.kappa_nu = f.at("stabilization").at("kappa_nu");
  const auto& n = f.at("nonlinear");
  p.nonlinear.newton = n.at("method") == "newton";
  p.nonlinear.tolerance = n.at("tolerance");
  p.nonlinear.max_iterations = n.at("max_iterations");
  p.nonlinear.refactor_contraction = n.at("refactor_contraction");
  if (f.contains("inflow")) {
    const auto& in = f.at("inflow");
    p.inflow.boundaries = in.at("boundaries").get<std::vector<std::string>>();
    p.inflow.profile = in.at("profile") == "plug" ? InflowProfile::plug : InflowProfile::parabolic;
    p.inflow.mean_velocity = in.at("mean_velocity");
    const std::string w = in.at("waveform");
    p.inflow.waveform = w == "cosine-ramp" ? Waveform::cosine_ramp : w == "sine" ? Waveform::sine : Waveform::constant;
    p.inflow.period = in.at("period");
  }
  if (f.contains("traction")) {
    const auto& tr = f.at("traction");
    p.traction.boundaries = tr.at("boundaries").get<std::vector<std::string>>();
    p.traction.pressure = tr.at("pressure");
    p.traction.shape = tr.at("waveform") == "step" ? PulseShape::step : PulseShape::constant;
    p.traction.duration = tr.value("duration", 0.0);
    p.traction.ramp = tr.at("ramp");
  }
  p.symmetry = f.at("symmetry").get<std::vector<std::string>>();
  p.flow_rate = f.at("flow_rate").get<std::vector<std::string>>();
  p.no_slip = f.at("no_slip").get<std::vector<std::string>>();
  p.outflow = f.at("outflow").get<std::vector<std::string>>();
  p.body = f.at("body").get<std::vector<std::string>>();
  return p;
}

}  // namespace fsilab::fluid
