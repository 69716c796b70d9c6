#include "coupling/partitioned_checkpoint.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <memory>
#include <stdexcept>

namespace fsilab::coupling {

namespace {

using nlohmann::json;
using VectorPtr = Teuchos::RCP<la::Vector>;

constexpr const char* kKind = "fsi-partitioned";

VectorPtr copy_of(const la::Vector& u) { return Teuchos::rcp(new la::Vector(u, Teuchos::Copy)); }

/// "scheme_3", "predictor_0": the name of the i-th vector of a group.
std::string numbered(const char* group, std::size_t i) { return fmt::format("{}_{}", group, i); }

/// "strategy: checkpoint aitken, this case iqn-ils; ..." for each entry of `expected` that
/// `found` lacks or holds otherwise; empty when they agree.
std::string differences(const json& found, const json& expected) {
  std::string list;
  for (const auto& [key, value] : expected.items()) {
    const json there = found.value(key, json());
    if (there == value) continue;
    list += fmt::format("{}{}: checkpoint {}, this case {}", list.empty() ? "" : "; ", key,
                        there.is_null() ? "(none)" : there.dump(), value.dump());
  }
  return list;
}

}  // namespace

PartitionedCheckpoint::PartitionedCheckpoint(Mesh& fluid_mesh, fluid::NavierStokes& fluid,
                                             solid::CouplingInterface& solid, const InterfaceMap& interface,
                                             InterfacePredictor& predictor, fixed_point::Acceleration& scheme,
                                             double dt)
    : fluid_mesh_(&fluid_mesh),
      fluid_(&fluid),
      solid_(&solid),
      interface_(&interface),
      predictor_(&predictor),
      scheme_(&scheme),
      dt_(dt) {}

json PartitionedCheckpoint::identity() const {
  const FunctionSpace& S = solid_->solid().space();
  return {{"strategy", scheme_->name()},
          {"dt", dt_},
          {"fluid_cells", fluid_mesh_->num_global_cells},
          {"fluid_vertices", fluid_mesh_->num_global_vertices},
          {"solid_cells", S.mesh().num_global_cells},
          {"solid_vertices", S.mesh().num_global_vertices},
          {"solid_degree", S.degree()},
          {"interface_vertices", interface_->global_size()},
          {"predictor_order", predictor_->order()},
          {"scheme_settings", scheme_->settings()}};
}

void PartitionedCheckpoint::write(const std::string& path, long step, double time, const json& run) const {
  const FunctionSpace& S = solid_->solid().space();
  std::vector<VectorPtr> kept = {copy_of(solid_->displacement()), copy_of(solid_->velocity()),
                                 copy_of(solid_->acceleration())};
  std::vector<CheckpointVector> vectors = {{"fluid", &fluid_->space(), &fluid_->solution()},
                                           {"solid_u", &S, kept[0].get()},
                                           {"solid_v", &S, kept[1].get()},
                                           {"solid_a", &S, kept[2].get()}};
  auto add_interface_vector = [&](const char* group, std::size_t i, const InterfaceVector& x) {
    kept.push_back(Teuchos::rcp(new la::Vector(S.owned_map())));
    interface_->fill_solid(S, x.local(), *kept.back());
    vectors.push_back({numbered(group, i), &S, kept.back().get()});
  };
  const auto& states = predictor_->states();
  for (std::size_t i = 0; i < states.size(); ++i) add_interface_vector("predictor", i, states[i]);
  const fixed_point::CarriedState carried = scheme_->carried_state();
  for (std::size_t j = 0; j < carried.vectors.size(); ++j) add_interface_vector("scheme", j, carried.vectors[j]);

  CheckpointState state;
  state.time = time;
  state.step = step;
  state.metadata = {{"kind", kKind},
                    {"case", identity()},
                    {"predictor_states", states.size()},
                    {"scheme", carried.values},
                    {"scheme_vectors", carried.vectors.size()},
                    {"run", run}};
  write_checkpoint(path, *fluid_mesh_, state, vectors);
}

CheckpointState PartitionedCheckpoint::read(const std::string& path, bool new_dt_allowed, bool* new_dt_out) {
  const std::string where = "coupling.restart: " + path;
  CheckpointState state;
  try {
    state = read_checkpoint_state(path, fluid_mesh_->comm);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("coupling.restart: " + std::string(e.what()));
  }
  // Refused before any state is touched: the metadata is the same on every rank.
  const json& m = state.metadata;
  if (m.value("kind", "") != kKind)
    throw std::runtime_error(
        fmt::format("{} is not a checkpoint of the partitioned FSI solver (kind '{}'; a "
                    "unified run's checkpoint resumes with unified.restart)",
                    where, m.value("kind", "none")));
  json expected = identity();
  if (m.at("case").value("strategy", "") != scheme_->name())
    expected.erase("scheme_settings");  // of course they differ
  const bool new_dt = std::abs(m.at("case").value("dt", dt_) - dt_) > 1e-14 * dt_;
  if (new_dt_allowed) expected.erase("dt");
  if (const std::string d = differences(m.at("case"), expected); !d.empty())
    throw std::runtime_error(fmt::format("{} was written for another case: {}{}", where, d,
                                         new_dt ? " (another dt resumes with coupling.restart_new_dt: true)" : ""));

  const FunctionSpace& S = solid_->solid().space();
  std::vector<VectorPtr> kept;
  std::vector<CheckpointVector> vectors = {{"fluid", &fluid_->space(), &fluid_->solution()}};
  auto add = [&](const std::string& name) {
    kept.push_back(Teuchos::rcp(new la::Vector(S.owned_map())));
    vectors.push_back({name, &S, kept.back().get()});
  };
  for (const char* name : {"solid_u", "solid_v", "solid_a"}) add(name);
  const std::size_t n_predictor = m.at("predictor_states"), n_scheme = m.at("scheme_vectors");
  for (std::size_t i = 0; i < n_predictor; ++i) add(numbered("predictor", i));
  for (std::size_t j = 0; j < n_scheme; ++j) add(numbered("scheme", j));
  try {
    read_checkpoint(path, *fluid_mesh_, vectors);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("coupling.restart: " + std::string(e.what()));
  }

  solid_->resume(*kept[0], *kept[1], *kept[2], state.time);
  auto interface_vector = [&](std::size_t k) {
    InterfaceVector x = interface_->new_vector();
    interface_->gather_solid(S, *kept[k], x.local());
    return x;
  };
  std::deque<InterfaceVector> states;
  for (std::size_t i = 0; i < (new_dt ? std::min<std::size_t>(n_predictor, 1) : n_predictor); ++i)
    states.push_back(interface_vector(3 + i));
  predictor_->restore(std::move(states));
  if (new_dt_out) *new_dt_out = new_dt;
  if (new_dt) return state;  // the scheme as constructed: nothing carried over
  fixed_point::CarriedState carried{m.at("scheme"), {}};
  for (std::size_t j = 0; j < n_scheme; ++j) carried.vectors.push_back(interface_vector(3 + n_predictor + j));
  scheme_->restore(carried);
  return state;
}

}  // namespace fsilab::coupling
