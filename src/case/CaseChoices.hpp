// Implements: the string choices of the case files as scoped enums, parsed once by the case
// reader: each enum's values in the order the case-file reference lists them, and one name
// function per enum (caseName) used for the resolved case, the JSON outputs and messages. Where
// the solver already names an enum (collision operator, precision, refinement interface, pitch
// scheme and mode) the names come from there; the others are named here.
// Test: tests/src/test_CaseChoices.cpp
#pragma once
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>
#include "coupling/aero/QuasiSteadyParams.hpp"
#include "coupling/kinematics/SampledSignal.hpp"
#include "coupling/pitch/PitchScheme.hpp"
#include "kernels/collision/Registry.hpp"
#include "kernels/refinement/InterfaceScheme.hpp"
#include "src/case/CaseReader.hpp"
#include "src/flow/Precision.hpp"

namespace wingbeat {

/// case.backend: the aerodynamic backend.
enum class Backend { Lbm, QuasiSteady };
/// hinge.type: the hinge model (MODEL.md §3).
enum class HingeType { Linear, Flexure, Table, Periodic };
/// kinematics.*_type: the form of a prescribed angle history.
enum class AngleForm { Sine, Cosine, Fourier, Csv };
/// kinematics.*_smoothing: how sampled (CSV) angles are smoothed before differentiation.
enum class CsvSmoothing { Fourier, LowPass };

/// lbm.cut_axis: the axis along which nested grids are cut into slabs over MPI ranks.
enum class CutAxis { Auto, Y, Z };

/// Values of a choice enum E in the case-file order, and their names.
template <class E>
struct CaseChoice;

template <>
struct CaseChoice<Backend> {
  static constexpr std::array values{Backend::Lbm, Backend::QuasiSteady};
  static std::string name(Backend b) { return b == Backend::Lbm ? "lbm" : "quasi-steady"; }
};

template <>
struct CaseChoice<coupling::PitchMode> {
  static constexpr std::array values{coupling::PitchMode::Passive, coupling::PitchMode::Active,
                                     coupling::PitchMode::Vacuum};
  static std::string name(coupling::PitchMode m) { return coupling::toString(m); }
};

template <>
struct CaseChoice<coupling::PitchScheme> {
  static constexpr std::array values{coupling::PitchScheme::HeunFrozen, coupling::PitchScheme::PredictorCorrector,
                                     coupling::PitchScheme::Rk4};
  static std::string name(coupling::PitchScheme s) { return coupling::toString(s); }
};

template <>
struct CaseChoice<HingeType> {
  static constexpr std::array values{HingeType::Linear, HingeType::Flexure, HingeType::Table, HingeType::Periodic};
  static std::string name(HingeType h) {
    constexpr std::array<const char*, 4> n{"linear", "flexure", "table", "periodic"};
    return n[std::size_t(h)];
  }
};

template <>
struct CaseChoice<AngleForm> {
  static constexpr std::array values{AngleForm::Sine, AngleForm::Cosine, AngleForm::Fourier, AngleForm::Csv};
  static std::string name(AngleForm a) {
    constexpr std::array<const char*, 4> n{"sine", "cosine", "fourier", "csv"};
    return n[std::size_t(a)];
  }
};

template <>
struct CaseChoice<coupling::AngleUnit> {
  static constexpr std::array values{coupling::AngleUnit::Degrees, coupling::AngleUnit::Radians};
  static std::string name(coupling::AngleUnit u) { return u == coupling::AngleUnit::Degrees ? "deg" : "rad"; }
};

template <>
struct CaseChoice<CsvSmoothing> {
  static constexpr std::array values{CsvSmoothing::Fourier, CsvSmoothing::LowPass};
  static std::string name(CsvSmoothing s) { return s == CsvSmoothing::Fourier ? "fourier" : "lowpass"; }
};

template <>
struct CaseChoice<CutAxis> {
  static constexpr std::array values{CutAxis::Auto, CutAxis::Y, CutAxis::Z};
  static std::string name(CutAxis a) { return a == CutAxis::Auto ? "auto" : a == CutAxis::Y ? "y" : "z"; }
};

template <>
struct CaseChoice<kernels::refinement::InterfaceScheme> {
  static constexpr std::array values{kernels::refinement::InterfaceScheme::Rescaled,
                                     kernels::refinement::InterfaceScheme::Rohde};
  static std::string name(kernels::refinement::InterfaceScheme s) { return kernels::refinement::interfaceName(s); }
};

template <>
struct CaseChoice<kernels::CollisionKind> {
  static constexpr std::array values{kernels::CollisionKind::Cumulant, kernels::CollisionKind::Bgk};
  static std::string name(kernels::CollisionKind k) { return kernels::collisionName(k); }
};

template <>
struct CaseChoice<Precision> {
  static constexpr std::array values{Precision::Float, Precision::Double};
  static std::string name(Precision p) { return precisionName(p); }
};

template <>
struct CaseChoice<coupling::TranslationalForceModel> {
  static constexpr std::array values{coupling::TranslationalForceModel::NormalForce,
                                     coupling::TranslationalForceModel::LiftDrag};
  static std::string name(coupling::TranslationalForceModel m) {
    return m == coupling::TranslationalForceModel::NormalForce ? "normal-force" : "lift-drag";
  }
};

template <>
struct CaseChoice<coupling::NormalCoefficientForm> {
  static constexpr std::array values{coupling::NormalCoefficientForm::Projection,
                                     coupling::NormalCoefficientForm::Magnitude};
  static std::string name(coupling::NormalCoefficientForm f) {
    return f == coupling::NormalCoefficientForm::Projection ? "projection" : "magnitude";
  }
};

/// The case-file name of a choice.
template <class E>
std::string caseName(E e) {
  return CaseChoice<E>::name(e);
}

/// Every name of E, in the case-file order.
template <class E>
std::vector<std::string> caseNames() {
  std::vector<std::string> out;
  for (E e : CaseChoice<E>::values) out.push_back(caseName(e));
  return out;
}

/// Reads a choice key: the value must be one of caseNames<E>() (CaseReader::string refuses any
/// other naming the file, key, value and the allowed names). `def` empty = required.
template <class E>
E readChoice(CaseReader& r, const std::string& key, std::optional<E> def) {
  const std::string s = r.string(key, def ? std::optional<std::string>(caseName(*def)) : std::nullopt, caseNames<E>());
  for (E e : CaseChoice<E>::values)
    if (caseName(e) == s) return e;
  return CaseChoice<E>::values[0];  // not reached: string() refused every other name
}

}  // namespace wingbeat
