// `isr convert` checked against VTK's own readers of the same input.
#include "isrTestUtilities.h"

#include "vtkISRBinReader.h"
#include "vtkISRScene.h"
#include "vtkISRSceneVerify.h"

#include "vtkArrayCalculator.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkElevationFilter.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkSTLWriter.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>

using isrTest::RunIsr;
using isrTest::ScratchDirectory;

namespace
{
vtkSmartPointer<vtkPolyData> MakeSphereWithArrays(double shift)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  sphere->SetRadius(2.0 + shift);
  vtkNew<vtkElevationFilter> elevation;
  elevation->SetInputConnection(sphere->GetOutputPort());
  elevation->SetLowPoint(0, 0, -2);
  elevation->SetHighPoint(0, 0, 2);
  elevation->Update();
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->DeepCopy(elevation->GetOutput());
  vtkNew<vtkIntArray> ids;
  ids->SetName("Ids");
  vtkNew<vtkFloatArray> vectors;
  vectors->SetName("Velocity");
  vectors->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    ids->InsertNextValue(static_cast<int>(i * 3));
    double p[3];
    data->GetPoint(i, p);
    vectors->InsertNextTuple3(p[1], -p[0], 0.5 + shift);
  }
  data->GetPointData()->AddArray(ids);
  data->GetPointData()->AddArray(vectors);
  return data;
}

void WriteVtp(vtkPolyData* data, const std::string& path)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  ASSERT_TRUE(writer->Write());
}

/// Every file under `folder` (relative path) with its bytes.
std::map<std::string, std::vector<char>> Snapshot(const std::string& folder)
{
  std::map<std::string, std::vector<char>> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folder))
    if (entry.is_regular_file())
      files[std::filesystem::relative(entry.path(), folder).string()] =
        isrTest::ReadBytes(entry.path().string());
  return files;
}

vtkSmartPointer<vtkPolyData> ReadBin(const std::string& path)
{
  vtkNew<vtkISRBinReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

std::vector<vtkIdType> Triangles(vtkPolyData* data)
{
  std::vector<vtkIdType> ids;
  auto it = vtk::TakeSmartPointer(data->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* cell;
    it->GetCurrentCell(n, cell);
    ids.insert(ids.end(), cell, cell + n);
  }
  return ids;
}

/// Same points (as float), triangles and bounds as VTK's reading of the input.
void ExpectSameGeometry(vtkPolyData* expected, vtkPolyData* actual)
{
  ASSERT_EQ(actual->GetNumberOfPoints(), expected->GetNumberOfPoints());
  for (vtkIdType i = 0; i < expected->GetNumberOfPoints(); ++i)
  {
    double e[3], a[3];
    expected->GetPoint(i, e);
    actual->GetPoint(i, a);
    for (int c = 0; c < 3; ++c)
      ASSERT_EQ(a[c], static_cast<double>(static_cast<float>(e[c]))) << "point " << i;
  }
  EXPECT_EQ(Triangles(actual), Triangles(expected));
  double eb[6], ab[6];
  expected->GetBounds(eb);
  actual->GetBounds(ab);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(ab[i], eb[i], 1e-6);
}

void ExpectSameArray(
  vtkPolyData* expected, const char* name, int component, vtkPolyData* actual, const char* attribute)
{
  vtkDataArray* e = expected->GetPointData()->GetArray(name);
  vtkDataArray* a = actual->GetPointData()->GetArray(attribute);
  ASSERT_NE(e, nullptr) << name;
  ASSERT_NE(a, nullptr) << attribute;
  ASSERT_EQ(a->GetNumberOfTuples(), e->GetNumberOfTuples());
  for (vtkIdType i = 0; i < e->GetNumberOfTuples(); ++i)
  {
    double value = 0;
    if (component >= 0)
      value = e->GetComponent(i, component);
    else
    {
      for (int c = 0; c < e->GetNumberOfComponents(); ++c)
        value += e->GetComponent(i, c) * e->GetComponent(i, c);
      value = std::sqrt(value);
    }
    ASSERT_FLOAT_EQ(static_cast<float>(a->GetComponent(i, 0)), static_cast<float>(value))
      << attribute << " " << i;
  }
}
}

