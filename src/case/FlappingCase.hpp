// Implements: the `kind = "flapping"` case file (README "Case-file reference"): the actively
// flapped, passively (or actively) pitching wing of MODEL.md with either aerodynamic backend.
// Reading is strict (CaseReader): every key is checked for type and range before anything
// runs; relative paths are resolved against the case file's folder. resolvedToml() writes the
// case back with every default filled in (a valid case file itself). The keys, their ranges
// and meanings are the table of src/case/CaseKeys.hpp; a plain key's default is the
// initialiser of its member below.
// Units: SI in the file except angles, which are in degrees where the key ends in _deg.
// Test: tests/src/test_FlappingCase.cpp
#pragma once
#include <string>
#include <vector>
#include "coupling/kinematics/BenchmarkKinematics.hpp"
#include "coupling/pitch/MassProperties.hpp"
#include "src/case/CaseChoices.hpp"
#include "src/case/CaseReader.hpp"

namespace wingbeat {

/// One prescribed angle history: sine (A sin(2 pi f t + beta) + mean), cosine (A cos(...)),
/// fourier (mean + sum a_k cos(2 pi k f t) + b_k sin(2 pi k f t)), csv (sampled, smoothed).
struct AngleSpec {
  AngleForm type = AngleForm::Sine;
  double amplitude_deg = 0, phase_deg = 0, mean_deg = 0;
  std::vector<double> cos_deg, sin_deg;
  std::string csvPath;
  coupling::AngleUnit csvUnit = coupling::AngleUnit::Degrees;
  CsvSmoothing smoothing = CsvSmoothing::Fourier;
  int harmonics = 8;
  double cutoff_Hz = 1000;
};

struct FlappingCase {
  std::string sourcePath, name;
  Backend backend = Backend::Lbm;
  coupling::PitchMode mode = coupling::PitchMode::Passive;
  int periods = 4;
  int averageFirst = 0, averageLast = 0;  ///< periods averaged (1-based, inclusive)

  double density_kgm3 = 1.2, viscosity_m2s = 1.5e-5;

  std::string planform = "eristalis";  ///< built-in name or resolved path (.csv in mm, .stl, .obj)
  double planformUnit_m = 1e-3;        ///< length unit of CSV/STL/OBJ coordinates
  // the benchmark wing (MODEL.md §12)
  double mass_kg = coupling::kBenchmarkWingMass.mass_kg;
  double Jx_kgm2 = coupling::kBenchmarkWingMass.Jx_kgm2, Jy_kgm2 = coupling::kBenchmarkWingMass.Jy_kgm2;
  double Jz_kgm2 = coupling::kBenchmarkWingMass.Jz_kgm2, Jyz_kgm2 = coupling::kBenchmarkWingMass.Jyz_kgm2;
  double yc_m = coupling::kBenchmarkWingMass.yc_m, zc_m = coupling::kBenchmarkWingMass.zc_m;

  double frequency_Hz = coupling::BenchmarkKinematics{}.frequency_Hz;
  AngleSpec phi, theta;
  double thetaInitial_deg = coupling::BenchmarkKinematics{}.thetaInitial_deg, thetaRateInitial_deg_s = 0;
  double rampPeriods = 0;

  HingeType hingeType = HingeType::Linear;
  double kh_Nm_rad = 2.352e-6;
  double flexureE_Pa = 0, flexureWidth_m = 0, flexureThickness_m = 0, flexureLength_m = 0;
  std::vector<double> tableTheta_deg, tableMoment_Nm;
  double periodicEpsilon = 0, periodicPhase_deg = 0;

  coupling::PitchScheme scheme = coupling::PitchScheme::HeunFrozen;

  // LBM backend
  int cellsPerChord = 8;     ///< on the finest level
  int levels = 1;            ///< nested grid levels (1: one uniform grid)
  int levelMarginCells = 6;  ///< margin of each level around the next finer one, its own cells
  kernels::refinement::InterfaceScheme interface = kernels::refinement::InterfaceScheme::Rescaled;  ///< coarse-fine coupling
  CutAxis cutAxis = CutAxis::Auto;  ///< nested grids on several MPI ranks: the slab axis
  double maxLatticeSpeed = 0.1, marginChords = 2.5, spongeChords = 1.0, spongeStrength = 0.1;
  double plateEdgeBlend_cells = 1.0;  ///< plate outline smearing width (src/flow/MovingBodies.hpp), cells
  int sweptSpreadSteps = 16;          ///< steps the swept-node momentum is spread over
  kernels::CollisionKind collision = kernels::CollisionKind::Cumulant;
  Precision precision = Precision::Float;

  // quasi-steady backend
  int stepsPerPeriod = 2000, strips = 200;
  coupling::TranslationalForceModel forceModel = coupling::TranslationalForceModel::NormalForce;
  coupling::NormalCoefficientForm normalForm = coupling::NormalCoefficientForm::Projection;
  std::vector<double> clFit{0.225, 1.58, 2.13, 7.20}, cdFit{1.92, 1.55, 2.04, 9.82};
  double copSlope = 0.82, copOffset = 0.05, rotationalDragCoefficient = 0;  ///< 0: C_N(90 deg)
  bool rotationalDrag = true, addedMass = true, addedRotationalInertia = true;

  // output
  int rowsPerPeriod = 500;
  double vtkEveryPeriods = 0;          ///< 0: no flow fields
  std::vector<double> vtkPhases;       ///< phases t/T in [0,1) of every period (overrides vtkEveryPeriods)
  int vtkStride = 1;
  bool plots = true;
  /// Checkpoints (src/run/RunCheckpoint.hpp) every that many periods / minutes of wall time
  /// (0: off); with either on, also one at the end of the run.
  double checkpointEveryPeriods = 0, checkpointEveryMinutes = 0;

  static FlappingCase read(CaseReader& r, const std::string& sourcePath);
  /// The case with every value filled in, as TOML text.
  std::string resolvedToml() const;
};

}  // namespace wingbeat
