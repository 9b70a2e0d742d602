// `isr convert` on data as other tools write it: cell data, NaN, volumes, units and times from
// the command line, and the proxies it writes.
#include "isrTestUtilities.h"

#include "vtkISRBinReader.h"
#include "vtkISRScene.h"
#include "vtkISRSceneVerify.h"

#include "vtkCellData.h"
#include "vtkCellDataToPointData.h"
#include "vtkDataArray.h"
#include "vtkElevationFilter.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLImageDataWriter.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

using isrTest::RunIsr;
using isrTest::ScratchDirectory;

namespace
{
vtkSmartPointer<vtkPolyData> Sphere(int resolution = 24)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  vtkNew<vtkElevationFilter> elevation;
  elevation->SetInputConnection(sphere->GetOutputPort());
  elevation->Update();
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->DeepCopy(elevation->GetOutput());
  return data;
}

/// A cell array holding each cell's index (what a CFD code writes per face).
void AddCellIndexArray(vtkPolyData* data, const char* name)
{
  vtkNew<vtkFloatArray> values;
  values->SetName(name);
  for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c)
    values->InsertNextValue(static_cast<float>(c));
  data->GetCellData()->AddArray(values);
}

template<typename Writer, typename Data>
void Write(Data* data, const std::string& path)
{
  vtkNew<Writer> writer;
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  ASSERT_TRUE(writer->Write()) << path;
}

vtkSmartPointer<vtkPolyData> ReadBin(const std::string& path)
{
  vtkNew<vtkISRBinReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

/// A pvd listing `files` at times 0, 1, 2, ...
void WriteCollection(const std::string& path, const std::vector<std::string>& files)
{
  std::ofstream pvd(path);
  pvd << "<VTKFile type=\"Collection\"><Collection>";
  for (std::size_t t = 0; t < files.size(); ++t)
    pvd << "<DataSet timestep=\"" << t << "\" file=\"" << files[t] << "\"/>";
  pvd << "</Collection></VTKFile>";
}

std::size_t Count(const std::string& text, const std::string& what)
{
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
    ++n;
  return n;
}
}

TEST(ConvertOptions, CellDataBecomesPointDataWithANotice)
{
  ScratchDirectory dir;
  auto data = Sphere();
  AddCellIndexArray(data, "wss");
  AddCellIndexArray(data, "Elevation"); // a point array has this name: it becomes Elevation_cells
  Write<vtkXMLPolyDataWriter>(data.Get(), dir / "lumen.vtp");

  const auto result = RunIsr({ "convert", dir / "lumen.vtp", "-o", dir / "out" });
  ASSERT_EQ(result.ExitCode, 0) << result.Output;
  EXPECT_NE(result.Output.find("cell data converted to point data"), std::string::npos) << result.Output;
  EXPECT_NE(result.Output.find("wss, Elevation_cells"), std::string::npos) << result.Output;
  const vtkISRScene scene = vtkISRScene::Load(dir / "out/scene.isr");
  for (const char* name : { "wss", "Elevation", "Elevation_cells" })
    EXPECT_GE(scene.FindAttribute(name), 0) << name;

  // The values are VTK's own cell-to-point averages.
  vtkNew<vtkCellDataToPointData> reference;
  reference->SetInputData(data);
  reference->Update();
  vtkDataArray* expected = reference->GetOutput()->GetPointData()->GetArray("wss");
  auto converted = ReadBin(scene.MeshPath(0, 0, 0));
  vtkDataArray* actual = converted->GetPointData()->GetArray("wss");
  ASSERT_NE(actual, nullptr);
  ASSERT_EQ(actual->GetNumberOfTuples(), expected->GetNumberOfTuples());
  for (vtkIdType i = 0; i < expected->GetNumberOfTuples(); ++i)
    ASSERT_FLOAT_EQ(
      static_cast<float>(actual->GetComponent(i, 0)), static_cast<float>(expected->GetComponent(i, 0)))
      << i;

  const auto skipped = RunIsr({ "convert", dir / "lumen.vtp", "-o", dir / "skipped", "--cell-data", "skip" });
  ASSERT_EQ(skipped.ExitCode, 0) << skipped.Output;
  EXPECT_EQ(skipped.Output.find("cell data"), std::string::npos) << skipped.Output;
  const vtkISRScene without = vtkISRScene::Load(dir / "skipped/scene.isr");
  EXPECT_LT(without.FindAttribute("wss"), 0);
  EXPECT_GE(without.FindAttribute("Elevation"), 0);
  const auto drop = RunIsr({ "convert", dir / "lumen.vtp", "-o", dir / "bad", "--cell-data", "drop" });
  EXPECT_EQ(drop.ExitCode, 2); // a usage error
  EXPECT_NE(drop.Output.find("--cell-data: drop not in {points,skip}"), std::string::npos) << drop.Output;
}