TEST(Convert, StlMatchesVtkReader)
{
  ScratchDirectory dir;
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(30);
  sphere->SetPhiResolution(20);
  vtkNew<vtkSTLWriter> writer;
  writer->SetInputConnection(sphere->GetOutputPort());
  writer->SetFileName((dir / "strut.stl").c_str());
  writer->SetFileTypeToBinary();
  ASSERT_EQ(writer->Write(), 1);

  const auto result = RunIsr({ "convert", dir / "strut.stl", "-o", dir / "out" });
  ASSERT_EQ(result.ExitCode, 0) << result.Output;
  const vtkISRScene scene = vtkISRScene::Load(dir / "out/scene.isr");
  ASSERT_EQ(scene.Elements.size(), 1u);
  EXPECT_EQ(scene.Elements[0].Name, "strut");
  EXPECT_EQ(scene.TimeSteps.size(), 1u);
  EXPECT_TRUE(vtkISRSceneVerify::Verify(scene).Problems.empty());

  vtkNew<vtkSTLReader> reference;
  reference->SetFileName((dir / "strut.stl").c_str());
  reference->Update();
  ExpectSameGeometry(reference->GetOutput(), ReadBin(scene.MeshPath(0, 0, 0)));
  // STL has no point normals: they are computed, unit length.
  auto converted = ReadBin(scene.MeshPath(0, 0, 0));
  double n[3];
  converted->GetPointData()->GetNormals()->GetTuple(5, n);
  EXPECT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 1e-5);
}

TEST(Convert, VtpPointArraysBecomeAttributes)
{
  ScratchDirectory dir;
  auto data = MakeSphereWithArrays(0.0);
  // Existing normals under another name are kept when the data marks them as normals.
  data->GetPointData()->GetNormals()->SetName("SurfaceNormals");
  WriteVtp(data, dir / "lumen.vtp");

  const auto result = RunIsr({ "convert", dir / "lumen.vtp", "-o", dir / "out", "--variant", "full" });
  ASSERT_EQ(result.ExitCode, 0) << result.Output;
  const vtkISRScene scene = vtkISRScene::Load(dir / "out/scene.isr");
  EXPECT_EQ(scene.Variants, std::vector<std::string>{ "full" });
  for (const char* name :
    { "Elevation", "Ids", "Velocity_0", "Velocity_1", "Velocity_2", "Velocity_magnitude" })
    EXPECT_GE(scene.FindAttribute(name), 0) << name;
  EXPECT_LT(scene.FindAttribute("SurfaceNormals"), 0);

  vtkNew<vtkXMLPolyDataReader> reference;
  reference->SetFileName((dir / "lumen.vtp").c_str());
  reference->Update();
  auto converted = ReadBin(scene.MeshPath(0, 0, 0));
  ExpectSameGeometry(reference->GetOutput(), converted);
  ExpectSameArray(reference->GetOutput(), "Elevation", 0, converted, "Elevation");
  ExpectSameArray(reference->GetOutput(), "Ids", 0, converted, "Ids");
  ExpectSameArray(reference->GetOutput(), "Velocity", 1, converted, "Velocity_1");
  ExpectSameArray(reference->GetOutput(), "Velocity", -1, converted, "Velocity_magnitude");
  vtkDataArray* expectedNormals = reference->GetOutput()->GetPointData()->GetArray("SurfaceNormals");
  vtkDataArray* convertedNormals = converted->GetPointData()->GetNormals();
  ASSERT_NE(convertedNormals, nullptr);
  for (vtkIdType i = 0; i < expectedNormals->GetNumberOfTuples(); ++i)
    for (int c = 0; c < 3; ++c)
      ASSERT_NEAR(convertedNormals->GetComponent(i, c), expectedNormals->GetComponent(i, c), 1e-6);
  // The scene's series range is the data's range.
  const auto& elevation = scene.Attributes[scene.FindAttribute("Elevation")];
  double range[2];
  reference->GetOutput()->GetPointData()->GetArray("Elevation")->GetRange(range);
  EXPECT_FLOAT_EQ(static_cast<float>(elevation.Range[0]), static_cast<float>(range[0]));
  EXPECT_FLOAT_EQ(static_cast<float>(elevation.Range[1]), static_cast<float>(range[1]));

  // A second conversion into the same folder adds a variant.
  const auto second = RunIsr({ "convert", dir / "lumen.vtp", "-o", dir / "out", "--variant", "clipped" });
  ASSERT_EQ(second.ExitCode, 0) << second.Output;
  const vtkISRScene merged = vtkISRScene::Load(dir / "out/scene.isr");
  EXPECT_EQ(merged.Variants, (std::vector<std::string>{ "full", "clipped" }));
  EXPECT_TRUE(vtkISRSceneVerify::Verify(merged).Problems.empty());
}

