// Implements: the `kind = "taylor-green"` case file (SI inputs) for `wingbeat run`: reads
// and checks the keys, converts to lattice units (UnitConverter), runs runTaylorGreen and
// reports the measured viscosity in SI against the set one. Test: tests/src/test_CaseReader.cpp
#pragma once
#include <string>
#include "src/case/CaseChoices.hpp"
#include "src/case/CaseReader.hpp"
#include "src/validate/common/TaylorGreen.hpp"
#include "src/flow/UnitConverter.hpp"

namespace wingbeat {

struct TaylorGreenCase {
  double density_kgm3 = 1.2;
  double viscosity_m2s = 1.5e-5;
  double boxLength_m = 0.01;
  int cells = 64;
  int thicknessCells = 4;
  double amplitude_ms = 0.1;
  kernels::CollisionKind collision = kernels::CollisionKind::Cumulant;
  Precision precision = Precision::Float;
  double latticeSpeed = 0.05;
  double maxLatticeSpeed = UnitConverter::defaultMaxLatticeSpeed;
  double endTime_s = 0.02;

  /// Reads [fluid], [domain], [flow], [numerics], [run]; the caller has read case.kind.
  static TaylorGreenCase read(CaseReader& r);
  UnitConverter units() const;
  TaylorGreenSetup setup() const;  ///< lattice setup; throws when the units are refused
};

/// Runs the case and prints the headline results; returns 0 when nu is within 1 %.
int runTaylorGreenCase(const TaylorGreenCase& c);

}  // namespace wingbeat