TEST(ConvertOptions, ASeriesSaysANoticeOnceWithTheNumberOfOtherFiles)
{
  ScratchDirectory dir;
  std::vector<std::string> files;
  for (int t = 0; t < 3; ++t)
  {
    auto data = Sphere();
    AddCellIndexArray(data, "wss");
    files.push_back("s" + std::to_string(t) + ".vtp");
    Write<vtkXMLPolyDataWriter>(data.Get(), dir / files.back());
  }
  WriteCollection(dir / "lumen.pvd", files);
  const auto result = RunIsr({ "convert", dir / "lumen.pvd", "-o", dir / "out" });
  ASSERT_EQ(result.ExitCode, 0) << result.Output;
  EXPECT_EQ(Count(result.Output, "cell data converted"), 1u) << result.Output;
  EXPECT_NE(result.Output.find("(and 2 other files of element \"lumen\")"), std::string::npos)
    << result.Output;
}

TEST(ConvertOptions, NonFiniteValuesAreCountedAndLocatedOrReplaced)
{
  ScratchDirectory dir;
  auto data = Sphere();
  vtkDataArray* elevation = data->GetPointData()->GetArray("Elevation");
  elevation->SetComponent(17, 0, std::numeric_limits<double>::quiet_NaN());
  elevation->SetComponent(40, 0, std::numeric_limits<double>::quiet_NaN());
  elevation->SetComponent(41, 0, std::numeric_limits<double>::infinity());
  Write<vtkXMLPolyDataWriter>(data.Get(), dir / "lumen.vtp");

  const auto refused = RunIsr({ "convert", dir / "lumen.vtp", "-o", dir / "out" });
  EXPECT_EQ(refused.ExitCode, 1);
  char where[128];
  double p[3];
  data->GetPoint(17, p);
  std::snprintf(where, sizeof(where), "the first at point 17 (%.6g, %.6g, %.6g)", p[0], p[1], p[2]);
  for (const std::string& expected : { std::string(dir / "lumen.vtp"), std::string("\"Elevation\" has 3 of "),
         std::string(where), std::string("--nan VALUE") })
    EXPECT_NE(refused.Output.find(expected), std::string::npos) << expected << "\n" << refused.Output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out")) << "a refused conversion leaves no folder";

  const auto replaced = RunIsr({ "convert", dir / "lumen.vtp", "-o", dir / "out", "--nan", "-1.5" });
  ASSERT_EQ(replaced.ExitCode, 0) << replaced.Output;
  EXPECT_NE(replaced.Output.find("replaced by -1.5"), std::string::npos) << replaced.Output;
  auto converted = ReadBin(vtkISRScene::Load(dir / "out/scene.isr").MeshPath(0, 0, 0));
  vtkDataArray* values = converted->GetPointData()->GetArray("Elevation");
  for (const vtkIdType i : { 17, 40, 41 })
    EXPECT_EQ(values->GetComponent(i, 0), -1.5) << i;
  EXPECT_EQ(values->GetComponent(18, 0), static_cast<float>(elevation->GetComponent(18, 0)));
  EXPECT_EQ(RunIsr({ "convert", dir / "lumen.vtp", "-o", dir / "o2", "--nan", "nan" }).ExitCode, 1);
}