TEST(Convert, PvdSeriesBecomesTimeSteps)
{
  ScratchDirectory dir;
  const double times[3] = { 0.0, 0.5, 1.5 };
  std::ofstream pvd(dir / "series.pvd");
  pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  // Listed out of order on purpose: ParaView orders a collection by time.
  for (const int t : { 2, 0, 1 })
  {
    std::filesystem::create_directories(dir / "steps");
    WriteVtp(MakeSphereWithArrays(0.1 * t), dir / ("steps/s" + std::to_string(t) + ".vtp"));
    pvd << "<DataSet timestep=\"" << times[t] << "\" part=\"0\" file=\"steps/s" << t << ".vtp\"/>\n";
  }
  pvd << "</Collection>\n</VTKFile>\n";
  pvd.close();

  const auto result = RunIsr({ "convert", dir / "series.pvd", "-o", dir / "out", "--element", "lumen" });
  ASSERT_EQ(result.ExitCode, 0) << result.Output;
  const vtkISRScene scene = vtkISRScene::Load(dir / "out/scene.isr");
  ASSERT_EQ(scene.TimeSteps.size(), 3u);
  EXPECT_EQ(scene.Elements[0].Name, "lumen");
  for (int t = 0; t < 3; ++t)
  {
    EXPECT_EQ(scene.TimeSteps[t].Time, times[t]);
    vtkNew<vtkXMLPolyDataReader> reference;
    reference->SetFileName((dir / ("steps/s" + std::to_string(t) + ".vtp")).c_str());
    reference->Update();
    auto converted = ReadBin(scene.MeshPath(0, 0, t));
    ExpectSameGeometry(reference->GetOutput(), converted);
    ExpectSameArray(reference->GetOutput(), "Velocity", 2, converted, "Velocity_2");
  }
  EXPECT_TRUE(vtkISRSceneVerify::Verify(scene).Problems.empty());
}

TEST(Convert, StaticInputIsSharedByEveryTimeStep)
{
  ScratchDirectory dir;
  WriteVtp(MakeSphereWithArrays(0.0), dir / "stent.vtp");
  std::ofstream pvd(dir / "lumen.pvd");
  pvd << "<VTKFile type=\"Collection\"><Collection>"
         "<DataSet timestep=\"1\" file=\"a.vtp\"/><DataSet timestep=\"2\" file=\"b.vtp\"/>"
         "</Collection></VTKFile>";
  pvd.close();
  WriteVtp(MakeSphereWithArrays(0.2), dir / "a.vtp");
  WriteVtp(MakeSphereWithArrays(0.3), dir / "b.vtp");
  const auto result = RunIsr({ "convert", dir / "stent.vtp", dir / "lumen.pvd", "-o", dir / "out" });
  ASSERT_EQ(result.ExitCode, 0) << result.Output;
  const vtkISRScene scene = vtkISRScene::Load(dir / "out/scene.isr");
  ASSERT_EQ(scene.TimeSteps.size(), 2u);
  EXPECT_EQ(isrTest::ReadBytes(scene.MeshPath(0, 0, 0)), isrTest::ReadBytes(scene.MeshPath(0, 0, 1)));
  EXPECT_TRUE(vtkISRSceneVerify::Verify(scene).Problems.empty());
}

TEST(Convert, MergeRefusesVariantsThatDoNotMatch)
{
  ScratchDirectory dir;
  WriteVtp(MakeSphereWithArrays(0.0), dir / "lumen.vtp");
  ASSERT_EQ(RunIsr({ "convert", dir / "lumen.vtp", "-o", dir / "out", "--variant", "full" }).ExitCode, 0);
  const auto before = isrTest::ReadBytes(dir / "out/scene.isr");

  // Other elements: refused before any file is written.
  const auto elements =
    RunIsr({ "convert", dir / "lumen.vtp", "-o", dir / "out", "--variant", "clipped", "--element", "wall" });
  EXPECT_EQ(elements.ExitCode, 1);
  EXPECT_NE(elements.Output.find("same elements"), std::string::npos) << elements.Output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out/clipped"));

  // The same element without its point arrays: refused, the scene file unchanged.
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkSTLWriter> writer;
  writer->SetInputConnection(sphere->GetOutputPort());
  writer->SetFileName((dir / "lumen.stl").c_str());
  ASSERT_EQ(writer->Write(), 1);
  const auto attributes = RunIsr({ "convert", dir / "lumen.stl", "-o", dir / "out", "--variant", "clipped" });
  EXPECT_EQ(attributes.ExitCode, 1);
  EXPECT_NE(attributes.Output.find("same attributes"), std::string::npos) << attributes.Output;
  EXPECT_EQ(isrTest::ReadBytes(dir / "out/scene.isr"), before);
}

