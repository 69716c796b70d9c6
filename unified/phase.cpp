#include "unified/phase.hpp"

#include "core/function_space.hpp"

namespace fsilab::unified {

std::vector<Phase> phases_of(const std::vector<char>& solid_cell) {
  std::vector<Phase> phase(solid_cell.size(), Phase::fluid);
  for (std::size_t c = 0; c < solid_cell.size(); ++c)
    if (solid_cell[c]) phase[c] = Phase::elastic_solid;
  return phase;
}

std::vector<char> vertices_of_cells(const Mesh& mesh, const std::vector<char>& marked) {
  const FunctionSpace scalar(mesh, 1, 1);
  la::Vector shared(scalar.overlap_map()), owned(scalar.owned_map()), back(scalar.overlap_map());
  {
    auto mark = shared.getDataNonConst(0);
    for (int c = 0; c < mesh.num_cells(); ++c)
      if (marked[c])
        for (int i = 0; i <= mesh.dim; ++i) mark[scalar.vertex_node(mesh.cell_vertices(c)[i])] = 1.0;
  }
  owned.doExport(shared, la::Export(scalar.overlap_map(), scalar.owned_map()), Tpetra::ADD);
  scalar.to_ghosted(owned, back);
  auto b = back.getData(0);
  std::vector<char> result(mesh.num_vertices(), 0);
  for (int v = 0; v < mesh.num_vertices(); ++v) result[v] = b[scalar.vertex_node(v)] > 0.0;
  return result;
}

std::vector<char> solid_cells(const std::vector<Phase>& phase, bool solid) {
  std::vector<char> flag(phase.size(), 0);
  for (std::size_t c = 0; c < phase.size(); ++c) flag[c] = is_solid(phase[c]) == solid;
  return flag;
}

}  // namespace fsilab::unified
