#pragma once
// What a particle is. Written to the `kind` field file as a label (the numbers below are part of the
// file format and must not change):
//   0 fluid  - moves; a pressure unknown unless on the free surface
//   1 wall   - fixed; the inner wall layer, a pressure unknown (repels the fluid)
//   2 dummy  - fixed; outer wall layers, counted only in the number density
#include "core/HostDevice.hpp"

#include <cstdint>
#include <string>

namespace mps {

enum class ParticleKind : std::int8_t { fluid = 0, wall = 1, dummy = 2 };

MPS_HD inline bool isFluid(ParticleKind k) { return k == ParticleKind::fluid; }
MPS_HD inline bool isWall(ParticleKind k) { return k == ParticleKind::wall; }
MPS_HD inline bool isDummy(ParticleKind k) { return k == ParticleKind::dummy; }
// Fluid and inner-wall particles carry a pressure (enter the pressure equation and the gradient).
MPS_HD inline bool carriesPressure(ParticleKind k) { return k != ParticleKind::dummy; }

const char* kindName(ParticleKind kind);
// Converts a label read from file; throws Error naming the value and the allowed ones.
ParticleKind kindFromLabel(std::int64_t label);

}  // namespace mps
