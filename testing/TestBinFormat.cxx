// BIN format: round trips, every rejection rule with a crafted file, zero-copy and lifetime.
#include "isrTestUtilities.h"

#include "vtkISRErrorCollector.h"

#include "vtkISRBinFile.h"
#include "vtkISRBinReader.h"
#include "vtkISRBinWriter.h"
#include "vtkISRZeroCopy.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataArraySelection.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

using isrTest::PatchHeader;
using isrTest::ScratchDirectory;

namespace
{
std::string OpenError(const std::string& path, const vtkISRBinFile::OpenOptions& options = {})
{
  try
  {
    vtkISRBinFile::Open(path, options);
  }
  catch (const std::exception& e)
  {
    return e.what();
  }
  return std::string();
}

std::string WriteOctahedron(const ScratchDirectory& dir, const std::string& name = "mesh.bin")
{
  const std::string path = dir / name;
  vtkISRBinWriter::WriteMesh(path, isrTest::MakeOctahedron().View());
  return path;
}

/// Address ranges of this process mapped from `path` (from /proc/self/maps).
std::vector<std::pair<std::uintptr_t, std::uintptr_t>> MappedRanges(const std::string& path)
{
  const std::string canonical = std::filesystem::canonical(path).string();
  std::ifstream maps("/proc/self/maps");
  std::vector<std::pair<std::uintptr_t, std::uintptr_t>> ranges;
  std::string line;
  while (std::getline(maps, line))
  {
    if (line.size() < canonical.size() ||
        line.compare(line.size() - canonical.size(), canonical.size(), canonical) != 0)
      continue;
    std::uintptr_t begin = 0, end = 0;
    char dash;
    std::istringstream(line) >> std::hex >> begin >> dash >> end;
    ranges.emplace_back(begin, end);
  }
  return ranges;
}
}

TEST(Checksum, Crc32cKnownVector)
{
  // The check value of CRC-32C (Castagnoli) for "123456789" (RFC 3720, appendix B.4).
  EXPECT_EQ(vtkISRChecksum::Crc32c("123456789", 9), 0xE3069283u);
  EXPECT_EQ(vtkISRChecksum::Crc32c("", 0), 0u);
  // Incremental use gives the same as one call.
  const std::uint32_t part = vtkISRChecksum::Crc32c("12345", 5);
  EXPECT_EQ(vtkISRChecksum::Crc32c("6789", 4, part), 0xE3069283u);
}

TEST(BinFormat, HeaderLayoutIsFixed)
{
  EXPECT_EQ(sizeof(vtkISRBinFormat::Header), 256u);
  EXPECT_EQ(offsetof(vtkISRBinFormat::Header, VertexCount), 16u);
  EXPECT_EQ(offsetof(vtkISRBinFormat::Header, Bounds), 32u);
  EXPECT_EQ(offsetof(vtkISRBinFormat::Header, AttributeName), 96u);
  EXPECT_EQ(offsetof(vtkISRBinFormat::Header, Arrays), 160u);
  EXPECT_EQ(offsetof(vtkISRBinFormat::Header, HeaderChecksum), 252u);
}

TEST(BinFormat, MeshRoundTrip)
{
  ScratchDirectory dir;
  const vtkISRMeshBuffer mesh = isrTest::MakeOctahedron(2.5);
  const std::string path = dir / "mesh.bin";
  vtkISRBinWriter::WriteMesh(path, mesh.View());
  auto file = vtkISRBinFile::Open(path);
  ASSERT_TRUE(file->IsMesh());
  EXPECT_EQ(file->GetVertexCount(), 6u);
  EXPECT_EQ(file->GetTriangleCount(), 8u);
  for (std::size_t i = 0; i < mesh.Positions.size(); ++i)
  {
    EXPECT_EQ(file->GetPositions()[i], mesh.Positions[i]);
    EXPECT_EQ(file->GetNormals()[i], mesh.Normals[i]);
  }
  for (std::size_t i = 0; i < mesh.Indices.size(); ++i)
    EXPECT_EQ(file->GetIndices()[i], mesh.Indices[i]);
  const double expected[6] = { -2.5, 2.5, -2.5, 2.5, -2.5, 2.5 };
  for (int i = 0; i < 6; ++i)
    EXPECT_EQ(file->GetHeader().Bounds[i], expected[i]);
  // Arrays start on 64-byte boundaries, in place in the file.
  for (const auto& ref : file->GetHeader().Arrays)
    EXPECT_EQ(ref.Offset % 64, 0u);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(file->GetPositions()) % 64, 0u);
  std::vector<std::string> problems;
  EXPECT_TRUE(file->VerifyPayload(problems)) << (problems.empty() ? "" : problems[0]);
}

