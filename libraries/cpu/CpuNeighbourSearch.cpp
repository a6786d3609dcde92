#include "cpu/CpuNeighbourSearch.hpp"

#include <algorithm>

namespace mps::cpu {

template <int D>
void CpuNeighbourSearch<D>::build(const std::vector<Vec<D>>& x, const std::vector<ParticleKind>& kind,
                                  const GridGeometry<D>& grid, double radius) {
  const int n = static_cast<int>(x.size());
  const int cells = grid.totalCells();
  keys_.resize(n);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) keys_[i] = inNeighbourGrid(kind[i]) ? grid.keyOf(x[i]) : -1;

  // Counting sort by key; stable, so particles are ascending within a cell. Outflow particles are in
  // no cell (key -1): nobody finds them.
  cellStart_.assign(cells, 0);
  cellEnd_.assign(cells, 0);
  int stored = 0;
  for (int i = 0; i < n; ++i) {
    if (keys_[i] < 0) continue;
    ++cellEnd_[keys_[i]];
    ++stored;
  }
  int running = 0;
  for (int c = 0; c < cells; ++c) {
    cellStart_[c] = running;
    running += cellEnd_[c];
    cellEnd_[c] = cellStart_[c];
  }
  sorted_.resize(stored);
  for (int i = 0; i < n; ++i)
    if (keys_[i] >= 0) sorted_[cellEnd_[keys_[i]]++] = i;

  const CellIndex<D> index{grid, cellStart_.data(), cellEnd_.data(), sorted_.data()};
  const Vec<D>* xp = x.data();
  offset_.assign(n + 1, 0);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    int count = 0;
    if (carriesPressure(kind[i])) forEachNearby<D>(i, xp, index, radius, [&count](int, const Vec<D>&) { ++count; });
    offset_[i + 1] = count;
  }
  for (int i = 0; i < n; ++i) offset_[i + 1] += offset_[i];
  index_.resize(offset_[n]);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (!carriesPressure(kind[i])) continue;
    int* out = index_.data() + offset_[i];
    int k = 0;
    forEachNearby<D>(i, xp, index, radius, [out, &k](int j, const Vec<D>&) { out[k++] = j; });
    std::sort(out, out + k);
  }
}

template <int D>
std::size_t CpuNeighbourSearch<D>::memoryBytes() const {
  return sizeof(int) * (keys_.capacity() + cellStart_.capacity() + cellEnd_.capacity() + sorted_.capacity() +
                        offset_.capacity() + index_.capacity());
}

template class CpuNeighbourSearch<2>;
template class CpuNeighbourSearch<3>;

}  // namespace mps::cpu
