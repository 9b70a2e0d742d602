// The demo generator and scene verification: physics, determinism, sizes, and corruption found.
#include "isrTestUtilities.h"

#include "vtkISRBinFile.h"
#include "vtkISRDemoScene.h"
#include "vtkISRScene.h"
#include "vtkISRSceneVerify.h"

#include <gtest/gtest.h>

#include <cmath>

using isrTest::ScratchDirectory;

namespace
{
std::string Generate(const ScratchDirectory& dir, int steps, std::uint64_t seed = 1)
{
  vtkISRDemoScene::Options options;
  options.TimeSteps = steps;
  options.Seed = seed;
  options.Threads = 2;
  return vtkISRDemoScene::Generate(dir / "demo", options);
}

bool Contains(const std::vector<std::string>& problems, const std::string& text)
{
  for (const auto& p : problems)
    if (p.find(text) != std::string::npos)
      return true;
  return false;
}
}

TEST(DemoScene, VerifiesCleanAndIsSmall)
{
  ScratchDirectory dir;
  const vtkISRScene scene = vtkISRScene::Load(Generate(dir, 3));
  ASSERT_EQ(scene.Variants, (std::vector<std::string>{ "full", "clipped" }));
  ASSERT_EQ(scene.Elements.size(), 3u);
  ASSERT_TRUE(scene.HasCachedLimits());
  ASSERT_TRUE(scene.HasProxies());
  const auto report = vtkISRSceneVerify::Verify(scene, 2);
  EXPECT_TRUE(report.Problems.empty()) << report.Problems.front();
  // 2 variants x 3 elements x 3 steps x (mesh + proxy) + lumen attributes (2 x 2 x 3 x 2).
  EXPECT_EQ(report.FilesChecked, 36u + 24u);
  for (int t = 0; t < 3; ++t)
  {
    std::uint64_t vertices = 0;
    for (int e = 0; e < 3; ++e)
      vertices += scene.GetLimits(0, e, t).Vertices;
    EXPECT_LT(vertices, 50000u);
    EXPECT_GT(vertices, 10000u);
    // Proxies are much smaller than the meshes they stand for.
    for (int e = 0; e < 3; ++e)
      EXPECT_LT(vtkISRBinFile::ReadHeader(scene.ProxyPath(0, e, t)).TriangleCount * 4,
        scene.GetLimits(0, e, t).Triangles);
  }
}

TEST(DemoScene, IsDeterministicPerSeed)
{
  ScratchDirectory a, b, c;
  const vtkISRScene sa = vtkISRScene::Load(Generate(a, 2, 7));
  const vtkISRScene sb = vtkISRScene::Load(Generate(b, 2, 7));
  const vtkISRScene sc = vtkISRScene::Load(Generate(c, 2, 8));
  const std::string lumen = "full/lumen/lumen_0001.bin";
  EXPECT_EQ(isrTest::ReadBytes(a / ("demo/" + lumen)), isrTest::ReadBytes(b / ("demo/" + lumen)));
  EXPECT_NE(isrTest::ReadBytes(a / ("demo/" + lumen)), isrTest::ReadBytes(c / ("demo/" + lumen)));
}

TEST(DemoScene, PhysicsOfTheLumenAndItsAttributes)
{
  ScratchDirectory dir;
  const vtkISRScene scene = vtkISRScene::Load(Generate(dir, 4));
  const int lumen = scene.FindElement("lumen");
  double previousMeanRadius = 1e9, previousMaxThickness = -1;
  for (int t = 0; t < 4; ++t)
  {
    const std::string path = scene.MeshPath(0, lumen, t);
    auto mesh = vtkISRBinFile::Open(path);
    auto wss = vtkISRBinFile::Open(vtkISRScene::AttributePath(path, "wss"));
    auto thickness = vtkISRBinFile::Open(vtkISRScene::AttributePath(path, "thickness"));
    ASSERT_EQ(wss->GetVertexCount(), mesh->GetVertexCount());
    double sumRadius = 0, maxThickness = 0;
    int checked = 0;
    for (std::uint64_t i = 0; i < mesh->GetVertexCount(); ++i)
    {
      const float* p = mesh->GetPositions() + 3 * i;
      const double r = std::hypot(p[0], p[1]);
      sumRadius += r;
      maxThickness = std::max(maxThickness, static_cast<double>(thickness->GetValues()[i]));
      // The lumen is the initial radius minus the neointima.
      EXPECT_NEAR(r, 1.5 - thickness->GetValues()[i], 1e-5);
      // Normals face the axis (the blood side).
      const float* n = mesh->GetNormals() + 3 * i;
      EXPECT_LT(n[0] * p[0] + n[1] * p[1], 0.0f);
      // Far from the stent, WSS is Poiseuille's 4 mu Q / (pi r^3) with the local radius.
      if (p[2] < 0.5f)
      {
        const double radius = r * 1e-3;
        const double expected = 4.0 * 3.5e-3 * 1.2e-6 / (3.14159265358979 * radius * radius * radius);
        EXPECT_NEAR(wss->GetValues()[i], expected, expected * 1e-4);
        ++checked;
      }
    }
    EXPECT_GT(checked, 0);
    const double meanRadius = sumRadius / mesh->GetVertexCount();
    // Restenosis: the lumen narrows and the neointima thickens over time.
    EXPECT_LT(meanRadius, previousMeanRadius + (t == 0 ? 0 : -1e-4));
    EXPECT_GT(maxThickness, previousMaxThickness);
    previousMeanRadius = meanRadius;
    previousMaxThickness = maxThickness;
  }
  EXPECT_LT(previousMeanRadius, 1.45);
  EXPECT_GT(previousMeanRadius, 1.0);
}