TEST(BinFormat, AttributeRoundTrip)
{
  ScratchDirectory dir;
  const std::vector<float> values = { 0.5f, -1.25f, 3.0f, 7.5f, 0.0f, 2.0f };
  const std::string path = dir / "mesh.wss.bin";
  vtkISRBinWriter::WriteAttribute(path, "wss", values.data(), values.size());
  auto file = vtkISRBinFile::Open(path);
  ASSERT_TRUE(file->IsAttribute());
  EXPECT_EQ(file->GetAttributeName(), "wss");
  EXPECT_EQ(file->GetHeader().ValueRange[0], -1.25);
  EXPECT_EQ(file->GetHeader().ValueRange[1], 7.5);
  for (std::size_t i = 0; i < values.size(); ++i)
    EXPECT_EQ(file->GetValues()[i], values[i]);
}

TEST(BinFormat, ReadsByDefaultAndMappingGivesTheSameArrays)
{
  ScratchDirectory dir;
  const std::string path = WriteOctahedron(dir);
  auto read = vtkISRBinFile::Open(path);
  vtkISRBinFile::OpenOptions options;
  options.Mode = vtkISRMappedFile::Mode::Map;
  auto mapped = vtkISRBinFile::Open(path, options);
  EXPECT_FALSE(read->GetMapping()->IsMapped());
  EXPECT_TRUE(mapped->GetMapping()->IsMapped());
  EXPECT_EQ(0, std::memcmp(read->GetPositions(), mapped->GetPositions(), 6 * 3 * sizeof(float)));
}

TEST(BinFormat, WriterRejectsInvalidData)
{
  ScratchDirectory dir;
  vtkISRMeshBuffer mesh = isrTest::MakeOctahedron();
  mesh.Positions[4] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(vtkISRBinWriter::WriteMesh(dir / "nan.bin", mesh.View()), std::runtime_error);
  mesh = isrTest::MakeOctahedron();
  mesh.Indices[5] = 6;
  EXPECT_THROW(vtkISRBinWriter::WriteMesh(dir / "index.bin", mesh.View()), std::runtime_error);
  const float values[2] = { 1.0f, std::numeric_limits<float>::infinity() };
  EXPECT_THROW(vtkISRBinWriter::WriteAttribute(dir / "inf.bin", "a", values, 2), std::runtime_error);
  EXPECT_THROW(vtkISRBinWriter::WriteAttribute(dir / "name.bin", "", values, 1), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "nan.bin"));
}

struct Rejection
{
  const char* Name;
  std::function<void(const std::string& path)> Break;
  const char* ExpectedField;
};

// Readable test names in ctest instead of the parameter's bytes.
void PrintTo(const Rejection& rejection, std::ostream* os)
{
  *os << rejection.Name;
}

class BinRejection : public ::testing::TestWithParam<Rejection>
{
};

TEST_P(BinRejection, NamesTheFileAndTheField)
{
  ScratchDirectory dir;
  const std::string path = WriteOctahedron(dir);
  GetParam().Break(path);
  const std::string error = OpenError(path);
  ASSERT_FALSE(error.empty()) << "opened a broken file";
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find(GetParam().ExpectedField), std::string::npos) << error;
  // The header-only path rejects everything but the index check the same way.
  if (std::string(GetParam().ExpectedField) != "indices array: index")
  {
    EXPECT_THROW(vtkISRBinFile::ReadHeader(path), std::runtime_error);
  }
}

using Header = vtkISRBinFormat::Header;

