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
#include <vtkMultiProcessController.h>
#include <vtkXMLPUniformGridAMRWriter.h>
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

/// The uniform grid of one level (or one piece of it) with the cell arrays (viewed, not copied).
vtkSmartPointer<vtkUniformGrid> gridOf(const ImageLevel& lv) {
  const LevelSampling& s = lv.sampling;
  auto g = vtkSmartPointer<vtkUniformGrid>::New();
  g->SetOrigin(s.corner_m[0], s.corner_m[1], s.corner_m[2]);
  g->SetSpacing(s.spacing_m, s.spacing_m, s.spacing_m);
  g->SetDimensions(s.count[0] + 1, s.count[1] + 1, s.count[2] + 1);
  vtkCellData* cd = g->GetCellData();
  cd->AddArray(viewArray("velocity", lv.velocity_mps, 3));
  cd->AddArray(viewArray("pressure", lv.pressure_Pa, 1));
  cd->AddArray(viewArray("vorticity", lv.vorticity_ps, 3));
  cd->AddArray(viewArray("Q", lv.qCriterion_ps2, 1));
  cd->SetActiveScalars("Q");
  cd->SetActiveVectors("velocity");
  return g;
}

/// The AMR box of a sampling, in the AMR index of its level.
vtkAMRBox boxOf(const LevelSampling& s) {
  const int lo[3] = {s.globalFirst[0], s.globalFirst[1], s.globalFirst[2]};
  const int hi[3] = {lo[0] + s.count[0] - 1, lo[1] + s.count[1] - 1, lo[2] + s.count[2] - 1};
  return vtkAMRBox(lo, hi);
}

/// An AMR of `blocks[l]` blocks per level, origin C0 and spacing of the samplings; no data yet.
vtkSmartPointer<vtkOverlappingAMR> emptyAmr(const std::vector<LevelSampling>& perLevel, const std::vector<int>& blocks) {
  const int L = int(perLevel.size());
  auto amr = vtkSmartPointer<vtkOverlappingAMR>::New();
  amr->Initialize(L, blocks.data());
  double origin[3] = {perLevel[0].origin0_m[0], perLevel[0].origin0_m[1], perLevel[0].origin0_m[2]};
  amr->SetOrigin(origin);
  amr->SetGridDescription(VTK_XYZ_GRID);
  for (int l = 0; l < L; ++l) {
    const double h = perLevel[l].spacing_m, hh[3] = {h, h, h};
    amr->SetSpacing(l, hh);
    if (l + 1 < L) amr->SetRefinementRatio(l, 2);
  }
  return amr;
}

/// One uniform grid per level with the cell arrays (viewed, not copied) and its AMR box.
vtkSmartPointer<vtkOverlappingAMR> buildAmr(const std::vector<ImageLevel>& levels) {
  std::vector<LevelSampling> perLevel;
  for (const auto& lv : levels) perLevel.push_back(lv.sampling);
  auto amr = emptyAmr(perLevel, std::vector<int>(levels.size(), 1));
  for (int l = 0; l < int(levels.size()); ++l) {
    amr->SetAMRBox(l, 0, boxOf(levels[l].sampling));
    amr->SetDataSet(l, 0, gridOf(levels[l]));
  }
  return amr;
}

/// Hides the solid cells of `g` and stamps the time [s].
void hideAndStamp(vtkUniformGrid* g, const ImageLevel& lv, double time_s) {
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

/// Blanks the cells covered by a finer level, hides the solid cells and stamps the time [s].
void blankHideAndStamp(vtkOverlappingAMR* amr, const std::vector<ImageLevel>& levels, double time_s) {
  vtkAMRUtilities::BlankCells(amr);
  for (int l = 0; l < int(levels.size()); ++l)
    hideAndStamp(vtkUniformGrid::SafeDownCast(amr->GetDataSet(l, 0)), levels[l], time_s);
}

/// Writes `amr` with `w` (appended binary, compressed as asked) to `file`; false if VTK fails.
bool writeAmr(vtkXMLUniformGridAMRWriter* w, vtkOverlappingAMR* amr, const std::string& file,
              const ImageWriteOptions& options) {
  w->SetInputData(amr);
  w->SetFileName(file.c_str());
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  if (options.compress) {
    w->SetCompressorTypeToZLib();
    w->SetCompressionLevel(options.compressionLevel);
  } else {
    w->SetCompressorTypeToNone();
  }
  return w->Write() == 1 && w->GetErrorCode() == 0;
}

/// Publishes the snapshot written into `tmp`: the block folder first, the index last.
std::uintmax_t publish(const std::string& tmp, const fs::path& dir, const std::string& stem, const fs::path& target) {
  const std::uintmax_t bytes = bytesUnder(tmp);
  const fs::path blocksTmp = fs::path(tmp) / stem;
  if (fs::exists(blocksTmp)) moveIntoPlace(blocksTmp.string(), (dir / stem).string());
  moveIntoPlace((fs::path(tmp) / (stem + ".vthb")).string(), target.string());
  removeTree(tmp);
  return bytes;
}

fs::path parentOf(const fs::path& target) { return target.has_parent_path() ? target.parent_path() : fs::path("."); }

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
  const fs::path dir = parentOf(target);
  const std::string stem = target.stem().string();
  const std::string tmp = makeTemporaryDirectory(dir.string(), stem);
  try {
    vtkNew<vtkXMLUniformGridAMRWriter> w;
    if (!writeAmr(w, amr, (fs::path(tmp) / (stem + ".vthb")).string(), options))
      throw std::runtime_error("writeImageLevels: VTK could not write " + path);
    return publish(tmp, dir, stem, target);
  } catch (...) {
    removeTree(tmp);
    throw;
  }
}