TEST(ConvertOptions, UnitsAndTimesComeFromTheCommandLine)
{
  ScratchDirectory dir;
  auto data = Sphere();
  vtkNew<vtkFloatArray> velocity;
  velocity->SetName("Velocity");
  velocity->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
    velocity->InsertNextTuple3(1, 2, 3);
  data->GetPointData()->AddArray(velocity);
  std::vector<std::string> files;
  for (int t = 0; t < 3; ++t)
  {
    files.push_back("s" + std::to_string(t) + ".vtp");
    Write<vtkXMLPolyDataWriter>(data.Get(), dir / files.back());
  }
  WriteCollection(dir / "lumen.pvd", files);

  const auto result = RunIsr(
    { "convert", dir / "lumen.pvd", "-o", dir / "out", "--unit", "Elevation=Pa", "--unit", "Velocity=mm/s",
      "--length-unit", "mm", "--time-unit", "days", "--time", "0,2.5,7", "--axis", "0,1,0" });
  ASSERT_EQ(result.ExitCode, 0) << result.Output;
  const vtkISRScene scene = vtkISRScene::Load(dir / "out/scene.isr");
  EXPECT_EQ(scene.Axis, (std::array<double, 3>{ { 0.0, 1.0, 0.0 } }));
  EXPECT_EQ(scene.LengthUnit, "mm");
  EXPECT_EQ(scene.TimeUnit, "days");
  EXPECT_EQ(scene.Attributes[scene.FindAttribute("Elevation")].Unit, "Pa");
  for (const char* component : { "Velocity_0", "Velocity_2", "Velocity_magnitude" })
    EXPECT_EQ(scene.Attributes[scene.FindAttribute(component)].Unit, "mm/s") << component;
  ASSERT_EQ(scene.TimeSteps.size(), 3u);
  EXPECT_EQ(scene.TimeSteps[1].Time, 2.5);
  EXPECT_EQ(scene.TimeSteps[2].Time, 7.0);

  const auto stepped = RunIsr({ "convert", dir / "lumen.pvd", "-o", dir / "dt", "--dt", "0.25" });
  ASSERT_EQ(stepped.ExitCode, 0) << stepped.Output;
  EXPECT_EQ(vtkISRScene::Load(dir / "dt/scene.isr").TimeSteps[2].Time, 0.5);

  // A variant may not change the scene's units.
  const auto other = RunIsr({ "convert", dir / "lumen.pvd", "-o", dir / "out", "--variant", "clipped",
    "--length-unit", "m", "--time", "0,2.5,7" });
  EXPECT_EQ(other.ExitCode, 1);
  EXPECT_NE(other.Output.find("the length unit is \"mm\" there"), std::string::npos) << other.Output;
  const auto otherAxis = RunIsr({ "convert", dir / "lumen.pvd", "-o", dir / "out", "--variant", "clipped",
    "--axis", "1,0,0", "--time", "0,2.5,7" });
  EXPECT_EQ(otherAxis.ExitCode, 1);
  EXPECT_NE(otherAxis.Output.find("has another axis than this conversion's --axis"), std::string::npos)
    << otherAxis.Output;

  struct Refusal
  {
    std::vector<std::string> Arguments;
    std::string Message;
  };
  for (const Refusal& bad : std::vector<Refusal>{
         { { "--unit", "pressure=Pa" }, "no attribute \"pressure\" (the attributes: Elevation" },
         { { "--unit", "Pa" }, "is not NAME=UNIT" }, { { "--time", "0,1" }, "2 times for 3 time steps" },
         { { "--time", "0,2,1" }, "times must increase (1 follows 2)" },
         { { "--dt", "0" }, "must be positive" }, { { "--dt", "1", "--time", "0,1,2" }, "give one of them" },
         { { "--axis", "1,0" }, "option --axis: \"1,0\" is not three numbers X,Y,Z" },
         { { "--axis", "0,0,0" }, "option --axis: a direction cannot be zero" } })
  {
    std::vector<std::string> arguments{ "convert", dir / "lumen.pvd", "-o", dir / "refused" };
    arguments.insert(arguments.end(), bad.Arguments.begin(), bad.Arguments.end());
    const auto refused = RunIsr(arguments);
    EXPECT_EQ(refused.ExitCode, 1) << bad.Message;
    EXPECT_NE(refused.Output.find(bad.Message), std::string::npos) << refused.Output;
  }
}

