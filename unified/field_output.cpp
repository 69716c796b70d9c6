#include "unified/field_output.hpp"

namespace fsilab::unified {

FieldOutput::FieldOutput(const UnifiedContinuum& uc, const std::vector<double>& reference, const std::string& directory)
    : uc_(&uc),
      reference_(reference),
      V_(uc.mesh(), 1, uc.dim()),
      Q_(uc.mesh(), 1, 1),
      u_(V_.owned_map()),
      p_(Q_.owned_map()),
      d_(V_.owned_map()),
      writer_(uc.mesh(), directory) {}

void FieldOutput::write(double t) {
  const int d = uc_->dim(), nc = d + 1;
  auto x = uc_->solution().getData(0);
  auto u = u_.getDataNonConst(0);
  auto p = p_.getDataNonConst(0);
  auto disp = d_.getDataNonConst(0);
  const Mesh& mesh = uc_->mesh();
  for (int n = 0; n < V_.num_owned_nodes(); ++n) {
    const std::size_t v = static_cast<std::size_t>(V_.node_vertex(n));
    const int m = uc_->space().vertex_node(static_cast<int>(v));
    for (int k = 0; k < d; ++k) {
      u[n * d + k] = x[m * nc + k];
      disp[n * d + k] = mesh.x[v * d + k] - reference_[v * d + k];
    }
    p[n] = x[m * nc + d];
  }
  // The phase is read at every output: contact switches cells between fluid and solid.
  phase_.resize(static_cast<std::size_t>(mesh.num_cells()));
  for (int c = 0; c < mesh.num_cells(); ++c) phase_[static_cast<std::size_t>(c)] = uc_->theta(c);
  writer_.write(t, {XdmfWriter::Field::nodal("velocity", V_, u_), XdmfWriter::Field::nodal("pressure", Q_, p_),
                    XdmfWriter::Field::nodal("displacement", V_, d_), XdmfWriter::Field::cell("phase", phase_)});
}

}  // namespace fsilab::unified