TEST(DemoScene, ClippedVariantKeepsOneHalfWithClosedCuts)
{
  ScratchDirectory dir;
  const vtkISRScene scene = vtkISRScene::Load(Generate(dir, 1));
  const int clipped = scene.FindVariant("clipped");
  for (int e = 0; e < 3; ++e)
  {
    const auto& limits = scene.GetLimits(clipped, e, 0);
    // Stent tubes may reach a strut radius below the cut plane, nothing else may.
    EXPECT_GE(limits.Bounds[2], e == 0 ? -0.07 : -1e-6) << scene.Elements[e].Name;
    EXPECT_GT(limits.Bounds[3], 1.4);
  }
  // The wall of the clipped variant has faces in the cut plane y = 0 whose normals face -y.
  auto wall = vtkISRBinFile::Open(scene.MeshPath(clipped, scene.FindElement("wall"), 0));
  int cutNormals = 0;
  for (std::uint64_t i = 0; i < wall->GetVertexCount(); ++i)
    if (wall->GetPositions()[3 * i + 1] == 0.0f && wall->GetNormals()[3 * i + 1] < -0.99f)
      ++cutNormals;
  EXPECT_GT(cutNormals, 100);
}

TEST(SceneVerify, FindsCorruptMissingAndStaleFiles)
{
  ScratchDirectory dir;
  const vtkISRScene scene = vtkISRScene::Load(Generate(dir, 2));
  // A flipped payload byte, a missing attribute, and a mesh that no longer matches its limits.
  const std::string stent = scene.MeshPath(0, 0, 1);
  std::vector<char> bytes = isrTest::ReadBytes(stent);
  bytes[bytes.size() - 7] ^= 0x01; // inside the normals: still finite, checksum differs
  isrTest::WriteBytes(stent, bytes);
  const std::string wss = vtkISRScene::AttributePath(scene.MeshPath(1, 1, 0), "wss");
  std::filesystem::remove(wss);
  std::filesystem::copy_file(
    scene.MeshPath(0, 2, 0), scene.MeshPath(0, 2, 1), std::filesystem::copy_options::overwrite_existing);

  const auto report = vtkISRSceneVerify::Verify(scene, 2);
  EXPECT_TRUE(Contains(report.Problems, stent + ": payload checksum: mismatch")) << report.Problems.size();
  EXPECT_TRUE(Contains(report.Problems, wss + ": cannot open"));
  EXPECT_TRUE(Contains(report.Problems, scene.MeshPath(0, 2, 1) + ": "));
  EXPECT_EQ(report.Problems.size(), 3u);
}

TEST(SceneVerify, ReadLimitsFromHeadersMatchesCachedLimits)
{
  ScratchDirectory dir;
  const vtkISRScene cached = vtkISRScene::Load(Generate(dir, 2));
  vtkISRScene scanned = cached;
  scanned.ClearLimits();
  vtkISRSceneVerify::ReadLimits(scanned, 2);
  for (int v = 0; v < 2; ++v)
    for (int e = 0; e < 3; ++e)
      for (int t = 0; t < 2; ++t)
      {
        EXPECT_EQ(scanned.GetLimits(v, e, t).Bounds, cached.GetLimits(v, e, t).Bounds);
        EXPECT_EQ(scanned.GetLimits(v, e, t).Triangles, cached.GetLimits(v, e, t).Triangles);
      }
  std::filesystem::remove(cached.MeshPath(1, 1, 1));
  EXPECT_THROW(vtkISRSceneVerify::ReadLimits(scanned, 2), std::runtime_error);
}