// A conversion into a folder with a scene that runs out of room (here the file size limit, as a
// full disk does) fails naming the file and leaves the previous scene byte for byte.
TEST(Convert, AConversionThatRunsOutOfRoomLeavesThePreviousSceneAsItWas)
{
  ScratchDirectory dir;
  WriteVtp(MakeSphereWithArrays(0.0), dir / "small.vtp");
  ASSERT_EQ(RunIsr({ "convert", dir / "small.vtp", "-o", dir / "out", "--element", "lumen" }).ExitCode, 0);
  const auto before = Snapshot(dir / "out");
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(400);
  sphere->SetPhiResolution(400); // about 6 MB of mesh
  sphere->Update();
  WriteVtp(sphere->GetOutput(), dir / "large.vtp");
  // /bin/sh's ulimit -f counts 512-byte blocks: 1 MiB per file.
  const auto result = isrTest::RunProgram(ISR_EXECUTABLE,
    { "convert", dir / "large.vtp", "-o", dir / "out", "--element", "lumen" }, "ulimit -f 2048;");
  EXPECT_EQ(result.ExitCode, 1) << result.Output;
  EXPECT_NE(result.Output.find("File too large"), std::string::npos) << result.Output;
  EXPECT_NE(result.Output.find(".bin"), std::string::npos) << "the message names the file: " << result.Output;
  EXPECT_EQ(Snapshot(dir / "out"), before) << "the previous scene was changed";
  for (const auto& entry : std::filesystem::directory_iterator(dir / "out"))
    EXPECT_EQ(entry.path().filename().string().rfind(".isr-staging", 0), std::string::npos)
      << "left behind: " << entry.path();
  // Into a new folder: no folder is left (no empty element folders without a scene).
  const auto fresh = isrTest::RunProgram(ISR_EXECUTABLE,
    { "convert", dir / "large.vtp", "-o", dir / "fresh/scene", "--element", "lumen" }, "ulimit -f 2048;");
  EXPECT_EQ(fresh.ExitCode, 1) << fresh.Output;
  EXPECT_FALSE(std::filesystem::exists(dir / "fresh")) << "a failed conversion left a folder";
}

// A reader that holds a file (open, or read into memory) keeps the old contents while a
// conversion replaces the scene: every file is replaced by a rename, never rewritten in place.
TEST(Convert, AReaderHoldingTheOldFilesKeepsThemWhileAConversionReplacesThem)
{
  ScratchDirectory dir;
  WriteVtp(MakeSphereWithArrays(0.0), dir / "a.vtp");
  WriteVtp(MakeSphereWithArrays(0.5), dir / "b.vtp");
  ASSERT_EQ(RunIsr({ "convert", dir / "a.vtp", "-o", dir / "out", "--element", "lumen" }).ExitCode, 0);
  const vtkISRScene scene = vtkISRScene::Load(dir / "out/scene.isr");
  const std::string mesh = scene.MeshPath(0, 0, 0);
  const auto oldBytes = isrTest::ReadBytes(mesh);
  std::ifstream held(mesh, std::ios::binary);
  ASSERT_EQ(RunIsr({ "convert", dir / "b.vtp", "-o", dir / "out", "--element", "lumen" }).ExitCode, 0);
  const std::vector<char> heldBytes((std::istreambuf_iterator<char>(held)), std::istreambuf_iterator<char>());
  EXPECT_EQ(heldBytes, oldBytes) << "the open file changed under its reader";
  EXPECT_NE(isrTest::ReadBytes(mesh), oldBytes) << "the new conversion is not in place";
}

TEST(Convert, RejectsBadInputsByName)
{
  ScratchDirectory dir;
  const auto missing = RunIsr({ "convert", dir / "nothing.stl", "-o", dir / "out" });
  EXPECT_EQ(missing.ExitCode, 1);
  EXPECT_NE(missing.Output.find(dir / "nothing.stl"), std::string::npos) << missing.Output;
  isrTest::WriteBytes(dir / "bad.vtp", { '<', 'x' });
  const auto corrupt = RunIsr({ "convert", dir / "bad.vtp", "-o", dir / "out2" });
  EXPECT_EQ(corrupt.ExitCode, 1);
  EXPECT_NE(corrupt.Output.find(dir / "bad.vtp"), std::string::npos) << corrupt.Output;
  const auto unsupported = RunIsr({ "convert", dir / "mesh.xyz", "-o", dir / "out3" });
  EXPECT_EQ(unsupported.ExitCode, 1);
  isrTest::WriteBytes(dir / "bad.pvd", { '<', 'V' });
  EXPECT_EQ(RunIsr({ "convert", dir / "bad.pvd", "-o", dir / "out4" }).ExitCode, 1);
  EXPECT_EQ(RunIsr({ "convert", dir / "bad.vtp" }).ExitCode, 2);
}
