// Tests: geometry/PlateEdgeGrid.hpp — the edge lists give exactly the plain plate tests of
// geometry/Shape.hpp (inPolygon, edgeWeight with the smeared outline) at random points over
// the planform's bounds grown by twice the blend width, and at points on its vertices.
#include <gtest/gtest.h>
#include <Kokkos_Core.hpp>
#include <random>
#include "geometry/Planform.hpp"
#include "geometry/PlateEdgeGrid.hpp"
#include "geometry/Shape.hpp"

using namespace wingbeat::geometry;

TEST(PlateEdgeGrid, SameResultsAsEveryEdge) {
  const auto planform = Planform::named("eristalis");
  const auto shape = Shape::plate(planform).toDevice<Kokkos::HostSpace>();
  for (double w : {0.0, 0.45e-3, 0.9e-3}) {
    const auto g = makePlateEdgeGrid(shape, w);
    ASSERT_TRUE(g.on);
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> uy(shape.yMin - 2 * w - 1e-4, shape.yMax + 2 * w + 1e-4),
        uz(shape.zMin - 2 * w - 1e-4, shape.zMax + 2 * w + 1e-4);
    int badIn = 0, badW = 0, inside = 0;
    for (int i = 0; i < 200000; ++i) {
      double y = uy(gen), z = uz(gen);
      if (i < shape.nVertices) y = shape.polygon(i, 0), z = shape.polygon(i, 1);
      const bool in = shape.inPolygon(y, z);
      inside += in;
      badIn += in != g.inPolygon(shape, y, z);
      if (w > 0) badW += shape.edgeWeight(y, z, w) != g.edgeWeight(shape, y, z);
    }
    EXPECT_EQ(badIn, 0) << "w " << w;
    EXPECT_EQ(badW, 0) << "w " << w;
    EXPECT_GT(inside, 1000);  // the sample covers the plate
  }
}