TEST(ConvertOptions, ImageVolumesAreRefusedAndVolumeMeshesGiveTheirOuterSurface)
{
  ScratchDirectory dir;
  vtkNew<vtkImageData> image;
  image->SetDimensions(8, 8, 8);
  image->AllocateScalars(VTK_FLOAT, 1);
  Write<vtkXMLImageDataWriter>(image.Get(), dir / "volume.vti");
  const auto refused = RunIsr({ "convert", dir / "volume.vti", "-o", dir / "out" });
  EXPECT_EQ(refused.ExitCode, 1);
  for (const std::string& expected : { std::string(dir / "volume.vti"),
         std::string("a volume (image data, 8x8x8 points)"), std::string("Extract a surface") })
    EXPECT_NE(refused.Output.find(expected), std::string::npos) << refused.Output;

  vtkNew<vtkImageData> flat; // one point thick: a surface, converted as before
  flat->SetDimensions(8, 8, 1);
  flat->AllocateScalars(VTK_FLOAT, 1);
  Write<vtkXMLImageDataWriter>(flat.Get(), dir / "flat.vti");
  EXPECT_EQ(RunIsr({ "convert", dir / "flat.vti", "-o", dir / "flat" }).ExitCode, 0);

  // Two tetrahedra sharing a face: the outer surface is six triangles.
  vtkNew<vtkPoints> points;
  for (const auto& p :
    std::vector<std::array<double, 3>>{ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 1, 1 } })
    points->InsertNextPoint(p.data());
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  const vtkIdType first[4] = { 0, 1, 2, 3 }, second[4] = { 1, 2, 3, 4 };
  grid->InsertNextCell(VTK_TETRA, 4, first);
  grid->InsertNextCell(VTK_TETRA, 4, second);
  Write<vtkXMLUnstructuredGridWriter>(grid.Get(), dir / "tets.vtu");
  const auto reduced = RunIsr({ "convert", dir / "tets.vtu", "-o", dir / "tets" });
  ASSERT_EQ(reduced.ExitCode, 0) << reduced.Output;
  EXPECT_NE(
    reduced.Output.find("a volume mesh (2 solid cells): its outer surface is converted"), std::string::npos)
    << reduced.Output;
  EXPECT_EQ(ReadBin(vtkISRScene::Load(dir / "tets/scene.isr").MeshPath(0, 0, 0))->GetNumberOfPolys(), 6);
}

TEST(ConvertOptions, AnUnreadableFileIsOneLineNamingItAndTheCause)
{
  ScratchDirectory dir;
  std::ofstream(dir / "broken.vtp") << "<?xml version=\"1.0\"?><VTKFile type=\"PolyData\"><PolyData><Piece";
  const auto result = RunIsr({ "convert", dir / "broken.vtp", "-o", dir / "out" });
  EXPECT_EQ(result.ExitCode, 1);
  // VTK's own dump (timestamps, colour codes, the executive's request) stays out of it.
  EXPECT_EQ(
    result.Output, "isr convert: " + dir / "broken.vtp" +
                     ": cannot read: Error parsing XML in stream at line 1, column 56, byte index 56: "
                     "unclosed token\n");
}
