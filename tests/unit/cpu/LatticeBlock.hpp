#pragma once
// Test helper: a block of fluid particles on the regular lattice, its neighbour list, and method
// parameters with the case defaults, for operator identities away from any boundary.
#include "cpu/CpuNeighbourSearch.hpp"
#include "mps/MethodParameters.hpp"

#include <vector>

namespace mps::test {

template <int D>
struct LatticeBlock {
  MethodParameters<D> parameters;
  std::vector<Vec<D>> x;
  std::vector<ParticleKind> kind;
  cpu::CpuNeighbourSearch<D> search;
  int centre = -1;  // the particle at the middle of the block

  explicit LatticeBlock(const MethodSettings& settings, int half = 6) {
    parameters = makeMethodParameters<D>(settings);
    const double l0 = settings.spacing;
    int idx[3] = {-half, -half, -half};
    while (true) {
      Vec<D> p;
      bool middle = true;
      for (int k = 0; k < D; ++k) {
        p[k] = idx[k] * l0;
        middle = middle && idx[k] == 0;
      }
      if (middle) centre = static_cast<int>(x.size());
      x.push_back(p);
      int k = 0;
      while (k < D && ++idx[k] > half) idx[k++] = -half;
      if (k == D) break;
    }
    kind.assign(x.size(), ParticleKind::fluid);
    GridGeometry<D> grid;
    for (int k = 0; k < D; ++k) {
      grid.origin[k] = -(half + 1) * l0;
      grid.cells[k] = static_cast<int>((2 * half + 2) * l0 / parameters.searchRadius) + 1;
    }
    grid.cellSize = parameters.searchRadius;
    search.build(x, kind, grid, parameters.searchRadius);
  }
};

inline MethodSettings defaultSettings(int dimension, double l0 = 0.01) {
  MethodSettings s;
  s.dimension = dimension;
  s.spacing = l0;
  s.nu = 1e-6;
  s.g = {0.0, dimension == 2 ? -9.81 : 0.0, dimension == 3 ? -9.81 : 0.0};
  return s;
}

}  // namespace mps::test
