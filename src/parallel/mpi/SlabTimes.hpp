// Implements: the wall time of the phases of a decomposed lattice step (SlabLattice::step),
// accumulated over steps. Units: seconds.
#pragma once

namespace wingbeat::parallel {

struct SlabTimes {
  double pack = 0, interior = 0, wait = 0, unpack = 0, boundary = 0;
  long steps = 0;
  /// Time the step spends on the exchange outside the overlapped interior update.
  double exchange() const { return pack + wait + unpack; }
};

}  // namespace wingbeat::parallel
