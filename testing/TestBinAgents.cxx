// BIN version 2, agents: round trips through the writer, the file, the zero-copy polydata and
// the reader; version 1 files as before; every rule an agents file adds, with a crafted file.
#include "isrTestUtilities.h"

#include "vtkISRBinFile.h"
#include "vtkISRBinReader.h"
#include "vtkISRBinWriter.h"
#include "vtkISRZeroCopy.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataArraySelection.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

using isrTest::PatchHeader;
using isrTest::ScratchDirectory;

namespace
{
const std::vector<float> Centers = { 0, 0, 0, 1, 2, 3, -4, 5, 0.5f };
const std::vector<float> Radii = { 0.25f, 0.5f, 0.125f };

std::string WriteAgents(const ScratchDirectory& dir, const std::string& name = "agents.bin")
{
  const std::string path = dir / name;
  vtkISRBinWriter::WriteAgents(path, Centers.data(), Radii.data(), Radii.size());
  return path;
}

std::string OpenError(const std::string& path)
{
  try
  {
    vtkISRBinFile::Open(path);
  }
  catch (const std::exception& e)
  {
    return e.what();
  }
  return std::string();
}

/// Overwrites float `index` of array `slot` in the file (the header, its checksums, unchanged).
void PatchFloat(const std::string& path, std::uint32_t slot, std::size_t index, float value)
{
  std::vector<char> bytes = isrTest::ReadBytes(path);
  vtkISRBinFormat::Header header;
  std::memcpy(&header, bytes.data(), sizeof(header));
  std::memcpy(bytes.data() + header.Arrays[slot].Offset + 4 * index, &value, 4);
  isrTest::WriteBytes(path, bytes);
}
}

TEST(BinAgents, AFileOfAgentsIsVersionTwoWithItsCentresRadiiBoundsAndRadiusRange)
{
  ScratchDirectory dir;
  const auto file = vtkISRBinFile::Open(WriteAgents(dir));
  const vtkISRBinFormat::Header& header = file->GetHeader();
  EXPECT_EQ(header.Version, 2u);
  EXPECT_TRUE(file->IsAgents());
  EXPECT_FALSE(file->IsMesh());
  EXPECT_FALSE(file->IsAttribute());
  EXPECT_EQ(file->GetVertexCount(), 3u);
  EXPECT_EQ(file->GetTriangleCount(), 0u);
  const double bounds[6] = { -4, 1, 0, 5, 0, 3 };
  for (int i = 0; i < 6; ++i)
    EXPECT_EQ(header.Bounds[i], bounds[i]) << i;
  EXPECT_EQ(header.ValueRange[0], 0.125);
  EXPECT_EQ(header.ValueRange[1], 0.5);
  EXPECT_EQ(std::vector<float>(file->GetPositions(), file->GetPositions() + 9), Centers);
  EXPECT_EQ(std::vector<float>(file->GetValues(), file->GetValues() + 3), Radii);
  EXPECT_EQ(header.Arrays[vtkISRBinFormat::SlotIndices].Size, 0u);
  EXPECT_EQ(header.Arrays[vtkISRBinFormat::SlotNormals].Size, 0u);
  std::vector<std::string> problems;
  EXPECT_TRUE(file->VerifyPayload(problems)) << (problems.empty() ? "" : problems[0]);
}

TEST(BinAgents, MeshesAndAttributesAreStillWrittenAndReadAsVersionOne)
{
  ScratchDirectory dir;
  const std::string mesh = dir / "mesh.bin";
  vtkISRBinWriter::WriteMesh(mesh, isrTest::MakeOctahedron().View());
  const std::vector<float> values(6, 1.0f);
  const std::string attribute = dir / "mesh.wss.bin";
  vtkISRBinWriter::WriteAttribute(attribute, "wss", values.data(), values.size());
  EXPECT_EQ(vtkISRBinFile::Open(mesh)->GetHeader().Version, 1u);
  EXPECT_EQ(vtkISRBinFile::Open(attribute)->GetHeader().Version, 1u);
  // A version 1 reader's checks still hold for them: the version byte is the only one that says.
  std::vector<char> bytes = isrTest::ReadBytes(mesh);
  EXPECT_EQ(bytes[8], 1);
  // A mesh that says version 2 is valid too (version 2 only adds a kind).
  PatchHeader(mesh, [](vtkISRBinFormat::Header& h) { h.Version = 2; });
  EXPECT_TRUE(vtkISRBinFile::Open(mesh)->IsMesh());
}

