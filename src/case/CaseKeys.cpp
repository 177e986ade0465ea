// Implements: src/case/CaseKeys.hpp.
#include "src/case/CaseKeys.hpp"
#include <fmt/format.h>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <type_traits>

namespace wingbeat {
namespace {

using R = CaseRange;
using FC = FlappingCase;

const FlappingCase& defaults() {
  static const FlappingCase d;
  return d;
}

template <class E>
std::string choiceList() {
  std::string s;
  for (const auto& n : caseNames<E>()) {
    if (!s.empty()) s += '/';
    s += fmt::format("`\"{}\"`", n);
  }
  return s;
}

template <class T>
std::string typeOf() {
  if constexpr (std::is_enum_v<T>) return choiceList<T>();
  else if constexpr (std::is_same_v<T, bool>) return "bool";
  else if constexpr (std::is_same_v<T, int>) return "integer";
  else if constexpr (std::is_same_v<T, double>) return "number";
  else return "array of numbers";
}

template <class T>
std::string valueText(const T& v) {
  if constexpr (std::is_enum_v<T>) return fmt::format("`\"{}\"`", caseName(v));
  else if constexpr (std::is_same_v<T, bool>) return v ? "true" : "false";
  else if constexpr (std::is_same_v<T, int>) return std::to_string(v);
  else if constexpr (std::is_same_v<T, double>) return caseNumberText(v);
  else {
    std::string s;
    for (double x : v) {
      if (!s.empty()) s += ", ";
      s += caseNumberText(x);
    }
    return "[" + s + "]";
  }
}

template <class T>
T readValue(CaseReader& r, const CaseKey& k, const FlappingCase& c, const T& def) {
  const std::optional<T> d = k.required ? std::nullopt : std::optional<T>(def);
  if constexpr (std::is_enum_v<T>) return readChoice<T>(r, k.key, d);
  else if constexpr (std::is_same_v<T, bool>) return r.boolean(k.key, d);
  else if constexpr (std::is_same_v<T, int>)
    return int(r.integer(k.key, d ? std::optional<long long>(*d) : std::nullopt, k.rangeFor(c)));
  else if constexpr (std::is_same_v<T, double>) return r.number(k.key, d, k.rangeFor(c));
  else return r.numbers(k.key, d, k.rangeFor(c));
}

template <class T>
void writeValue(toml::table& t, const std::string& leaf, const T& v) {
  if constexpr (std::is_enum_v<T>) t.insert_or_assign(leaf, caseName(v));
  else if constexpr (std::is_same_v<T, std::vector<double>>) {
    toml::array a;
    for (double x : v) a.push_back(x);
    t.insert_or_assign(leaf, a);
  } else t.insert_or_assign(leaf, v);
}

/// A row only documenting a key that FlappingCase::read reads by hand.
CaseKey byHand(std::string key, std::string type, std::string def, CaseRange range, std::string unit, std::string doc) {
  CaseKey k;
  k.key = std::move(key);
  k.type = std::move(type);
  k.defaultText = std::move(def);
  k.range = range;
  k.unit = std::move(unit);
  k.doc = std::move(doc);
  return k;
}

/// value >= min, no maximum.
CaseRange atLeast(double min) {
  CaseRange r;
  r.min = min;
  return r;
}

/// A plain key bound to member `m`, whose initialiser in FlappingCase is the default.
template <class T>
CaseKey plain(std::string key, T FC::*m, CaseRange range, std::string unit, std::string doc) {
  CaseKey k = byHand(std::move(key), typeOf<T>(), valueText(defaults().*m), range, std::move(unit), std::move(doc));
  k.read = [m](const CaseKey& row, CaseReader& r, FC& c) { c.*m = readValue<T>(r, row, c, defaults().*m); };
  k.write = [m](const CaseKey& row, const FC& c, toml::table& t) { writeValue(t, row.leaf(), c.*m); };
  return k;
}

template <class E>
CaseKey choiceByHand(std::string key, E def, std::string doc) {
  return byHand(std::move(key), choiceList<E>(), valueText(def), R{}, "", std::move(doc));
}

/// Only for cases where `p` holds; `required`: no default there.
CaseKey when(CaseKey k, bool (*p)(const FC&), bool required = false) {
  k.applies = p;
  k.required = required;
  if (required) k.defaultText = "required";
  return k;
}

/// The range's maximum is the value of `key` (member `m`).
CaseKey upTo(CaseKey k, std::string key, int FC::*m) {
  k.upTo = std::move(key);
  k.upToMember = m;
  return k;
}

bool hasStiffness(const FC& c) { return c.hingeType == HingeType::Linear || c.hingeType == HingeType::Periodic; }
bool isFlexure(const FC& c) { return c.hingeType == HingeType::Flexure; }
bool isTable(const FC& c) { return c.hingeType == HingeType::Table; }
bool isPeriodic(const FC& c) { return c.hingeType == HingeType::Periodic; }

void caseAndFluidKeys(std::vector<CaseKey>& k) {
  k.push_back(byHand("case.kind", "string", "required", R{}, "", "`\"flapping\"`"));
  k.push_back(byHand("case.name", "plain name (no `/`, `..`)", "file stem", R{}, "",
                     "run name (default output folder `runs/<name>`)"));
  k.push_back(plain("case.backend", &FC::backend, R{}, "", "aerodynamic backend"));
  k.push_back(plain("case.mode", &FC::mode, R{}, "", "θ from [E6] / θ prescribed / no air"));
  k.push_back(plain("case.periods", &FC::periods, R{1.0, 1000.0}, "", "simulated flapping periods"));
  k.push_back(upTo(byHand("case.average_first_period", "integer", "last − 1 (≥ 1)", atLeast(1.0), "",
                          "first period averaged (1-based)"), "case.average_last_period", &FC::averageLast));
  k.push_back(upTo(byHand("case.average_last_period", "integer", "`case.periods`", atLeast(1.0), "",
                          "last period averaged (inclusive)"), "case.periods", &FC::periods));
  k.push_back(plain("fluid.density", &FC::density_kgm3, R{0.0, 2e4, true}, "kg/m³", "fluid density ρ"));
  k.push_back(plain("fluid.kinematic_viscosity", &FC::viscosity_m2s, R{0.0, 1.0, true}, "m²/s", "kinematic viscosity ν"));
}

void wingKeys(std::vector<CaseKey>& k) {
  k.push_back(byHand("wing.planform", "string", "`\"eristalis\"`", R{}, "",
                     "`eristalis`, `honeybee` (BENCHMARK_WING.md), or a `.csv` polygon (y, z), `.stl`/`.obj` flat mesh"));
  k.push_back(plain("wing.planform_unit", &FC::planformUnit_m, R{0.0, 1.0, true}, "m",
                    "metres per unit of the CSV/STL/OBJ coordinates"));
  k.push_back(plain("wing.mass", &FC::mass_kg, R{0.0, 1.0}, "kg", "wing mass m (MODEL.md §12)"));
  k.push_back(plain("wing.J_x", &FC::Jx_kgm2, R{0.0, 1.0, true}, "kg·m²", "moment of inertia about O in Fb, x"));
  k.push_back(plain("wing.J_y", &FC::Jy_kgm2, R{0.0, 1.0, true}, "kg·m²", "moment of inertia about O in Fb, y"));
  k.push_back(plain("wing.J_z", &FC::Jz_kgm2, R{0.0, 1.0, true}, "kg·m²", "moment of inertia about O in Fb, z"));
  k.push_back(plain("wing.J_yz", &FC::Jyz_kgm2, R{-1.0, 1.0}, "kg·m²",
                    "product of inertia; the (y, z) inertia must be positive definite (J_yz² < J_y J_z)"));
  k.push_back(plain("wing.center_of_mass_y", &FC::yc_m, R{-1.0, 1.0}, "m",
                    "y_c, within 1.1 × max(R, c_max) of O (for the sensor force [E9])"));
  k.push_back(plain("wing.center_of_mass_z", &FC::zc_m, R{-1.0, 1.0}, "m", "z_c, within 1.1 × max(R, c_max) of O"));
}

/// The kinematics.phi_* rows also give the ranges and CSV defaults of kinematics.theta_*.
void angleKeys(std::vector<CaseKey>& k) {
  const coupling::BenchmarkKinematics bk;
  const AngleSpec a;
  const double beta_deg = bk.phase_rad() * 180 / M_PI;
  k.push_back(choiceByHand("kinematics.phi_type", AngleForm::Sine, "form of φ(t)"));
  k.push_back(byHand("kinematics.phi_amplitude_deg", "number", caseNumberText(bk.phiAmplitude_deg), R{0.0, 180.0},
                     "deg", "sine/cosine: amplitude A of A sin(2πft + β) + mean"));
  k.push_back(byHand("kinematics.phi_phase_deg", "number", fmt::format("{:.6g}", beta_deg), R{-360.0, 360.0}, "deg",
                     "sine/cosine: phase β (default asin(φ(0)/Φ₀) of the benchmark)"));
  k.push_back(byHand("kinematics.phi_mean_deg", "number", "0", R{-180.0, 180.0}, "deg", "sine/cosine/fourier: mean"));
  k.push_back(byHand("kinematics.phi_cos_deg", "array of numbers", "required", R{}, "deg",
                     "fourier: a_k of harmonics 1, 2, … (mean + Σ a_k cos(2πkft) + b_k sin(2πkft))"));
  k.push_back(byHand("kinematics.phi_sin_deg", "array of numbers", "zeros", R{}, "deg",
                     "fourier: b_k, as many as `phi_cos_deg`"));
  k.push_back(byHand("kinematics.phi_csv", "path", "required", R{}, "", "csv: file of (t [s], angle) rows"));
  k.push_back(choiceByHand("kinematics.phi_csv_unit", a.csvUnit, "csv: unit of the angle column"));
  k.push_back(choiceByHand("kinematics.phi_smoothing", a.smoothing,
                           "csv: N-term Fourier fit or zero-phase 4th-order Butterworth low-pass, then differentiated"));
  k.push_back(byHand("kinematics.phi_harmonics", "integer", std::to_string(a.harmonics), R{1.0, 64.0}, "",
                     "csv, fourier smoothing: N"));
  k.push_back(byHand("kinematics.phi_cutoff", "number", caseNumberText(a.cutoff_Hz), R{0.0, 1e7, true}, "Hz",
                     "csv, low-pass: cut-off frequency, above `kinematics.frequency`"));
  k.push_back(byHand("kinematics.theta_*", "as `phi_*`",
                     fmt::format("cosine, {:.6g}, {:.6g}", bk.thetaAmplitude_rad() * 180 / M_PI, beta_deg), R{}, "deg",
                     "θ(t) in active mode (the same keys with `theta_`)"));
}

void kinematicsKeys(std::vector<CaseKey>& k) {
  k.push_back(plain("kinematics.frequency", &FC::frequency_Hz, R{0.0, 1e5, true}, "Hz", "flapping frequency f"));
  angleKeys(k);
  k.push_back(plain("kinematics.theta_initial_deg", &FC::thetaInitial_deg, R{-180.0, 180.0}, "deg",
                    "θ(0) (passive/vacuum)"));
  k.push_back(plain("kinematics.theta_rate_initial_deg_s", &FC::thetaRateInitial_deg_s, R{-1e7, 1e7}, "deg/s",
                    "θ̇(0)"));
  k.push_back(upTo(plain("kinematics.ramp_periods", &FC::rampPeriods, atLeast(0.0), "",
                         "blend φ (and θ) from rest over this many periods with a C² quintic smoothstep (average "
                         "only after the ramp)"), "case.periods", &FC::periods));
}

void hingeKeys(std::vector<CaseKey>& k) {
  k.push_back(plain("hinge.type", &FC::hingeType, R{}, "", "hinge model (MODEL.md §3)"));
  k.push_back(when(plain("hinge.k_h", &FC::kh_Nm_rad, R{0.0, 1e3, true}, "N·m/rad",
                         "linear: stiffness k_h; periodic: its mean"), hasStiffness));
  k.push_back(when(plain("hinge.youngs_modulus", &FC::flexureE_Pa, R{0.0, 1e13, true}, "Pa",
                         "flexure: E in k_h = E w τ³/(12 l) [E2]"), isFlexure, true));
  k.push_back(when(plain("hinge.width", &FC::flexureWidth_m, R{0.0, 1.0, true}, "m", "flexure: width w"), isFlexure,
                   true));
  k.push_back(when(plain("hinge.thickness", &FC::flexureThickness_m, R{0.0, 1.0, true}, "m", "flexure: thickness τ"),
                   isFlexure, true));
  k.push_back(when(plain("hinge.length", &FC::flexureLength_m, R{0.0, 1.0, true}, "m", "flexure: length l"),
                   isFlexure, true));
  k.push_back(when(plain("hinge.theta_deg", &FC::tableTheta_deg, R{-180.0, 180.0}, "deg",
                         "table: θ of the rows, strictly increasing and containing 0"), isTable, true));
  k.push_back(when(plain("hinge.moment", &FC::tableMoment_Nm, R{-1e3, 1e3}, "N·m",
                         "table: restoring moment M_h(θ) (−k_h θ for a linear hinge), monotone cubic; a rising M_h "
                         "(negative stiffness) is warned about"), isTable, true));
  k.push_back(when(plain("hinge.epsilon", &FC::periodicEpsilon, R{0.0, 1.0}, "",
                         "periodic: k_h(t) = k_h (1 + ε sin(2πft + phase))"), isPeriodic, true));
  k.push_back(when(plain("hinge.phase_deg", &FC::periodicPhase_deg, R{-360.0, 360.0}, "deg", "periodic: phase"),
                   isPeriodic));
  k.push_back(plain("pitch.scheme", &FC::scheme, R{}, "", "pitch integrator ([E16]; rk4 only without a stateful flow)"));
}

void lbmKeys(std::vector<CaseKey>& k) {
  k.push_back(plain("lbm.cells_per_chord", &FC::cellsPerChord, R{3.0, 256.0}, "",
                    "lattice cells per mean chord c̄ (on the finest level)"));
  k.push_back(plain("lbm.levels", &FC::levels, R{1.0, 6.0}, "",
                    "nested grid levels, each coarser one 2× in space and time; the finest encloses the swept "
                    "volume, level 0 reaches the far field (1: one uniform grid)"));
  k.push_back(plain("lbm.level_margin_cells", &FC::levelMarginCells, R{1.0, 64.0}, "cells",
                    "margin of each level around the swept volume / the next finer level, in that level's cells"));
  k.push_back(plain("lbm.interface", &FC::interface, R{}, "",
                    "coarse–fine coupling: `rescaled` (Dupuis & Chopard 2003 / Lagrava et al. 2012 non-equilibrium "
                    "rescaling) or `rohde` (Rohde et al. 2006 volumetric packets, mass conserved to round-off)"));
  k.push_back(plain("lbm.cut_axis", &FC::cutAxis, R{}, "",
                    "nested grids on several MPI ranks: the axis of the slabs, `y`, `z`, or `auto` (the one along "
                    "which the finest level is longer; the other if that one cannot be split); one uniform grid "
                    "is cut along z"));
  k.push_back(plain("lbm.max_lattice_speed", &FC::maxLatticeSpeed, R{0.0, 0.2, true}, "",
                    "lattice speed of the peak tip speed (sets Δt; tip Mach = √3 × this)"));
  k.push_back(plain("lbm.margin_chords", &FC::marginChords, R{0.5, 50.0}, "c̄",
                    "fluid beyond the swept volume (with levels > 1: the level-0 far field)"));
  k.push_back(plain("lbm.sponge_chords", &FC::spongeChords, R{0.0, 10.0}, "c̄",
                    "absorbing layer inside the margin, thinner than `lbm.margin_chords`"));
  k.push_back(plain("lbm.sponge_strength", &FC::spongeStrength, R{0.0, 1.0, true}, "", "σ_max of the absorbing layer"));
  k.push_back(plain("lbm.plate_edge_blend_cells", &FC::plateEdgeBlend_cells, R{0.0, 3.0}, "cells",
                    "width, in finest-level cells, over which the plate's outline is smeared (partial links); 0: "
                    "sharp edges"));
  k.push_back(plain("lbm.swept_spread_steps", &FC::sweptSpreadSteps, R{1.0, 64.0}, "steps",
                    "finest steps over which the momentum of nodes the plate sweeps across (or covers/uncovers) is "
                    "charged evenly; 1: charged at once"));
  k.push_back(plain("lbm.collision", &FC::collision, R{}, "", "collision operator"));
  k.push_back(plain("lbm.precision", &FC::precision, R{}, "", "storage precision"));
}

void quasiSteadyKeys(std::vector<CaseKey>& k) {
  k.push_back(plain("quasi_steady.steps_per_period", &FC::stepsPerPeriod, R{20.0, 1e7}, "", "time steps per period"));
  k.push_back(plain("quasi_steady.strips", &FC::strips, R{4.0, 1e5}, "", "blade elements"));
  k.push_back(plain("quasi_steady.force_model", &FC::forceModel, R{}, "", "translational force form"));
  k.push_back(plain("quasi_steady.normal_coefficient", &FC::normalForm, R{}, "",
                    "C_N = C_L cos α + C_D sin α, or √(C_L² + C_D²)"));
  k.push_back(plain("quasi_steady.lift_fit", &FC::clFit, R{-100.0, 100.0}, "",
                    "4 numbers: C_L = a + b sin(c α − d), α and d in degrees (Dickinson et al. 1999)"));
  k.push_back(plain("quasi_steady.drag_fit", &FC::cdFit, R{-100.0, 100.0}, "",
                    "4 numbers: C_D = a − b cos(c α − d), α and d in degrees (Dickinson et al. 1999)"));
  k.push_back(plain("quasi_steady.cop_slope", &FC::copSlope, R{0.0, 2.0}, "", "chordwise CoP ẑ = slope·α/π + offset"));
  k.push_back(plain("quasi_steady.cop_offset", &FC::copOffset, R{-1.0, 1.0}, "", "offset of the chordwise CoP"));
  k.push_back(plain("quasi_steady.rotational_drag", &FC::rotationalDrag, R{}, "", "rotational damping"));
  k.push_back(plain("quasi_steady.rotational_drag_coefficient", &FC::rotationalDragCoefficient, R{0.0, 100.0}, "",
                    "C_rd of the rotational damping (0: C_N(90°))"));
  k.push_back(plain("quasi_steady.added_mass", &FC::addedMass, R{}, "", "added mass of the plate normal to itself"));
  k.push_back(plain("quasi_steady.added_rotational_inertia", &FC::addedRotationalInertia, R{}, "",
                    "pure-rotation added inertia about mid-chord"));
}

void outputKeys(std::vector<CaseKey>& k) {
  k.push_back(plain("output.rows_per_period", &FC::rowsPerPeriod, R{1.0, 1e6}, "", "rows of timeseries.csv per period"));
  k.push_back(upTo(plain("output.vtk_every_periods", &FC::vtkEveryPeriods, atLeast(0.0), "",
                         "snapshot interval in periods (0: only at `output.vtk_phases`)"), "case.periods", &FC::periods));
  k.push_back(plain("output.vtk_phases", &FC::vtkPhases, R{0.0, 1.0, false, true}, "",
                    "flow snapshots at these phases t/T of every period (LBM)"));
  k.push_back(plain("output.vtk_stride", &FC::vtkStride, R{1.0, 64.0}, "", "write every n-th node"));
  k.push_back(plain("output.plots", &FC::plots, R{}, "", "PNG plots after the run"));
  k.push_back(plain("output.checkpoint_every_periods", &FC::checkpointEveryPeriods, R{0.0, 1000.0}, "",
                    "write `checkpoint.bin` every that many periods (0: off; fractions allowed); with either "
                    "checkpoint key on, also at the end of the run (see `--restart`)"));
  k.push_back(plain("output.checkpoint_every_minutes", &FC::checkpointEveryMinutes, R{0.0, 10080.0}, "min",
                    "also after every that many minutes of wall time (0: off)"));
  k.push_back(byHand("sweep.set", "array of strings", "—", R{}, "", "read by `wingbeat sweep` only"));
  k.push_back(byHand("sweep.jobs", "integer", "—", R{}, "", "read by `wingbeat sweep` only"));
}

}  // namespace

std::string caseNumberText(double v) {
  const double m = std::abs(v);
  if (m == 0 || (m >= 1e-4 && m < 1e5)) return fmt::format("{:.10g}", v);
  std::string s = fmt::format("{:.9e}", v);  // d.ddddddddde[+-]XX
  const auto e = s.find('e');
  std::string mant = s.substr(0, e), exp = s.substr(e + 1);
  while (mant.back() == '0') mant.pop_back();
  if (mant.back() == '.') mant.pop_back();
  const bool neg = exp[0] == '-';
  exp = exp.substr(1);
  while (exp.size() > 1 && exp[0] == '0') exp = exp.substr(1);
  return mant + "e" + (neg ? "-" : "") + exp;
}

std::string CaseKey::rangeText() const {
  if (!range.min && !range.max && upTo.empty()) return "";
  const std::string hi = !upTo.empty() ? "`" + upTo + "`" : range.max ? caseNumberText(*range.max) : "";
  if (range.min && !hi.empty())
    return fmt::format("{}{}, {}{}", range.minExclusive ? "(" : "[", caseNumberText(*range.min), hi,
                       range.maxExclusive ? ")" : "]");
  if (range.min) return (range.minExclusive ? "> " : "≥ ") + caseNumberText(*range.min);
  return (range.maxExclusive ? "< " : "≤ ") + hi;
}

CaseRange CaseKey::rangeFor(const FlappingCase& c) const {
  CaseRange r = range;
  if (upToMember) r.max = double(c.*upToMember);
  return r;
}

const std::vector<CaseKey>& flappingCaseKeys() {
  static const std::vector<CaseKey> keys = [] {
    std::vector<CaseKey> k;
    caseAndFluidKeys(k);
    wingKeys(k);
    kinematicsKeys(k);
    hingeKeys(k);
    lbmKeys(k);
    quasiSteadyKeys(k);
    outputKeys(k);
    return k;
  }();
  return keys;
}

const CaseKey& flappingCaseKey(std::string_view key) {
  for (const auto& k : flappingCaseKeys())
    if (k.key == key) return k;
  throw std::out_of_range("no row '" + std::string(key) + "' in the flapping case-key table");
}

void readPlainKeys(CaseReader& r, FlappingCase& c, std::string_view section) {
  for (const auto& k : flappingCaseKeys())
    if (k.read && k.section() == section && (!k.applies || k.applies(c))) k.read(k, r, c);
}

void writePlainKeys(const FlappingCase& c, toml::table& root) {
  for (const auto& k : flappingCaseKeys()) {
    if (!k.write || (k.applies && !k.applies(c))) continue;
    auto* t = root.insert(k.section(), toml::table{}).first->second.as_table();
    k.write(k, c, *t);
  }
}

}  // namespace wingbeat
