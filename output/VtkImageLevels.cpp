// Implements: output/VtkImageLevels.hpp.
#include "output/VtkImageLevels.hpp"
#include <vtkAMRBox.h>
#include <vtkAMRUtilities.h>
#include <vtkCellData.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkOverlappingAMR.h>
#include <vtkSmartPointer.h>
#include <vtkStructuredData.h>
#include <vtkUniformGrid.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLUniformGridAMRWriter.h>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include "output/AtomicFile.hpp"

namespace wingbeat::output {

namespace fs = std::filesystem;

namespace {

/// A float cell array viewing `data` (not copied; the writer only reads it).
vtkSmartPointer<vtkFloatArray> viewArray(const char* name, const std::vector<float>& data, int components) {
  auto a = vtkSmartPointer<vtkFloatArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetArray(const_cast<float*>(data.data()), vtkIdType(data.size()), /*save=*/1);
  return a;
}

void check(const ImageLevel& lv, std::size_t l) {
  const std::size_t n = std::size_t(lv.cells());
  const auto bad = [&](const std::string& m) {
    throw std::invalid_argument("writeImageLevels: level " + std::to_string(l) + ": " + m);
  };
  if (n == 0) bad("no cells");
  if (lv.velocity_mps.size() != 3 * n || lv.vorticity_ps.size() != 3 * n) bad("vector arrays need 3 floats per cell");
  if (lv.pressure_Pa.size() != n || lv.qCriterion_ps2.size() != n) bad("scalar arrays need 1 float per cell");
  if (!lv.solid.empty() && lv.solid.size() != n) bad("solid flags need 1 byte per cell (or none)");
}

/// Refuses levels that are not nested: each level's spacing half its parent's, made of whole
/// parent cells inside the parent.
void checkNesting(const std::vector<ImageLevel>& levels) {
  for (int l = 0; l < int(levels.size()); ++l) {
    check(levels[l], l);
    if (l > 0) {
      const LevelSampling &c = levels[l - 1].sampling, &f = levels[l].sampling;
      if (std::abs(2 * f.spacing_m / c.spacing_m - 1) > 1e-9)
        throw std::invalid_argument("writeImageLevels: level " + std::to_string(l) + " spacing is not half its parent's");
      for (int a = 0; a < 3; ++a)
        if (f.globalFirst[a] % 2 || f.count[a] % 2 || f.globalFirst[a] < 2 * c.globalFirst[a] ||
            f.globalFirst[a] + f.count[a] > 2 * (c.globalFirst[a] + c.count[a]))
          throw std::invalid_argument("writeImageLevels: level " + std::to_string(l) +
                                      " is not made of whole cells inside its parent");
    }
  }
}

/// One uniform grid per level with the cell arrays (viewed, not copied) and its AMR box.
vtkSmartPointer<vtkOverlappingAMR> buildAmr(const std::vector<ImageLevel>& levels) {
  const int L = int(levels.size());
  auto amr = vtkSmartPointer<vtkOverlappingAMR>::New();
  std::vector<int> blocks(std::size_t(L), 1);
  amr->Initialize(L, blocks.data());
  const auto& s0 = levels[0].sampling;
  double origin[3] = {s0.origin0_m[0], s0.origin0_m[1], s0.origin0_m[2]};
  amr->SetOrigin(origin);
  amr->SetGridDescription(VTK_XYZ_GRID);
  for (int l = 0; l < L; ++l) {
    const ImageLevel& lv = levels[l];
    const LevelSampling& s = lv.sampling;
    const double h[3] = {s.spacing_m, s.spacing_m, s.spacing_m};
    amr->SetSpacing(l, h);
    if (l + 1 < L) amr->SetRefinementRatio(l, 2);
    const int lo[3] = {s.globalFirst[0], s.globalFirst[1], s.globalFirst[2]};
    const int hi[3] = {lo[0] + s.count[0] - 1, lo[1] + s.count[1] - 1, lo[2] + s.count[2] - 1};
    amr->SetAMRBox(l, 0, vtkAMRBox(lo, hi));
    vtkNew<vtkUniformGrid> g;
    g->SetOrigin(s.corner_m[0], s.corner_m[1], s.corner_m[2]);
    g->SetSpacing(h[0], h[1], h[2]);
    g->SetDimensions(s.count[0] + 1, s.count[1] + 1, s.count[2] + 1);
    vtkCellData* cd = g->GetCellData();
    cd->AddArray(viewArray("velocity", lv.velocity_mps, 3));
    cd->AddArray(viewArray("pressure", lv.pressure_Pa, 1));
    cd->AddArray(viewArray("vorticity", lv.vorticity_ps, 3));
    cd->AddArray(viewArray("Q", lv.qCriterion_ps2, 1));
    cd->SetActiveScalars("Q");
    cd->SetActiveVectors("velocity");
    amr->SetDataSet(l, 0, g);
  }
  return amr;
}

/// Blanks the cells covered by a finer level, hides the solid cells and stamps the time [s].
void blankHideAndStamp(vtkOverlappingAMR* amr, const std::vector<ImageLevel>& levels, double time_s) {
  vtkAMRUtilities::BlankCells(amr);
  for (int l = 0; l < int(levels.size()); ++l) {
    const ImageLevel& lv = levels[l];
    auto* g = vtkUniformGrid::SafeDownCast(amr->GetDataSet(l, 0));
    vtkUnsignedCharArray* ghost = g->GetCellGhostArray();
    if (!ghost) {
      g->AllocateCellGhostArray();
      ghost = g->GetCellGhostArray();
    }
    if (!lv.solid.empty())
      for (vtkIdType c = 0; c < vtkIdType(lv.solid.size()); ++c)
        if (lv.solid[std::size_t(c)]) ghost->SetValue(c, ghost->GetValue(c) | vtkDataSetAttributes::HIDDENCELL);
    vtkNew<vtkDoubleArray> t;
    t->SetName("TimeValue");
    t->InsertNextValue(time_s);
    g->GetFieldData()->AddArray(t);
  }
}

}  // namespace

std::uintmax_t writeImageLevels(const std::string& path, const std::vector<ImageLevel>& levels, double time_s,
                                const ImageWriteOptions& options) {
  const fs::path target(path);
  if (target.extension() != ".vthb") throw std::invalid_argument("writeImageLevels: " + path + " must end in .vthb");
  if (levels.empty()) throw std::invalid_argument("writeImageLevels: no levels");
  checkNesting(levels);
  const auto amr = buildAmr(levels);
  blankHideAndStamp(amr, levels, time_s);

  // write into a temporary directory beside the target, then publish blocks, then index
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string stem = target.stem().string();
  const std::string tmp = makeTemporaryDirectory(dir.string(), stem);
  try {
    vtkNew<vtkXMLUniformGridAMRWriter> w;
    w->SetInputData(amr);
    w->SetFileName((fs::path(tmp) / (stem + ".vthb")).c_str());
    w->SetDataModeToAppended();
    w->EncodeAppendedDataOff();
    if (options.compress) {
      w->SetCompressorTypeToZLib();
      w->SetCompressionLevel(options.compressionLevel);
    } else {
      w->SetCompressorTypeToNone();
    }
    if (w->Write() != 1 || w->GetErrorCode() != 0)
      throw std::runtime_error("writeImageLevels: VTK could not write " + path);
    const std::uintmax_t bytes = bytesUnder(tmp);
    const fs::path blocksTmp = fs::path(tmp) / stem;
    if (fs::exists(blocksTmp)) moveIntoPlace(blocksTmp.string(), (dir / stem).string());
    moveIntoPlace((fs::path(tmp) / (stem + ".vthb")).string(), target.string());
    removeTree(tmp);
    return bytes;
  } catch (...) {
    removeTree(tmp);
    throw;
  }
}

}  // namespace wingbeat::output