TEST(BinAgents, TheZeroCopyPolyDataHasTheCentresAVertexEachAndTheRadii)
{
  ScratchDirectory dir;
  const auto file = vtkISRBinFile::Open(WriteAgents(dir));
  const std::vector<float> types = { 4, 4, 6 };
  const std::string typesPath = dir / "agents.typeId.bin";
  vtkISRBinWriter::WriteAttribute(typesPath, "typeId", types.data(), types.size());
  vtkSmartPointer<vtkPolyData> agents =
    vtkISRZeroCopy::MakeAgentsPolyData(file, { vtkISRBinFile::Open(typesPath) });
  ASSERT_EQ(agents->GetNumberOfPoints(), 3);
  EXPECT_EQ(agents->GetNumberOfVerts(), 3);
  EXPECT_EQ(agents->GetNumberOfPolys(), 0);
  EXPECT_EQ(
    agents->GetPoints()->GetData()->GetVoidPointer(0), static_cast<const void*>(file->GetPositions()));
  vtkDataArray* radius = agents->GetPointData()->GetArray("radius");
  ASSERT_NE(radius, nullptr);
  EXPECT_EQ(radius->GetComponent(1, 0), 0.5);
  EXPECT_EQ(agents->GetPointData()->GetScalars(), nullptr) << "radius is not coloured by by default";
  ASSERT_NE(agents->GetPointData()->GetArray("typeId"), nullptr);
  EXPECT_EQ(agents->GetPointData()->GetArray("typeId")->GetComponent(2, 0), 6.0);
  // An attribute may not stand in for the radii, which were checked on open.
  const std::string radiusPath = dir / "agents.radius.bin";
  vtkISRBinWriter::WriteAttribute(radiusPath, "radius", types.data(), types.size());
  try
  {
    vtkISRZeroCopy::MakeAgentsPolyData(file, { vtkISRBinFile::Open(radiusPath) });
    ADD_FAILURE() << "an attribute replaced the radii";
  }
  catch (const std::exception& e)
  {
    EXPECT_NE(std::string(e.what()).find(radiusPath + ": attribute name: \"radius\""), std::string::npos)
      << e.what();
  }
  vtkIdType size;
  const vtkIdType* points;
  agents->GetVerts()->GetCellAtId(2, size, points);
  ASSERT_EQ(size, 1);
  EXPECT_EQ(points[0], 2);

  // A mesh where agents are expected, and an attribute of another length, are named.
  vtkISRBinWriter::WriteMesh(dir / "mesh.bin", isrTest::MakeOctahedron().View());
  try
  {
    vtkISRZeroCopy::MakeAgentsPolyData(vtkISRBinFile::Open(dir / "mesh.bin"));
    ADD_FAILURE() << "a mesh made agents";
  }
  catch (const std::exception& e)
  {
    EXPECT_NE(std::string(e.what()).find("kind: mesh, where agents were expected"), std::string::npos)
      << e.what();
  }
  const std::vector<float> four = { 1, 2, 3, 4 };
  vtkISRBinWriter::WriteAttribute(dir / "agents.age.bin", "age", four.data(), four.size());
  EXPECT_THROW(vtkISRZeroCopy::MakeAgentsPolyData(file, { vtkISRBinFile::Open(dir / "agents.age.bin") }),
    std::runtime_error);
}

TEST(BinAgents, TheBinReaderReadsAgentsAndTheirAttributes)
{
  ScratchDirectory dir;
  const std::string path = WriteAgents(dir);
  const std::vector<float> types = { 4, 4, 6 };
  vtkISRBinWriter::WriteAttribute(dir / "agents.typeId.bin", "typeId", types.data(), types.size());
  vtkNew<vtkISRBinReader> reader;
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  ASSERT_EQ(reader->GetAttributeSelection()->GetNumberOfArrays(), 1);
  reader->Update();
  vtkPolyData* output = reader->GetOutput();
  EXPECT_EQ(output->GetNumberOfPoints(), 3);
  EXPECT_EQ(output->GetNumberOfVerts(), 3);
  ASSERT_NE(output->GetPointData()->GetArray("radius"), nullptr);
  ASSERT_NE(output->GetPointData()->GetArray("typeId"), nullptr);
  double bounds[6];
  output->GetBounds(bounds);
  EXPECT_EQ(bounds[0], -4.0);
  EXPECT_EQ(bounds[5], 3.0);
}

