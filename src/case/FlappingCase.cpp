// Implements: src/case/FlappingCase.hpp.
#include "src/case/FlappingCase.hpp"
#include <filesystem>
#include <fmt/format.h>
#include <sstream>
#include <toml++/toml.h>
#include "coupling/kinematics/BenchmarkKinematics.hpp"
#include "coupling/pitch/MassProperties.hpp"
#include "geometry/ChordLaw.hpp"
#include "src/run/RunDirectory.hpp"

namespace wingbeat {
namespace {

using R = CaseRange;

std::string resolvePath(const std::string& p, const std::string& sourcePath) {
  namespace fs = std::filesystem;
  if (p.empty() || fs::path(p).is_absolute()) return p;
  return (fs::absolute(fs::path(sourcePath)).parent_path() / p).lexically_normal().string();
}

/// Throws unless `path` names a readable regular file (a folder is refused by name).
void requireFile(const CaseReader& r, const std::string& key, const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw CaseError(fmt::format("{}: key '{}' = '{}' is a folder; give {}", r.name(), key, path, what));
  if (!fs::is_regular_file(path, ec))
    throw CaseError(fmt::format("{}: key '{}': file '{}' not found; give {}", r.name(), key, path, what));
}

bool isBuiltInPlanform(const std::string& p) {
  for (const auto& n : geometry::ChordLaw::names())
    if (n == p) return true;
  return false;
}

AngleSpec readAngle(CaseReader& r, const std::string& prefix, AngleForm defType, double defAmp_deg,
                    double defPhase_deg, const std::string& sourcePath, double frequency_Hz) {
  AngleSpec a;
  a.type = readChoice<AngleForm>(r, prefix + "_type", defType);
  if (a.type == AngleForm::Sine || a.type == AngleForm::Cosine) {
    a.amplitude_deg = r.number(prefix + "_amplitude_deg", defAmp_deg, R{0.0, 180.0});
    a.phase_deg = r.number(prefix + "_phase_deg", defPhase_deg, R{-360.0, 360.0});
    a.mean_deg = r.number(prefix + "_mean_deg", 0.0, R{-180.0, 180.0});
  } else if (a.type == AngleForm::Fourier) {
    a.mean_deg = r.number(prefix + "_mean_deg", 0.0, R{-180.0, 180.0});
    a.cos_deg = r.numbers(prefix + "_cos_deg", std::nullopt);
    a.sin_deg = r.numbers(prefix + "_sin_deg", std::vector<double>(a.cos_deg.size(), 0.0));
    if (a.cos_deg.size() != a.sin_deg.size() || a.cos_deg.empty())
      throw CaseError(fmt::format("{}: {}_cos_deg and {}_sin_deg must be non-empty arrays of equal length "
                                  "(harmonics 1, 2, ...)", r.name(), prefix, prefix));
  } else {
    a.csvPath = resolvePath(r.string(prefix + "_csv", std::nullopt), sourcePath);
    requireFile(r, prefix + "_csv", a.csvPath, "a CSV file of (t [s], angle) rows");
    a.csvUnit = readChoice<coupling::AngleUnit>(r, prefix + "_csv_unit", coupling::AngleUnit::Degrees);
    a.smoothing = readChoice<CsvSmoothing>(r, prefix + "_smoothing", CsvSmoothing::Fourier);
    a.harmonics = int(r.integer(prefix + "_harmonics", 8, R{1, 64}));
    a.cutoff_Hz = r.number(prefix + "_cutoff", 1000.0, R{0.0, 1e7, true});
    if (a.smoothing == CsvSmoothing::LowPass && a.cutoff_Hz <= frequency_Hz)
      throw CaseError(fmt::format("{}: {}_cutoff = {} Hz must exceed the flapping frequency", r.name(), prefix,
                                  a.cutoff_Hz));
  }
  return a;
}

void writeAngle(toml::table& t, const std::string& prefix, const AngleSpec& a) {
  t.insert_or_assign(prefix + "_type", caseName(a.type));
  if (a.type == AngleForm::Sine || a.type == AngleForm::Cosine) {
    t.insert_or_assign(prefix + "_amplitude_deg", a.amplitude_deg);
    t.insert_or_assign(prefix + "_phase_deg", a.phase_deg);
    t.insert_or_assign(prefix + "_mean_deg", a.mean_deg);
  } else if (a.type == AngleForm::Fourier) {
    t.insert_or_assign(prefix + "_mean_deg", a.mean_deg);
    toml::array c, s;
    for (double v : a.cos_deg) c.push_back(v);
    for (double v : a.sin_deg) s.push_back(v);
    t.insert_or_assign(prefix + "_cos_deg", c);
    t.insert_or_assign(prefix + "_sin_deg", s);
  } else {
    t.insert_or_assign(prefix + "_csv", a.csvPath);
    t.insert_or_assign(prefix + "_csv_unit", caseName(a.csvUnit));
    t.insert_or_assign(prefix + "_smoothing", caseName(a.smoothing));
    t.insert_or_assign(prefix + "_harmonics", a.harmonics);
    t.insert_or_assign(prefix + "_cutoff", a.cutoff_Hz);
  }
}

toml::array array(const std::vector<double>& v) {
  toml::array a;
  for (double x : v) a.push_back(x);
  return a;
}

}  // namespace

FlappingCase FlappingCase::read(CaseReader& r, const std::string& sourcePath) {
  FlappingCase c;
  c.sourcePath = sourcePath;
  (void)r.string("case.kind", std::nullopt, {"flapping"});
  c.name = r.string("case.name", std::filesystem::path(sourcePath).stem().string());
  checkPlainName(c.name, r.name());
  c.backend = readChoice<Backend>(r, "case.backend", Backend::Lbm);
  c.mode = readChoice<coupling::PitchMode>(r, "case.mode", coupling::PitchMode::Passive);
  c.periods = int(r.integer("case.periods", 4, R{1, 1000}));
  c.averageLast = int(r.integer("case.average_last_period", c.periods, R{1, double(c.periods)}));
  c.averageFirst = int(r.integer("case.average_first_period", std::max(1, c.averageLast - 1), R{1, double(c.averageLast)}));
  r.ignore("sweep");

  c.density_kgm3 = r.number("fluid.density", 1.2, R{0.0, 2e4, true});
  c.viscosity_m2s = r.number("fluid.kinematic_viscosity", 1.5e-5, R{0.0, 1.0, true});

  const auto& bm = coupling::kBenchmarkWingMass;
  const std::string pf = r.string("wing.planform", "eristalis");
  c.planform = isBuiltInPlanform(pf) ? pf : resolvePath(pf, sourcePath);
  if (!isBuiltInPlanform(pf))
    requireFile(r, "wing.planform", c.planform, "a built-in planform (eristalis, honeybee) or a .csv/.stl/.obj file");
  c.planformUnit_m = r.number("wing.planform_unit", 1e-3, R{0.0, 1.0, true});
  c.mass_kg = r.number("wing.mass", bm.mass_kg, R{0.0, 1.0});
  c.Jx_kgm2 = r.number("wing.J_x", bm.Jx_kgm2, R{0.0, 1.0, true});
  c.Jy_kgm2 = r.number("wing.J_y", bm.Jy_kgm2, R{0.0, 1.0, true});
  c.Jz_kgm2 = r.number("wing.J_z", bm.Jz_kgm2, R{0.0, 1.0, true});
  c.Jyz_kgm2 = r.number("wing.J_yz", bm.Jyz_kgm2, R{-1.0, 1.0});
  c.yc_m = r.number("wing.center_of_mass_y", bm.yc_m, R{-1.0, 1.0});
  c.zc_m = r.number("wing.center_of_mass_z", bm.zc_m, R{-1.0, 1.0});

  c.frequency_Hz = r.number("kinematics.frequency", 100.0, R{0.0, 1e5, true});
  coupling::BenchmarkKinematics bk;
  const double beta_deg = bk.phase_rad() * 180 / M_PI;
  c.phi = readAngle(r, "kinematics.phi", AngleForm::Sine, bk.phiAmplitude_deg, beta_deg, sourcePath, c.frequency_Hz);
  c.thetaInitial_deg = r.number("kinematics.theta_initial_deg", bk.thetaInitial_deg, R{-180.0, 180.0});
  c.thetaRateInitial_deg_s = r.number("kinematics.theta_rate_initial_deg_s", 0.0, R{-1e7, 1e7});
  if (c.mode == coupling::PitchMode::Active)
    c.theta = readAngle(r, "kinematics.theta", AngleForm::Cosine, bk.thetaAmplitude_rad() * 180 / M_PI, beta_deg, sourcePath,
                        c.frequency_Hz);
  c.rampPeriods = r.number("kinematics.ramp_periods", 0.0, R{0.0, double(c.periods)});

  c.hingeType = readChoice<HingeType>(r, "hinge.type", HingeType::Linear);
  if (c.hingeType == HingeType::Linear || c.hingeType == HingeType::Periodic) c.kh_Nm_rad = r.number("hinge.k_h", 2.352e-6, R{0.0, 1e3, true});
  if (c.hingeType == HingeType::Flexure) {
    c.flexureE_Pa = r.number("hinge.youngs_modulus", std::nullopt, R{0.0, 1e13, true});
    c.flexureWidth_m = r.number("hinge.width", std::nullopt, R{0.0, 1.0, true});
    c.flexureThickness_m = r.number("hinge.thickness", std::nullopt, R{0.0, 1.0, true});
    c.flexureLength_m = r.number("hinge.length", std::nullopt, R{0.0, 1.0, true});
  }
  if (c.hingeType == HingeType::Table) {
    c.tableTheta_deg = r.numbers("hinge.theta_deg", std::nullopt, R{-180.0, 180.0});
    c.tableMoment_Nm = r.numbers("hinge.moment", std::nullopt, R{-1e3, 1e3});
    if (c.tableTheta_deg.size() != c.tableMoment_Nm.size() || c.tableTheta_deg.size() < 2)
      throw CaseError(fmt::format("{}: hinge.theta_deg and hinge.moment must have equal length >= 2", r.name()));
  }
  if (c.hingeType == HingeType::Periodic) {
    c.periodicEpsilon = r.number("hinge.epsilon", std::nullopt, R{0.0, 1.0, false});
    c.periodicPhase_deg = r.number("hinge.phase_deg", 0.0, R{-360.0, 360.0});
  }

  c.scheme = readChoice<coupling::PitchScheme>(r, "pitch.scheme", coupling::PitchScheme::HeunFrozen);

  c.cellsPerChord = int(r.integer("lbm.cells_per_chord", 8, R{3, 256}));
  c.levels = int(r.integer("lbm.levels", 1, R{1, 6}));
  c.levelMarginCells = int(r.integer("lbm.level_margin_cells", 6, R{1, 64}));
  c.interface = readChoice<kernels::refinement::InterfaceScheme>(r, "lbm.interface",
                                                                 kernels::refinement::InterfaceScheme::Rescaled);
  c.maxLatticeSpeed = r.number("lbm.max_lattice_speed", 0.1, R{0.0, 0.2, true});
  c.marginChords = r.number("lbm.margin_chords", 2.5, R{0.5, 50.0});
  c.spongeChords = r.number("lbm.sponge_chords", 1.0, R{0.0, 10.0});
  if (c.spongeChords >= c.marginChords)
    throw CaseError(fmt::format("{}: lbm.sponge_chords = {} must be smaller than lbm.margin_chords = {}", r.name(),
                                c.spongeChords, c.marginChords));
  c.spongeStrength = r.number("lbm.sponge_strength", 0.1, R{0.0, 1.0, true});
  c.collision = readChoice<kernels::CollisionKind>(r, "lbm.collision", kernels::CollisionKind::Cumulant);
  c.precision = readChoice<Precision>(r, "lbm.precision", Precision::Float);

  c.stepsPerPeriod = int(r.integer("quasi_steady.steps_per_period", 2000, R{20, 10000000}));
  c.strips = int(r.integer("quasi_steady.strips", 200, R{4, 100000}));
  c.forceModel = readChoice<coupling::TranslationalForceModel>(r, "quasi_steady.force_model",
                                                               coupling::TranslationalForceModel::NormalForce);
  c.normalForm = readChoice<coupling::NormalCoefficientForm>(r, "quasi_steady.normal_coefficient",
                                                             coupling::NormalCoefficientForm::Projection);
  c.clFit = r.numbers("quasi_steady.lift_fit", c.clFit, R{-100.0, 100.0});
  c.cdFit = r.numbers("quasi_steady.drag_fit", c.cdFit, R{-100.0, 100.0});
  if (c.clFit.size() != 4 || c.cdFit.size() != 4)
    throw CaseError(fmt::format("{}: quasi_steady.lift_fit / drag_fit need 4 numbers each", r.name()));
  c.copSlope = r.number("quasi_steady.cop_slope", 0.82, R{0.0, 2.0});
  c.copOffset = r.number("quasi_steady.cop_offset", 0.05, R{-1.0, 1.0});
  c.rotationalDrag = r.boolean("quasi_steady.rotational_drag", true);
  c.rotationalDragCoefficient = r.number("quasi_steady.rotational_drag_coefficient", 0.0, R{0.0, 100.0});
  c.addedMass = r.boolean("quasi_steady.added_mass", true);
  c.addedRotationalInertia = r.boolean("quasi_steady.added_rotational_inertia", true);

  c.rowsPerPeriod = int(r.integer("output.rows_per_period", 500, R{1, 1000000}));
  c.vtkEveryPeriods = r.number("output.vtk_every_periods", 0.0, R{0.0, double(c.periods)});
  c.vtkPhases = r.numbers("output.vtk_phases", std::vector<double>{}, R{0.0, 1.0, false, true});
  c.vtkStride = int(r.integer("output.vtk_stride", 1, R{1, 64}));
  c.plots = r.boolean("output.plots", true);
  c.checkpointEveryPeriods = r.number("output.checkpoint_every_periods", 0.0, R{0.0, 1000.0});
  c.checkpointEveryMinutes = r.number("output.checkpoint_every_minutes", 0.0, R{0.0, 10080.0});
  if (c.scheme == coupling::PitchScheme::Rk4 && c.mode == coupling::PitchMode::Passive && c.backend == Backend::Lbm)
    throw CaseError(fmt::format("{}: pitch.scheme = \"rk4\" needs the loads at trial states, which the LBM cannot "
                                "give; use heun-frozen or predictor-corrector", r.name()));
  return c;
}

std::string FlappingCase::resolvedToml() const {
  toml::table root;
  auto& cs = *root.insert_or_assign("case", toml::table{}).first->second.as_table();
  cs.insert_or_assign("kind", "flapping");
  cs.insert_or_assign("name", name);
  cs.insert_or_assign("backend", caseName(backend));
  cs.insert_or_assign("mode", caseName(mode));
  cs.insert_or_assign("periods", periods);
  cs.insert_or_assign("average_first_period", averageFirst);
  cs.insert_or_assign("average_last_period", averageLast);
  auto& fl = *root.insert_or_assign("fluid", toml::table{}).first->second.as_table();
  fl.insert_or_assign("density", density_kgm3);
  fl.insert_or_assign("kinematic_viscosity", viscosity_m2s);
  auto& w = *root.insert_or_assign("wing", toml::table{}).first->second.as_table();
  w.insert_or_assign("planform", planform);
  w.insert_or_assign("planform_unit", planformUnit_m);
  w.insert_or_assign("mass", mass_kg);
  w.insert_or_assign("J_x", Jx_kgm2);
  w.insert_or_assign("J_y", Jy_kgm2);
  w.insert_or_assign("J_z", Jz_kgm2);
  w.insert_or_assign("J_yz", Jyz_kgm2);
  w.insert_or_assign("center_of_mass_y", yc_m);
  w.insert_or_assign("center_of_mass_z", zc_m);
  auto& k = *root.insert_or_assign("kinematics", toml::table{}).first->second.as_table();
  k.insert_or_assign("frequency", frequency_Hz);
  writeAngle(k, "phi", phi);
  if (mode == coupling::PitchMode::Active) writeAngle(k, "theta", theta);
  k.insert_or_assign("theta_initial_deg", thetaInitial_deg);
  k.insert_or_assign("theta_rate_initial_deg_s", thetaRateInitial_deg_s);
  k.insert_or_assign("ramp_periods", rampPeriods);
  auto& h = *root.insert_or_assign("hinge", toml::table{}).first->second.as_table();
  h.insert_or_assign("type", caseName(hingeType));
  if (hingeType == HingeType::Linear || hingeType == HingeType::Periodic) h.insert_or_assign("k_h", kh_Nm_rad);
  if (hingeType == HingeType::Flexure) {
    h.insert_or_assign("youngs_modulus", flexureE_Pa);
    h.insert_or_assign("width", flexureWidth_m);
    h.insert_or_assign("thickness", flexureThickness_m);
    h.insert_or_assign("length", flexureLength_m);
  }
  if (hingeType == HingeType::Table) {
    h.insert_or_assign("theta_deg", array(tableTheta_deg));
    h.insert_or_assign("moment", array(tableMoment_Nm));
  }
  if (hingeType == HingeType::Periodic) {
    h.insert_or_assign("epsilon", periodicEpsilon);
    h.insert_or_assign("phase_deg", periodicPhase_deg);
  }
  auto& p = *root.insert_or_assign("pitch", toml::table{}).first->second.as_table();
  p.insert_or_assign("scheme", caseName(scheme));
  auto& l = *root.insert_or_assign("lbm", toml::table{}).first->second.as_table();
  l.insert_or_assign("cells_per_chord", cellsPerChord);
  l.insert_or_assign("levels", levels);
  l.insert_or_assign("level_margin_cells", levelMarginCells);
  l.insert_or_assign("interface", caseName(interface));
  l.insert_or_assign("max_lattice_speed", maxLatticeSpeed);
  l.insert_or_assign("margin_chords", marginChords);
  l.insert_or_assign("sponge_chords", spongeChords);
  l.insert_or_assign("sponge_strength", spongeStrength);
  l.insert_or_assign("collision", caseName(collision));
  l.insert_or_assign("precision", caseName(precision));
  auto& q = *root.insert_or_assign("quasi_steady", toml::table{}).first->second.as_table();
  q.insert_or_assign("steps_per_period", stepsPerPeriod);
  q.insert_or_assign("strips", strips);
  q.insert_or_assign("force_model", caseName(forceModel));
  q.insert_or_assign("normal_coefficient", caseName(normalForm));
  q.insert_or_assign("lift_fit", array(clFit));
  q.insert_or_assign("drag_fit", array(cdFit));
  q.insert_or_assign("cop_slope", copSlope);
  q.insert_or_assign("cop_offset", copOffset);
  q.insert_or_assign("rotational_drag", rotationalDrag);
  q.insert_or_assign("rotational_drag_coefficient", rotationalDragCoefficient);
  q.insert_or_assign("added_mass", addedMass);
  q.insert_or_assign("added_rotational_inertia", addedRotationalInertia);
  auto& o = *root.insert_or_assign("output", toml::table{}).first->second.as_table();
  o.insert_or_assign("rows_per_period", rowsPerPeriod);
  o.insert_or_assign("vtk_every_periods", vtkEveryPeriods);
  o.insert_or_assign("vtk_phases", array(vtkPhases));
  o.insert_or_assign("vtk_stride", vtkStride);
  o.insert_or_assign("plots", plots);
  o.insert_or_assign("checkpoint_every_periods", checkpointEveryPeriods);
  o.insert_or_assign("checkpoint_every_minutes", checkpointEveryMinutes);
  std::ostringstream s;
  s << "# wingbeat resolved case (every default filled in); SI units, angles in degrees (_deg)\n" << root << "\n";
  return s.str();
}

}  // namespace wingbeat
