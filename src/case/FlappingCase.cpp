// Implements: src/case/FlappingCase.hpp.
#include "src/case/FlappingCase.hpp"
#include <filesystem>
#include <fmt/format.h>
#include <sstream>
#include <toml++/toml.h>
#include "geometry/ChordLaw.hpp"
#include "src/case/CaseKeys.hpp"
#include "src/run/RunDirectory.hpp"

namespace wingbeat {
namespace {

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

/// Range of an angle key: the kinematics.phi_* rows of the key table, which theta_* share.
CaseRange angleRange(const std::string& leaf) { return flappingCaseKey("kinematics.phi_" + leaf).range; }

/// One angle history (keys depend on <prefix>_type); the CSV defaults are AngleSpec's.
AngleSpec readAngle(CaseReader& r, const std::string& prefix, AngleForm defType, double defAmp_deg,
                    double defPhase_deg, const FlappingCase& c) {
  AngleSpec a;
  a.type = readChoice<AngleForm>(r, prefix + "_type", defType);
  if (a.type == AngleForm::Sine || a.type == AngleForm::Cosine) {
    a.amplitude_deg = r.number(prefix + "_amplitude_deg", defAmp_deg, angleRange("amplitude_deg"));
    a.phase_deg = r.number(prefix + "_phase_deg", defPhase_deg, angleRange("phase_deg"));
    a.mean_deg = r.number(prefix + "_mean_deg", 0.0, angleRange("mean_deg"));
  } else if (a.type == AngleForm::Fourier) {
    a.mean_deg = r.number(prefix + "_mean_deg", 0.0, angleRange("mean_deg"));
    a.cos_deg = r.numbers(prefix + "_cos_deg", std::nullopt);
    a.sin_deg = r.numbers(prefix + "_sin_deg", std::vector<double>(a.cos_deg.size(), 0.0));
    if (a.cos_deg.size() != a.sin_deg.size() || a.cos_deg.empty())
      throw CaseError(fmt::format("{}: {}_cos_deg and {}_sin_deg must be non-empty arrays of equal length "
                                  "(harmonics 1, 2, ...)", r.name(), prefix, prefix));
  } else {
    a.csvPath = resolvePath(r.string(prefix + "_csv", std::nullopt), c.sourcePath);
    requireFile(r, prefix + "_csv", a.csvPath, "a CSV file of (t [s], angle) rows");
    a.csvUnit = readChoice<coupling::AngleUnit>(r, prefix + "_csv_unit", a.csvUnit);
    a.smoothing = readChoice<CsvSmoothing>(r, prefix + "_smoothing", a.smoothing);
    a.harmonics = int(r.integer(prefix + "_harmonics", a.harmonics, angleRange("harmonics")));
    a.cutoff_Hz = r.number(prefix + "_cutoff", a.cutoff_Hz, angleRange("cutoff"));
    if (a.smoothing == CsvSmoothing::LowPass && a.cutoff_Hz <= c.frequency_Hz)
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

/// case.kind, case.name (default: the file stem; a plain folder name), the plain [case] keys,
/// the averaged periods (their defaults and ranges follow case.periods) and the [sweep] table.
void readRunKeys(CaseReader& r, FlappingCase& c) {
  (void)r.string("case.kind", std::nullopt, {"flapping"});
  c.name = r.string("case.name", std::filesystem::path(c.sourcePath).stem().string());
  checkPlainName(c.name, r.name());
  readPlainKeys(r, c, "case");
  const CaseKey& last = flappingCaseKey("case.average_last_period");
  c.averageLast = int(r.integer(last.key, c.periods, last.rangeFor(c)));
  const CaseKey& first = flappingCaseKey("case.average_first_period");
  c.averageFirst = int(r.integer(first.key, std::max(1, c.averageLast - 1), first.rangeFor(c)));
  r.ignore("sweep");
}

/// wing.planform: a built-in name, else a file resolved against the case file's folder.
void readPlanform(CaseReader& r, FlappingCase& c) {
  const std::string pf = r.string("wing.planform", c.planform);
  c.planform = isBuiltInPlanform(pf) ? pf : resolvePath(pf, c.sourcePath);
  if (!isBuiltInPlanform(pf))
    requireFile(r, "wing.planform", c.planform, "a built-in planform (eristalis, honeybee) or a .csv/.stl/.obj file");
}

/// The plain [kinematics] keys, then phi(t) and, in active mode, theta(t) (benchmark defaults).
void readKinematics(CaseReader& r, FlappingCase& c) {
  readPlainKeys(r, c, "kinematics");
  const coupling::BenchmarkKinematics bk;
  const double beta_deg = bk.phase_rad() * 180 / M_PI;
  c.phi = readAngle(r, "kinematics.phi", AngleForm::Sine, bk.phiAmplitude_deg, beta_deg, c);
  if (c.mode == coupling::PitchMode::Active)
    c.theta = readAngle(r, "kinematics.theta", AngleForm::Cosine, bk.thetaAmplitude_rad() * 180 / M_PI, beta_deg, c);
}

/// The checks that tie keys together; each message names the keys.
void checkAcrossKeys(const CaseReader& r, const FlappingCase& c) {
  if (c.hingeType == HingeType::Table &&
      (c.tableTheta_deg.size() != c.tableMoment_Nm.size() || c.tableTheta_deg.size() < 2))
    throw CaseError(fmt::format("{}: hinge.theta_deg and hinge.moment must have equal length >= 2", r.name()));
  if (c.spongeChords >= c.marginChords)
    throw CaseError(fmt::format("{}: lbm.sponge_chords = {} must be smaller than lbm.margin_chords = {}", r.name(),
                                c.spongeChords, c.marginChords));
  if (c.clFit.size() != 4 || c.cdFit.size() != 4)
    throw CaseError(fmt::format("{}: quasi_steady.lift_fit / drag_fit need 4 numbers each", r.name()));
  if (c.scheme == coupling::PitchScheme::Rk4 && c.mode == coupling::PitchMode::Passive && c.backend == Backend::Lbm)
    throw CaseError(fmt::format("{}: pitch.scheme = \"rk4\" needs the loads at trial states, which the LBM cannot "
                                "give; use heun-frozen or predictor-corrector", r.name()));
}

}  // namespace

// The plain keys come from the key table (CaseKeys.hpp). By hand: case.kind and case.name, the
// averaged periods (defaults follow case.periods), wing.planform (a name or a path), the angle
// histories (their keys depend on *_type) and the checks across keys.
FlappingCase FlappingCase::read(CaseReader& r, const std::string& sourcePath) {
  FlappingCase c;
  c.sourcePath = sourcePath;
  readRunKeys(r, c);
  readPlainKeys(r, c, "fluid");
  readPlanform(r, c);
  readPlainKeys(r, c, "wing");
  readKinematics(r, c);
  for (const char* section : {"hinge", "pitch", "lbm", "quasi_steady", "output"}) readPlainKeys(r, c, section);
  checkAcrossKeys(r, c);
  return c;
}

std::string FlappingCase::resolvedToml() const {
  toml::table root;
  writePlainKeys(*this, root);
  auto& cs = *root["case"].as_table();
  cs.insert_or_assign("kind", "flapping");
  cs.insert_or_assign("name", name);
  cs.insert_or_assign("average_first_period", averageFirst);
  cs.insert_or_assign("average_last_period", averageLast);
  root["wing"].as_table()->insert_or_assign("planform", planform);
  auto& k = *root["kinematics"].as_table();
  writeAngle(k, "phi", phi);
  if (mode == coupling::PitchMode::Active) writeAngle(k, "theta", theta);
  std::ostringstream s;
  s << "# wingbeat resolved case (every default filled in); SI units, angles in degrees (_deg)\n" << root << "\n";
  return s.str();
}

}  // namespace wingbeat