TEST(BinAgents, TheWriterRefusesRadiiNotAboveZeroAndNonFiniteCentresNamingTheFileAndAgent)
{
  ScratchDirectory dir;
  for (const float radius :
    { 0.0f, -1.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity() })
  {
    std::vector<float> radii = Radii;
    radii[1] = radius;
    const std::string path = dir / "bad.bin";
    try
    {
      vtkISRBinWriter::WriteAgents(path, Centers.data(), radii.data(), radii.size());
      ADD_FAILURE() << "wrote the radius " << radius;
    }
    catch (const std::exception& e)
    {
      EXPECT_NE(std::string(e.what()).find(path + ": agent 1 has the radius"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(path));
  }
  std::vector<float> centers = Centers;
  centers[7] = std::numeric_limits<float>::infinity();
  EXPECT_THROW(vtkISRBinWriter::WriteAgents(dir / "bad.bin", centers.data(), Radii.data(), Radii.size()),
    std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.bin"));
}

TEST(BinAgents, EachRuleOfAnAgentsFileRefusesItNamingTheFileAndTheField)
{
  using Header = vtkISRBinFormat::Header;
  struct Case
  {
    const char* Name;
    std::function<void(const std::string&)> Break;
    const char* Expected;
  };
  const Case cases[] = {
    { "version 1", [](const std::string& p) { PatchHeader(p, [](Header& h) { h.Version = 1; }); },
      "kind: agents needs version 2, the file is version 1" },
    { "triangles", [](const std::string& p) { PatchHeader(p, [](Header& h) { h.TriangleCount = 1; }); },
      "triangle count: must be 0 in an agents file" },
    { "zero radius in the header",
      [](const std::string& p) { PatchHeader(p, [](Header& h) { h.ValueRange[0] = 0; }); },
      "value range: the smallest radius is 0" },
    { "NaN radius range",
      [](const std::string& p)
      { PatchHeader(p, [](Header& h) { h.ValueRange[1] = std::numeric_limits<double>::quiet_NaN(); }); },
      "value range: non-finite radius" },
    { "inverted bounds", [](const std::string& p) { PatchHeader(p, [](Header& h) { h.Bounds[0] = 9; }); },
      "bounds: minimum greater than maximum" },
    { "zero radius in the data",
      [](const std::string& p) { PatchFloat(p, vtkISRBinFormat::SlotValues, 2, 0.0f); },
      "radii array: the smallest radius is 0" },
    { "NaN radius in the data",
      [](const std::string& p)
      { PatchFloat(p, vtkISRBinFormat::SlotValues, 0, std::numeric_limits<float>::quiet_NaN()); },
      "radii array: non-finite value at vertex 0" },
    { "NaN centre",
      [](const std::string& p)
      { PatchFloat(p, vtkISRBinFormat::SlotPositions, 4, std::numeric_limits<float>::quiet_NaN()); },
      "positions array: non-finite value at vertex 1 component 1" },
    { "normals given", [](const std::string& p) { PatchHeader(p, [](Header& h) { h.Arrays[2].Size = 36; }); },
      "normals array: size 36 where the header counts say 0" },
  };
  for (const Case& broken : cases)
  {
    ScratchDirectory dir;
    const std::string path = WriteAgents(dir);
    broken.Break(path);
    const std::string error = OpenError(path);
    EXPECT_NE(error.find(path + ": "), std::string::npos) << broken.Name << ": " << error;
    EXPECT_NE(error.find(broken.Expected), std::string::npos) << broken.Name << ": " << error;
  }
}

TEST(BinAgents, VerifyFindsRadiiOutsideTheHeadersRangeAndACorruptPayload)
{
  ScratchDirectory dir;
  const std::string path = WriteAgents(dir);
  PatchFloat(path, vtkISRBinFormat::SlotValues, 0, 4.0f); // above the header's 0.5
  const auto file = vtkISRBinFile::Open(path);
  std::vector<std::string> problems;
  EXPECT_FALSE(file->VerifyPayload(problems));
  bool checksum = false, range = false;
  for (const std::string& problem : problems)
  {
    checksum |= problem.find("payload checksum: mismatch") != std::string::npos;
    range |= problem.find("values array: radii outside the header's range") != std::string::npos;
  }
  EXPECT_TRUE(checksum);
  EXPECT_TRUE(range);
}