INSTANTIATE_TEST_SUITE_P(EveryRule, BinRejection,
  ::testing::Values(
    Rejection{ "WrongMagic",
      [](const std::string& p) { PatchHeader(p, [](Header& h) { h.Magic[0] = 'X'; }); }, "magic" },
    Rejection{ "UnknownVersion",
      [](const std::string& p) { PatchHeader(p, [](Header& h) { h.Version = 3; }); }, "version" },
    Rejection{ "CorruptHeader",
      [](const std::string& p)
      {
        PatchHeader(
          p, [](Header& h) { h.Bounds[1] = 9.0; }, false);
      },
      "header checksum" },
    Rejection{
      "UnknownKind", [](const std::string& p) { PatchHeader(p, [](Header& h) { h.Kind = 7; }); }, "kind" },
    Rejection{ "Truncated",
      [](const std::string& p) { std::filesystem::resize_file(p, std::filesystem::file_size(p) - 4); },
      "outside the file" },
    Rejection{ "TrailingData",
      [](const std::string& p) { std::filesystem::resize_file(p, std::filesystem::file_size(p) + 64); },
      "file size" },
    Rejection{ "ShorterThanHeader", [](const std::string& p) { std::filesystem::resize_file(p, 100); },
      "shorter than the 256-byte header" },
    Rejection{ "VertexCountOverflow",
      [](const std::string& p) { PatchHeader(p, [](Header& h) { h.VertexCount = 1ull << 62; }); },
      "vertex count" },
    Rejection{ "TriangleCountOverflow",
      [](const std::string& p) { PatchHeader(p, [](Header& h) { h.TriangleCount = ~0ull / 4; }); },
      "triangle count" },
    Rejection{ "CountsDisagreeWithSizes",
      [](const std::string& p) { PatchHeader(p, [](Header& h) { h.VertexCount = 5; }); }, "positions array" },
    Rejection{ "OffsetOutsideFile",
      [](const std::string& p) { PatchHeader(p, [](Header& h) { h.Arrays[2].Offset = 1ull << 40; }); },
      "outside the file" },
    Rejection{ "OffsetNearOverflow",
      [](const std::string& p) { PatchHeader(p, [](Header& h) { h.Arrays[2].Offset = ~0ull - 63; }); },
      "outside the file" },
    Rejection{ "Misaligned",
      [](const std::string& p) { PatchHeader(p, [](Header& h) { h.Arrays[1].Offset += 4; }); }, "aligned" },
    Rejection{ "OverlappingArrays",
      [](const std::string& p)
      { PatchHeader(p, [](Header& h) { h.Arrays[1].Offset = h.Arrays[0].Offset; }); },
      "overlaps" },
    Rejection{ "NonFiniteBounds",
      [](const std::string& p)
      { PatchHeader(p, [](Header& h) { h.Bounds[3] = std::numeric_limits<double>::quiet_NaN(); }); },
      "bounds" },
    Rejection{ "IndexOutOfRange",
      [](const std::string& p)
      {
        std::vector<char> bytes = isrTest::ReadBytes(p);
        Header h;
        std::memcpy(&h, bytes.data(), sizeof(h));
        const std::uint32_t bad = 6;
        std::memcpy(bytes.data() + h.Arrays[0].Offset + 4 * 7, &bad, 4);
        isrTest::WriteBytes(p, bytes);
      },
      "indices array: index" }),
  [](const ::testing::TestParamInfo<Rejection>& info) { return std::string(info.param.Name); });

TEST(BinFormat, MissingFileNamesTheFile)
{
  const std::string error = OpenError("/nonexistent/mesh.bin");
  EXPECT_NE(error.find("/nonexistent/mesh.bin"), std::string::npos) << error;
}