namespace {

/// Every process's piece box (count 0: no piece), gathered on all processes.
std::vector<LevelSampling> gatherPieces(vtkMultiProcessController* c, const LevelSampling& mine) {
  const int n = c->GetNumberOfProcesses();
  int my[6] = {mine.globalFirst[0], mine.globalFirst[1], mine.globalFirst[2],
               mine.count[0],       mine.count[1],       mine.count[2]};
  std::vector<int> all(std::size_t(6 * n), 0);
  c->AllGather(my, all.data(), 6);
  std::vector<LevelSampling> out(std::size_t(n), mine);
  for (int r = 0; r < n; ++r)
    for (int a = 0; a < 3; ++a) {
      out[r].globalFirst[a] = all[std::size_t(6 * r + a)];
      out[r].count[a] = all[std::size_t(6 * r + 3 + a)];
    }
  return out;
}

/// The temporary directory of rank 0, made there and broadcast to every process.
std::string sharedTemporaryDirectory(vtkMultiProcessController* c, const fs::path& dir, const std::string& stem) {
  std::string tmp;
  int failed = 0;
  if (c->GetLocalProcessId() == 0) {
    try {
      tmp = makeTemporaryDirectory(dir.string(), stem);
    } catch (const std::exception&) {
      failed = 1;
    }
  }
  c->Broadcast(&failed, 1, 0);
  if (failed) throw std::runtime_error("writeImageLevelPieces: cannot make a temporary directory in " + dir.string());
  int length = int(tmp.size());
  c->Broadcast(&length, 1, 0);
  tmp.resize(std::size_t(length));
  c->Broadcast(tmp.data(), vtkIdType(length), 0);
  return tmp;
}

/// This process's pieces in an AMR whose boxes are every process's (gathered), blanked where a
/// finer level covers them (its boxes are known on every process), solid cells hidden.
vtkSmartPointer<vtkOverlappingAMR> pieceAmr(const std::vector<ImageLevel>& pieces, double time_s,
                                            vtkMultiProcessController* controller) {
  const int me = controller->GetLocalProcessId();
  std::vector<std::vector<LevelSampling>> all;
  std::vector<int> blocks;
  std::vector<LevelSampling> perLevel;
  for (const auto& p : pieces) {
    all.push_back(gatherPieces(controller, p.sampling));
    blocks.push_back(0);
    for (const auto& s : all.back()) blocks.back() += s.empty() ? 0 : 1;
    if (blocks.back() == 0) throw std::invalid_argument("writeImageLevelPieces: no process has cells of a level");
    perLevel.push_back(p.sampling);
  }
  auto amr = emptyAmr(perLevel, blocks);
  for (std::size_t l = 0; l < pieces.size(); ++l) {
    unsigned b = 0;
    for (std::size_t r = 0; r < all[l].size(); ++r) {
      if (all[l][r].empty()) continue;
      amr->SetAMRBox(unsigned(l), b, boxOf(all[l][r]));
      if (int(r) == me) amr->SetDataSet(unsigned(l), b, gridOf(pieces[l]));
      ++b;
    }
  }
  if (pieces.size() > 1) vtkAMRUtilities::BlankCells(amr);
  for (std::size_t l = 0; l < pieces.size(); ++l)
    if (!pieces[l].sampling.empty()) {
      vtkUniformGrid* mine = nullptr;
      for (unsigned b = 0; b < amr->GetNumberOfDataSets(unsigned(l)) && !mine; ++b) mine = amr->GetDataSet(unsigned(l), b);
      hideAndStamp(mine, pieces[l], time_s);
    }
  return amr;
}

}  // namespace

std::uintmax_t writeImageLevelPieces(const std::string& path, const ImageLevel& piece, double time_s,
                                     vtkMultiProcessController* controller, const ImageWriteOptions& options) {
  return writeImageLevelPieces(path, std::vector<ImageLevel>{piece}, time_s, controller, options);
}

std::uintmax_t writeImageLevelPieces(const std::string& path, const std::vector<ImageLevel>& pieces, double time_s,
                                     vtkMultiProcessController* controller, const ImageWriteOptions& options) {
  const fs::path target(path);
  if (target.extension() != ".vthb")
    throw std::invalid_argument("writeImageLevelPieces: " + path + " must end in .vthb");
  if (pieces.empty()) throw std::invalid_argument("writeImageLevelPieces: no levels");
  for (std::size_t l = 0; l < pieces.size(); ++l)
    if (!pieces[l].sampling.empty()) check(pieces[l], int(l));
  const auto amr = pieceAmr(pieces, time_s, controller);
  const int me = controller->GetLocalProcessId();
  const fs::path dir = parentOf(target);
  const std::string stem = target.stem().string();
  const std::string tmp = sharedTemporaryDirectory(controller, dir, stem);
  vtkNew<vtkXMLPUniformGridAMRWriter> w;
  w->SetController(controller);
  w->SetWriteMetaFile(1);  // after the controller: only its process 0 writes the index
  int failed = writeAmr(w, amr, (fs::path(tmp) / (stem + ".vthb")).string(), options) ? 0 : 1, anyFailed = 0;
  controller->AllReduce(&failed, &anyFailed, 1, vtkCommunicator::MAX_OP);
  double bytes = 0;
  if (me == 0) {
    try {
      if (!anyFailed) bytes = double(publish(tmp, dir, stem, target));
    } catch (const std::exception&) {
      anyFailed = 1;
    }
    if (anyFailed) removeTree(tmp);
  }
  controller->Broadcast(&anyFailed, 1, 0);
  if (anyFailed) throw std::runtime_error("writeImageLevelPieces: VTK could not write " + path);
  controller->Broadcast(&bytes, 1, 0);
  return std::uintmax_t(bytes);
}

}  // namespace wingbeat::output
