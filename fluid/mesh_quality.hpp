#pragma once
/// Cell quality for ALE meshes (paper eq. (15)): Q(K) = ||F||_F^2 / det(F)^(2/d), F the map
/// from the equilateral reference cell to K. Q = d for an equilateral cell and grows without
/// bound as K degenerates; reported here as q = d / Q in (0, 1] (1 = equilateral).

#include "core/mesh.hpp"

namespace fsilab::fluid {

struct MeshQuality {
  double min_quality = 1.0, mean_quality = 1.0;
  double min_volume = 0.0;    ///< smallest signed cell volume (<= 0: inverted)
  long long worst_cell = -1;  ///< original id of the lowest-quality (or inverted) cell
};

double cell_quality(const Mesh& mesh, int c);

/// Over all ranks (collective).
MeshQuality mesh_quality(const Mesh& mesh);

/// Throws Diverged naming the cell and time if any cell is inverted (collective).
void check_not_inverted(const MeshQuality& quality, double t);

}  // namespace fsilab::fluid