TEST(BinFormat, PayloadCorruptionIsFoundByVerifyNotByOpen)
{
  ScratchDirectory dir;
  const std::string path = WriteOctahedron(dir);
  std::vector<char> bytes = isrTest::ReadBytes(path);
  bytes[bytes.size() - 3] ^= 0x10; // a normal's byte: still finite, but the checksum differs
  isrTest::WriteBytes(path, bytes);
  auto file = vtkISRBinFile::Open(path);
  std::vector<std::string> problems;
  EXPECT_FALSE(file->VerifyPayload(problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("payload checksum"), std::string::npos);
}

TEST(BinFormat, VerifyFindsNonFinitePositions)
{
  ScratchDirectory dir;
  const std::string path = WriteOctahedron(dir);
  std::vector<char> bytes = isrTest::ReadBytes(path);
  Header h;
  std::memcpy(&h, bytes.data(), sizeof(h));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(bytes.data() + h.Arrays[1].Offset + 8, &nan, 4);
  isrTest::WriteBytes(path, bytes);
  vtkISRBinFile::OpenOptions unchecked;
  unchecked.CheckFinite = false;
  std::vector<std::string> problems;
  vtkISRBinFile::Open(path, unchecked)->VerifyPayload(problems);
  bool found = false;
  for (const auto& p : problems)
    found = found || p.find("non-finite coordinates") != std::string::npos;
  EXPECT_TRUE(found);
}

TEST(BinFormat, OpenRefusesNonFiniteArrays)
{
  // Byte offset into the array, the array slot, and the message Open must give.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  struct Case
  {
    int Slot;
    std::size_t Byte;
    float Value;
    const char* Expected;
  };
  for (const Case& c : { Case{ 1, 8, nan, "positions array: non-finite value at vertex 0 component 2" },
         Case{ 1, 12 * 5, -inf, "positions array: non-finite value at vertex 5 component 0" },
         Case{ 2, 12 * 3 + 4, nan, "normals array: non-finite value at vertex 3 component 1" } })
  {
    ScratchDirectory dir;
    const std::string path = WriteOctahedron(dir);
    std::vector<char> bytes = isrTest::ReadBytes(path);
    Header h;
    std::memcpy(&h, bytes.data(), sizeof(h));
    std::memcpy(bytes.data() + h.Arrays[c.Slot].Offset + c.Byte, &c.Value, 4);
    isrTest::WriteBytes(path, bytes);
    for (const auto mode : { vtkISRMappedFile::Mode::Map, vtkISRMappedFile::Mode::Read })
    {
      vtkISRBinFile::OpenOptions options;
      options.Mode = mode;
      const std::string error = OpenError(path, options);
      EXPECT_NE(error.find(path + ": " + c.Expected), std::string::npos) << error;
    }
  }

  ScratchDirectory dir;
  const std::vector<float> values{ 1.0f, 2.0f, nan, 4.0f, 5.0f, 6.0f };
  // The writer refuses to write a NaN; patch one in after writing finite values.
  std::vector<float> finite = values;
  finite[2] = 3.0f;
  vtkISRBinWriter::WriteAttribute(dir / "mesh.wss.bin", "wss", finite.data(), finite.size());
  std::vector<char> bytes = isrTest::ReadBytes(dir / "mesh.wss.bin");
  Header h;
  std::memcpy(&h, bytes.data(), sizeof(h));
  std::memcpy(bytes.data() + h.Arrays[3].Offset + 8, &nan, 4);
  isrTest::WriteBytes(dir / "mesh.wss.bin", bytes);
  const std::string error = OpenError(dir / "mesh.wss.bin");
  EXPECT_NE(error.find("values array: non-finite value at vertex 2"), std::string::npos) << error;
}

TEST(ZeroCopy, PolyDataUsesTheMappingInPlace)
{
  ScratchDirectory dir;
  const std::string path = WriteOctahedron(dir);
  const std::vector<float> values(6, 1.5f);
  vtkISRBinWriter::WriteAttribute(dir / "mesh.wss.bin", "wss", values.data(), values.size());
  const std::size_t lentBefore = vtkISRZeroCopy::GetLentCount();
  std::weak_ptr<vtkISRMappedFile> mapping;
  {
    auto mesh = vtkISRBinFile::Open(path);
    auto wss = vtkISRBinFile::Open(dir / "mesh.wss.bin");
    mapping = mesh->GetMapping();
    auto polydata = vtkISRZeroCopy::MakePolyData(mesh, { wss });
    const auto* begin = mesh->GetMapping()->GetData();
    const auto* end = begin + mesh->GetMapping()->GetSize();
    const auto* points =
      static_cast<const std::uint8_t*>(polydata->GetPoints()->GetData()->GetVoidPointer(0));
    const auto* normals =
      static_cast<const std::uint8_t*>(polydata->GetPointData()->GetNormals()->GetVoidPointer(0));
    EXPECT_TRUE(points >= begin && points < end);
    EXPECT_TRUE(normals >= begin && normals < end);
    EXPECT_EQ(polydata->GetPolys()->GetNumberOfCells(), 8);
    EXPECT_TRUE(polydata->GetPolys()->IsStorage64Bit() == false);
    EXPECT_EQ(polydata->GetPointData()->GetArray("wss")->GetComponent(3, 0), 1.5);
    mesh.reset();
    wss.reset();
    // The polydata alone keeps the mapping alive.
    EXPECT_FALSE(mapping.expired());
    EXPECT_GT(vtkISRZeroCopy::GetLentCount(), lentBefore);
  }
  EXPECT_TRUE(mapping.expired());
  EXPECT_EQ(vtkISRZeroCopy::GetLentCount(), lentBefore);
}

TEST(ZeroCopy, ArraysCarryTheRangesVTKWouldCompute)
{
  // Enough vertices for several chunks of Open()'s finite check, values of both signs.
  ScratchDirectory dir;
  const std::uint64_t vertices = 40000;
  std::vector<float> positions(3 * vertices), normals(3 * vertices), values(vertices);
  std::uint32_t state = 12345;
  auto next = [&state](float low, float high)
  {
    state = state * 1664525u + 1013904223u;
    return low + (high - low) * static_cast<float>(state >> 8) / static_cast<float>(1u << 24);
  };
  for (std::uint64_t i = 0; i < 3 * vertices; ++i)
  {
    positions[i] = next(-5.0f, 7.0f);
    normals[i] = next(-1.0f, 1.0f);
  }
  for (auto& value : values)
    value = next(-3.0f, 9.0f);
  isrTest::WriteTriplesMesh(dir / "mesh.bin", positions, normals);
  vtkISRBinWriter::WriteAttribute(dir / "mesh.wss.bin", "wss", values.data(), values.size());

  for (const auto mode : { vtkISRMappedFile::Mode::Map, vtkISRMappedFile::Mode::Read })
  {
    vtkISRBinFile::OpenOptions options;
    options.Mode = mode;
    options.ComputeRanges = true;
    auto polydata = vtkISRZeroCopy::MakePolyData(
      vtkISRBinFile::Open(dir / "mesh.bin", options), { vtkISRBinFile::Open(dir / "mesh.wss.bin", options) });
    for (vtkDataArray* array : { polydata->GetPoints()->GetData(), polydata->GetPointData()->GetNormals(),
           polydata->GetPointData()->GetArray("wss") })
    {
      const int components = array->GetNumberOfComponents();
      // Cached before anyone asked, and what VTK computes from the same values.
      ASSERT_TRUE(array->GetInformation()->Has(vtkDataArray::PER_COMPONENT())) << array->GetName();
      ASSERT_TRUE(array->GetInformation()->Has(vtkDataArray::PER_FINITE_COMPONENT())) << array->GetName();
      if (components > 1)
      {
        ASSERT_TRUE(array->GetInformation()->Has(vtkDataArray::L2_NORM_RANGE())) << array->GetName();
      }
      vtkNew<vtkFloatArray> fresh;
      fresh->SetNumberOfComponents(components);
      fresh->SetNumberOfTuples(array->GetNumberOfTuples());
      std::memcpy(fresh->GetVoidPointer(0), array->GetVoidPointer(0),
        sizeof(float) * components * static_cast<std::size_t>(array->GetNumberOfTuples()));
      for (int c = -1; c < components; ++c)
      {
        double cached[2], computed[2];
        array->GetRange(cached, c);
        fresh->GetRange(computed, c);
        EXPECT_EQ(cached[0], computed[0]) << array->GetName() << " component " << c;
        EXPECT_EQ(cached[1], computed[1]) << array->GetName() << " component " << c;
        array->GetFiniteRange(cached, c);
        fresh->GetFiniteRange(computed, c);
        EXPECT_EQ(cached[0], computed[0]) << array->GetName() << " finite, component " << c;
        EXPECT_EQ(cached[1], computed[1]) << array->GetName() << " finite, component " << c;
      }
    }
  }
  // Without the finite check, or by default, the ranges are unknown: VTK computes them when asked.
  vtkISRBinFile::OpenOptions unchecked;
  unchecked.CheckFinite = false;
  unchecked.ComputeRanges = true;
  for (const auto& options : { unchecked, vtkISRBinFile::OpenOptions{} })
  {
    auto polydata = vtkISRZeroCopy::MakePolyData(vtkISRBinFile::Open(dir / "mesh.bin", options));
    EXPECT_FALSE(
      polydata->GetPointData()->GetNormals()->GetInformation()->Has(vtkDataArray::PER_COMPONENT()));
  }
}

TEST(ZeroCopy, AttributeLengthMismatchIsRejected)
{
  ScratchDirectory dir;
  const std::string path = WriteOctahedron(dir);
  const std::vector<float> values(5, 1.0f);
  vtkISRBinWriter::WriteAttribute(dir / "mesh.wss.bin", "wss", values.data(), values.size());
  try
  {
    vtkISRZeroCopy::MakePolyData(vtkISRBinFile::Open(path), { vtkISRBinFile::Open(dir / "mesh.wss.bin") });
    FAIL() << "accepted an attribute of 5 values for 6 vertices";
  }
  catch (const std::exception& e)
  {
    EXPECT_NE(std::string(e.what()).find("mesh.wss.bin: vertex count"), std::string::npos) << e.what();
  }
}

TEST(BinReader, ReadsMeshAndSelectedAttributesZeroCopy)
{
  ScratchDirectory dir;
  const std::string path = WriteOctahedron(dir);
  const std::vector<float> wss = { 1, 2, 3, 4, 5, 6 }, other = { 6, 5, 4, 3, 2, 1 };
  vtkISRBinWriter::WriteAttribute(dir / "mesh.wss.bin", "wss", wss.data(), wss.size());
  vtkISRBinWriter::WriteAttribute(dir / "mesh.thickness.bin", "thickness", other.data(), other.size());
  // A proxy and its attribute next to the mesh are not attributes of the mesh.
  vtkISRBinWriter::WriteMesh(dir / "mesh.proxy.bin", isrTest::MakeOctahedron().View());
  vtkISRBinWriter::WriteAttribute(dir / "mesh.proxy.wss.bin", "wss", wss.data(), wss.size());

  vtkNew<vtkISRBinReader> reader;
  EXPECT_FALSE(reader->GetUseMemoryMap()) << "files are read into memory by default";
  reader->UseMemoryMapOn(); // zero-copy from the mapping, checked below
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  ASSERT_EQ(reader->GetAttributeSelection()->GetNumberOfArrays(), 2);
  reader->GetAttributeSelection()->DisableArray("thickness");
  reader->Update();
  vtkPolyData* output = reader->GetOutput();
  EXPECT_EQ(output->GetNumberOfPoints(), 6);
  EXPECT_EQ(output->GetNumberOfPolys(), 8);
  ASSERT_NE(output->GetPointData()->GetNormals(), nullptr);
  EXPECT_STREQ(output->GetPointData()->GetNormals()->GetName(), "Normals");
  ASSERT_NE(output->GetPointData()->GetArray("wss"), nullptr);
  EXPECT_EQ(output->GetPointData()->GetArray("thickness"), nullptr);
  EXPECT_EQ(output->GetPointData()->GetArray("wss")->GetComponent(2, 0), 3.0);

  // Zero copy: the points array lies inside a mapping of the file.
  const auto address = reinterpret_cast<std::uintptr_t>(output->GetPoints()->GetData()->GetVoidPointer(0));
  bool inside = false;
  for (const auto& range : MappedRanges(path))
    inside = inside || (address >= range.first && address < range.second);
  EXPECT_TRUE(inside) << "the points were copied out of the mapping";

  reader->GetAttributeSelection()->EnableArray("thickness");
  reader->Update();
  EXPECT_NE(reader->GetOutput()->GetPointData()->GetArray("thickness"), nullptr);
}

TEST(BinReader, ReportsErrorsInsteadOfCrashing)
{
  ScratchDirectory dir;
  const std::string path = WriteOctahedron(dir);
  PatchHeader(path, [](Header& h) { h.VertexCount = 1ull << 40; });
  vtkNew<vtkISRBinReader> reader;
  reader->SetFileName(path.c_str());
  vtkISRErrorCollector errors;
  errors.Observe(reader);
  EXPECT_EQ(reader->GetExecutive()->Update(), 0);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_NE(errors.Joined().find(path + ": vertex count"), std::string::npos) << errors.Joined();
}
