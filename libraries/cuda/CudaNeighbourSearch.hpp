#pragma once
// The neighbour search on the GPU, the same cell scheme as the CPU's (NeighbourGrid.hpp): a cell key
// per particle, a CUB radix sort of (key, index) pairs, cell start/end from neighbouring keys, then
// the CSR neighbour list (count kernel, CUB exclusive scan, fill kernel). The particles are not
// reordered: each row is sorted ascending in the fill kernel (insertion sort; rows are short), so
// the list is exactly the CPU's and every downstream sum runs in the same order on both backends.
#include "cuda/DeviceBuffer.hpp"
#include "mps/NeighbourGrid.hpp"
#include "particles/ParticleKind.hpp"

namespace mps::cuda {

template <int D>
class CudaNeighbourSearch {
 public:
  // x and kind are device arrays of n particles. Dummies get empty rows, like the CPU.
  void build(const Vec<D>* x, const ParticleKind* kind, int n, const GridGeometry<D>& grid, double radius);
  NeighbourList list() const { return {offset_.data(), index_.data()}; }  // device pointers
  long pairCount() const { return pairs_; }
  std::size_t memoryBytes() const;

 private:
  DeviceBuffer<int> keys_{"cell keys"}, sortedKeys_{"sorted cell keys"}, identity_{"particle indices"},
      sorted_{"particles sorted by cell"}, cellStart_{"cell starts"}, cellEnd_{"cell ends"},
      counts_{"neighbour counts"}, offset_{"neighbour-list offsets"}, index_{"neighbour list"};
  DeviceBuffer<unsigned char> cubTemp_{"CUB temporary storage (neighbour search)"};
  long pairs_ = 0;
};

}  // namespace mps::cuda
