#include "cpu/CpuNeighbourSearch.hpp"

#include <omp.h>

#include <algorithm>
#include <cstddef>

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
  // One sweep: each thread gathers the rows of its block of particles (sorted row by row) into its
  // own buffer and notes their lengths; then the offsets are summed and each buffer is copied into
  // place. Counting first and filling second sweeps every neighbourhood twice (the search was 41 % of
  // a one-thread damBreak2D step; one sweep: 1.36 against 1.62 ms a step); the price is the buffers,
  // a second copy of the list, kept from step to step.
  offset_.assign(n + 1, 0);
  rowsOfThread_.resize(omp_get_max_threads());
#pragma omp parallel
  {
    const int thread = omp_get_thread_num(), threads = omp_get_num_threads();
    const int begin = static_cast<int>(static_cast<long>(n) * thread / threads);
    const int end = static_cast<int>(static_cast<long>(n) * (thread + 1) / threads);
    std::vector<int>& rows = rowsOfThread_[thread];
    rows.clear();
    for (int i = begin; i < end; ++i) {
      const std::size_t first = rows.size();
      if (carriesPressure(kind[i])) {
        forEachNearby<D>(i, xp, index, radius, [&rows](int j, const Vec<D>&) { rows.push_back(j); });
        std::sort(rows.begin() + static_cast<std::ptrdiff_t>(first), rows.end());
      }
      offset_[i + 1] = static_cast<int>(rows.size() - first);
    }
#pragma omp barrier
#pragma omp single
    {
      for (int i = 0; i < n; ++i) offset_[i + 1] += offset_[i];
      index_.resize(offset_[n]);
    }
    std::copy(rows.begin(), rows.end(), index_.begin() + offset_[begin]);
  }
}

template <int D>
std::size_t CpuNeighbourSearch<D>::memoryBytes() const {
  std::size_t rows = 0;
  for (const std::vector<int>& r : rowsOfThread_) rows += r.capacity();
  return sizeof(int) * (keys_.capacity() + cellStart_.capacity() + cellEnd_.capacity() + sorted_.capacity() +
                        offset_.capacity() + index_.capacity() + rows);
}

template class CpuNeighbourSearch<2>;
template class CpuNeighbourSearch<3>;

}  // namespace mps::cpu
