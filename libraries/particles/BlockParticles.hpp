#pragma once
// BlockParticles: fills the regions of system/blockParticlesDict with particles on the lattice of spacing
// l0 (the lattice, the dictionary and its checks are documented in BlockRegions.hpp).
//
// What each region makes (one particle per lattice cell, at the cell centre):
//   fluid - every cell of the box (velocity U), except the cells inside solids when cutBySolids is set;
//   tank  - the cells in the shell outside the inner box: layer 1..wallLayers are wall particles, the next
//           dummyLayers are dummy particles; layers are counted in the max-norm, so corners are full; an
//           open tank has no layers above the inner box's top (the last axis is up);
//   solid - every cell of the box: wall particles in the outer wallLayers layers, dummy particles inside.
// A position made by several regions (a solid reaching into a tank's wall, overlapping fluid boxes) is
// created once. Its kind is decided by precedence wall > dummy > fluid: a wall particle keeps the fluid
// away from dummies, and a dummy never replaces the wall layer that carries the wall pressure. Among equal
// kinds, the first region in the dictionary keeps it (and its velocity). The particle takes the place
// (id) of the first region that made it; ids run 0..n-1 in the order of the regions in the dictionary.
#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "core/Dictionary.hpp"
#include "particles/BlockRegions.hpp"
#include "particles/ParticleSet.hpp"

namespace mps {

// How many particles of each kind a region created (after precedence between regions).
struct RegionCount {
  std::string name;
  RegionType type = RegionType::fluid;
  std::size_t fluid = 0;
  std::size_t wall = 0;
  std::size_t dummy = 0;
  std::size_t total() const { return fluid + wall + dummy; }
};

struct BlockParticlesReport {
  std::vector<RegionCount> regions;
  std::size_t merged = 0;  // positions made by more than one region, created once
  std::size_t fluid() const;
  std::size_t wall() const;
  std::size_t dummy() const;
  std::size_t total() const { return fluid() + wall() + dummy(); }
};

template <int D>
struct BlockParticles {
  ParticleSet<D> particles;
  BlockParticlesReport report;
};

template <int D>
BlockParticles<D> generateBlockParticles(const BlockParticlesSpec<D>& spec);

// Reads the dictionary (readBlockRegions) and generates.
template <int D>
BlockParticles<D> generateBlockParticles(const Dictionary& dict, std::ostream& warnings);

// The per-region table and a last line "Particles: N (fluid F, wall W, dummy M)".
void printReport(const BlockParticlesReport& report, std::ostream& out);

}  // namespace mps
