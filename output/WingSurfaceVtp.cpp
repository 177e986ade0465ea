#include "output/WingSurfaceVtp.hpp"
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>
#include <algorithm>
#include <limits>
#include <stdexcept>
#include "geometry/Polygon.hpp"
#include "output/AtomicFile.hpp"

namespace wingbeat::output {

WingSurface WingSurface::fromPlanform(const geometry::Planform& planform, const geometry::Pose& pose) {
  WingSurface w;
  w.vertices = planform.triangulationVertices();
  w.triangles = planform.triangles();
  w.pose = pose;
  w.hingeLength_m = planform.properties().span_m;
  return w;
}

WingSurface WingSurface::fromPolygon(const std::vector<geometry::Point2>& outline, const geometry::Pose& pose) {
  std::array<int, 2> bad{};
  if (outline.size() < 3 || !geometry::isSimplePolygon(outline, &bad))
    throw std::invalid_argument("WingSurface: the outline is not a simple polygon (edges " + std::to_string(bad[0]) +
                                " and " + std::to_string(bad[1]) + ")");
  WingSurface w;
  w.vertices = outline;
  geometry::makeCounterClockwise(w.vertices);
  w.triangles = geometry::triangulatePolygon(w.vertices);
  w.pose = pose;
  for (const auto& p : w.vertices) w.hingeLength_m = std::max(w.hingeLength_m, p.x());
  return w;
}

std::vector<Eigen::Vector3d> WingSurface::latticePoints() const {
  std::vector<Eigen::Vector3d> p;
  p.reserve(vertices.size());
  for (const auto& v : vertices) p.push_back(pose.toLattice(Eigen::Vector3d(0.0, v.x(), v.y())));
  return p;
}

double WingSurface::area_m2() const {
  const auto p = latticePoints();
  double a = 0;
  for (const auto& t : triangles) a += 0.5 * (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]).norm();
  return a;
}

namespace {

/// Points (the surface, then O and the hinge tip) and cells (O as a vertex, the hinge line,
/// the surface triangles) of the wing, lattice frame [m].
vtkSmartPointer<vtkPolyData> wingGeometry(const WingSurface& wing) {
  const auto pts = wing.latticePoints();
  const Eigen::Vector3d o = wing.pose.translation_m;
  const Eigen::Vector3d tip = wing.pose.toLattice(Eigen::Vector3d(0.0, wing.hingeLength_m, 0.0));
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& p : pts) points->InsertNextPoint(p[0], p[1], p[2]);
  const vtkIdType iO = points->InsertNextPoint(o[0], o[1], o[2]);
  const vtkIdType iTip = points->InsertNextPoint(tip[0], tip[1], tip[2]);

  vtkNew<vtkCellArray> verts, lines, polys;
  verts->InsertNextCell(1, &iO);
  const vtkIdType hinge[2] = {iO, iTip};
  lines->InsertNextCell(2, hinge);
  for (const auto& t : wing.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    polys->InsertNextCell(3, ids);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetVerts(verts);
  pd->SetLines(lines);
  pd->SetPolys(polys);
  return pd;
}

/// Cell arrays "part" (0 O, 1 hinge, 2 surface) and "pressure_jump" [Pa] (NaN off the surface),
/// the point array "normal" (body x) and the field "TimeValue" [s].
void addWingArrays(vtkPolyData* pd, const WingSurface& wing, double time_s) {
  // cell order in vtkPolyData: verts, lines, polys
  vtkNew<vtkIntArray> part;
  part->SetName("part");
  part->InsertNextValue(0);
  part->InsertNextValue(1);
  for (std::size_t t = 0; t < wing.triangles.size(); ++t) part->InsertNextValue(2);
  pd->GetCellData()->AddArray(part);
  if (!wing.pressureJump_Pa.empty()) {
    vtkNew<vtkDoubleArray> dp;
    dp->SetName("pressure_jump");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    dp->InsertNextValue(nan);
    dp->InsertNextValue(nan);
    for (double v : wing.pressureJump_Pa) dp->InsertNextValue(v);
    pd->GetCellData()->AddArray(dp);
  }
  const Eigen::Vector3d n = wing.pose.rotation.col(0);
  vtkNew<vtkDoubleArray> normal;
  normal->SetName("normal");
  normal->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i) normal->InsertNextTuple3(n[0], n[1], n[2]);
  pd->GetPointData()->AddArray(normal);
  vtkNew<vtkDoubleArray> t;
  t->SetName("TimeValue");
  t->InsertNextValue(time_s);
  pd->GetFieldData()->AddArray(t);
}

}  // namespace

std::uintmax_t writeWingSurfaceVtp(const std::string& path, const WingSurface& wing, double time_s) {
  if (!wing.pressureJump_Pa.empty() && wing.pressureJump_Pa.size() != wing.triangles.size())
    throw std::invalid_argument("writeWingSurfaceVtp: pressure_jump needs one value per triangle");
  const auto pd = wingGeometry(wing);
  addWingArrays(pd, wing, time_s);
  return writeAtomically(path, [&](const std::string& tmp) {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetInputData(pd);
    w->SetFileName(tmp.c_str());
    w->SetDataModeToAppended();
    w->EncodeAppendedDataOff();
    w->SetCompressorTypeToZLib();
    if (w->Write() != 1 || w->GetErrorCode() != 0)
      throw std::runtime_error("writeWingSurfaceVtp: VTK could not write " + path);
  });
}

}  // namespace wingbeat::output
