#pragma once
// Where fluid may be, and what it means when it is not there: the one rule both backends apply after
// every step (host+device).
//   - Out of the domain box (the neighbour grid's box): the particle has flowed out of the computed
//     region, as through an outlet; it becomes an outflow particle (ParticleKind.hpp).
//   - Out of the walled box (the inner wall layer's bounding box on every side the start fluid lies
//     within, except upwards) but above the rim (the top of the walls): it went over a wall and
//     flows out too (a jet over the far wall of an open tank).
//   - Out of the walled box below the rim: it passed through a wall, a failure of the method that
//     stops the run (caught in the step it happens, so the last good time written is still sane).
#include "core/HostDevice.hpp"
#include "core/Vec.hpp"

namespace mps {

enum class Placement : int { inside = 0, outflow = 1, breached = 2 };

template <int D>
struct Containment {
  Vec<D> domainMin{}, domainMax{};
  Vec<D> walledMin{}, walledMax{};
  Vec<D> up{};       // unit vector against gravity (zero without gravity: then no rim applies)
  double rim = 0.0;  // the highest inner wall particle along `up`

  MPS_HD Placement place(const Vec<D>& x) const {
    bool inDomain = true, inWalls = true;
    for (int k = 0; k < D; ++k) {
      inDomain = inDomain && x[k] >= domainMin[k] && x[k] <= domainMax[k];
      inWalls = inWalls && x[k] >= walledMin[k] && x[k] <= walledMax[k];
    }
    if (!inDomain) return Placement::outflow;
    if (inWalls) return Placement::inside;
    return norm2(up) > 0.0 && dot(x, up) > rim ? Placement::outflow : Placement::breached;
  }

  // A containment where every point of the box is inside (tests, benchmarks).
  static Containment box(const Vec<D>& lo, const Vec<D>& hi) {
    Containment c;
    c.domainMin = c.walledMin = lo;
    c.domainMax = c.walledMax = hi;
    return c;
  }
};

}  // namespace mps
