// vtkISRVertexClustering: the proxies `isr convert` writes.
#include "vtkISRVertexClustering.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include <set>

namespace
{
/// A sphere of radius `scale` around `center`, as mesh buffers with normals.
vtkISRMeshBuffer Sphere(double scale, const std::array<double, 3>& center, int resolution = 120)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->Update();
  vtkPolyData* data = sphere->GetOutput();
  vtkISRMeshBuffer mesh;
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    double p[3];
    data->GetPoint(i, p);
    mesh.AddVertex(
      center[0] + scale * p[0] / 0.5, center[1] + scale * p[1] / 0.5, center[2] + scale * p[2] / 0.5);
  }
  auto it = vtk::TakeSmartPointer(data->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    mesh.AddTriangle(static_cast<std::uint32_t>(ids[0]), static_cast<std::uint32_t>(ids[1]),
      static_cast<std::uint32_t>(ids[2]));
  }
  mesh.ComputeNormals();
  return mesh;
}
}

TEST(VertexClustering, KeepsAboutTheFractionAsked)
{
  const vtkISRMeshBuffer mesh = Sphere(1.0, { 0, 0, 0 });
  for (const double fraction : { 0.02, 0.1, 0.3 })
  {
    const auto reduced = vtkISRVertexClustering::Reduce(mesh, fraction);
    const double kept = static_cast<double>(reduced.Mesh.GetTriangleCount()) / mesh.GetTriangleCount();
    EXPECT_GT(kept, fraction / 1.5) << fraction;
    EXPECT_LT(kept, fraction * 1.5) << fraction;
  }
}

TEST(VertexClustering, EveryProxyVertexIsAnInputVertexWithItsNormal)
{
  const vtkISRMeshBuffer mesh = Sphere(1.0, { 0, 0, 0 });
  const auto reduced = vtkISRVertexClustering::Reduce(mesh, 0.1);
  ASSERT_EQ(reduced.Sources.size(), reduced.Mesh.GetVertexCount());
  std::set<std::uint32_t> distinct(reduced.Sources.begin(), reduced.Sources.end());
  EXPECT_EQ(distinct.size(), reduced.Sources.size());
  for (std::size_t v = 0; v < reduced.Sources.size(); ++v)
    for (int k = 0; k < 3; ++k)
    {
      ASSERT_EQ(reduced.Mesh.Positions[3 * v + k], mesh.Positions[3 * reduced.Sources[v] + k]);
      ASSERT_EQ(reduced.Mesh.Normals[3 * v + k], mesh.Normals[3 * reduced.Sources[v] + k]);
    }
}

TEST(VertexClustering, LeavesNoDegenerateOrRepeatedTriangles)
{
  const auto reduced = vtkISRVertexClustering::Reduce(Sphere(1.0, { 0, 0, 0 }), 0.05);
  std::set<std::array<std::uint32_t, 3>> seen;
  for (std::size_t t = 0; t < reduced.Mesh.Indices.size(); t += 3)
  {
    std::array<std::uint32_t, 3> corners{ { reduced.Mesh.Indices[t], reduced.Mesh.Indices[t + 1],
      reduced.Mesh.Indices[t + 2] } };
    EXPECT_TRUE(corners[0] != corners[1] && corners[1] != corners[2] && corners[0] != corners[2]);
    std::sort(corners.begin(), corners.end());
    EXPECT_TRUE(seen.insert(corners).second) << "a repeated triangle";
  }
}

TEST(VertexClustering, TheSameModelMovedAndScaledGivesTheSameProxy)
{
  const auto reference = vtkISRVertexClustering::Reduce(Sphere(1.0, { 0, 0, 0 }), 0.1);
  for (const double scale : { 1e-4, 1e4 })
    for (const std::array<double, 3>& offset :
      { std::array<double, 3>{ { 0, 0, 0 } }, { { 5e3, -2e3, 7e3 } } })
    {
      const std::array<double, 3> center{ { offset[0] * scale, offset[1] * scale, offset[2] * scale } };
      const auto moved = vtkISRVertexClustering::Reduce(Sphere(scale, center), 0.1);
      // Float positions far from the origin round differently, so a few vertices may fall in
      // the neighbouring cube; the proxy's size must not depend on units or place.
      const double ratio =
        static_cast<double>(moved.Mesh.GetTriangleCount()) / reference.Mesh.GetTriangleCount();
      EXPECT_NEAR(ratio, 1.0, 0.05) << "scale " << scale << " offset " << offset[0];
      EXPECT_NEAR(moved.BinSize / scale, reference.BinSize, reference.BinSize * 0.02) << "scale " << scale;
    }
}

TEST(VertexClustering, APointOrATinyMeshDoesNotBreakIt)
{
  vtkISRMeshBuffer single;
  single.AddVertex(1, 2, 3);
  single.AddVertex(1, 2, 3);
  single.AddVertex(1, 2, 3);
  single.AddTriangle(0, 1, 2);
  single.ComputeNormals();
  const auto reduced = vtkISRVertexClustering::Reduce(single, 0.1);
  EXPECT_EQ(reduced.Mesh.GetTriangleCount(), 0u);
  EXPECT_EQ(reduced.Mesh.GetVertexCount(), 1u);
  const auto empty = vtkISRVertexClustering::Reduce(vtkISRMeshBuffer{}, 0.1);
  EXPECT_EQ(empty.Mesh.GetVertexCount(), 0u);
}
