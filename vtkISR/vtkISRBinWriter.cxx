#include "vtkISRBinWriter.h"

#include "vtkISRChecksum.h"
#include "vtkISRReplaceFile.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace
{
using namespace vtkISRBinFormat;

struct Payload
{
  const void* Data[SlotCount] = {};
};

std::uint64_t AlignUp(std::uint64_t value)
{
  return (value + ArrayAlignment - 1) / ArrayAlignment * ArrayAlignment;
}

Header MakeBaseHeader(std::uint32_t kind, std::uint64_t vertexCount, std::uint64_t triangleCount)
{
  Header header{};
  std::memcpy(header.Magic, Magic, sizeof(Magic));
  header.Version = VersionFor(kind);
  header.Kind = kind;
  header.VertexCount = vertexCount;
  header.TriangleCount = triangleCount;
  return header;
}

void LayOutArrays(Header& header)
{
  std::uint64_t offset = HeaderSize;
  for (std::uint32_t slot = 0; slot < SlotCount; ++slot)
  {
    const std::uint64_t size = ExpectedElements(header, slot) * SlotElementBytes(slot);
    if (size == 0)
    {
      continue;
    }
    offset = AlignUp(offset);
    header.Arrays[slot] = { offset, size };
    offset += size;
  }
}

void Finish(Header& header, const Payload& payload)
{
  std::uint32_t crc = 0;
  for (std::uint32_t slot = 0; slot < SlotCount; ++slot)
  {
    if (header.Arrays[slot].Size)
    {
      crc = vtkISRChecksum::Crc32c(payload.Data[slot], header.Arrays[slot].Size, crc);
    }
  }
  header.PayloadChecksum = crc;
  header.Flags |= FlagPayloadChecksum;
  header.HeaderChecksum = ComputeHeaderChecksum(header);
}

void WriteFile(const std::string& path, const Header& header, const Payload& payload)
{
  vtkISRReplaceFile::Write(path,
    [&](std::FILE* file)
    {
      static const char zeros[ArrayAlignment] = {};
      bool ok = std::fwrite(&header, sizeof(header), 1, file) == 1;
      std::uint64_t position = HeaderSize;
      for (std::uint32_t slot = 0; ok && slot < SlotCount; ++slot)
      {
        const ArrayRef& ref = header.Arrays[slot];
        if (ref.Size == 0)
          continue;
        ok = std::fwrite(zeros, 1, ref.Offset - position, file) == ref.Offset - position;
        ok = ok && std::fwrite(payload.Data[slot], 1, ref.Size, file) == ref.Size;
        position = ref.Offset + ref.Size;
      }
      return ok;
    });
}
}

vtkISRBinFormat::Header vtkISRBinWriter::MakeMeshHeader(const MeshView& mesh)
{
  if (mesh.VertexCount > MaxVertexCount)
  {
    throw std::runtime_error("vertex count " + std::to_string(mesh.VertexCount) + " exceeds the BIN limit");
  }
  if (mesh.TriangleCount > MaxTriangleCount)
  {
    throw std::runtime_error(
      "triangle count " + std::to_string(mesh.TriangleCount) + " exceeds the BIN limit");
  }
  if (mesh.VertexCount > 0 && (!mesh.Positions || !mesh.Normals))
  {
    throw std::runtime_error("positions and normals are required");
  }
  if (mesh.TriangleCount > 0 && !mesh.Indices)
  {
    throw std::runtime_error("indices are required");
  }
  Header header = MakeBaseHeader(KindMesh, mesh.VertexCount, mesh.TriangleCount);
  double* b = header.Bounds;
  if (mesh.VertexCount == 0)
  {
    std::fill(b, b + 6, 0.0);
  }
  else
  {
    for (int c = 0; c < 3; ++c)
    {
      b[2 * c] = std::numeric_limits<double>::infinity();
      b[2 * c + 1] = -std::numeric_limits<double>::infinity();
    }
    for (std::uint64_t i = 0; i < mesh.VertexCount; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        const float v = mesh.Positions[3 * i + c];
        if (!std::isfinite(v))
        {
          throw std::runtime_error("vertex " + std::to_string(i) + " has a non-finite coordinate");
        }
        if (!std::isfinite(mesh.Normals[3 * i + c]))
        {
          throw std::runtime_error("vertex " + std::to_string(i) + " has a non-finite normal");
        }
        b[2 * c] = std::min(b[2 * c], static_cast<double>(v));
        b[2 * c + 1] = std::max(b[2 * c + 1], static_cast<double>(v));
      }
    }
  }
  for (std::uint64_t i = 0; i < mesh.TriangleCount * 3; ++i)
  {
    if (mesh.Indices[i] >= mesh.VertexCount)
    {
      throw std::runtime_error("index " + std::to_string(mesh.Indices[i]) + " of triangle " +
                               std::to_string(i / 3) + " is not below the vertex count " +
                               std::to_string(mesh.VertexCount));
    }
  }
  LayOutArrays(header);
  return header;
}

void vtkISRBinWriter::WriteMesh(const std::string& path, const MeshView& mesh)
{
  Header header;
  try
  {
    header = MakeMeshHeader(mesh);
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error(path + ": " + e.what());
  }
  Payload payload;
  payload.Data[SlotIndices] = mesh.Indices;
  payload.Data[SlotPositions] = mesh.Positions;
  payload.Data[SlotNormals] = mesh.Normals;
  Finish(header, payload);
  WriteFile(path, header, payload);
}

void vtkISRBinWriter::WriteAttribute(
  const std::string& path, const std::string& name, const float* values, std::uint64_t count)
{
  if (name.empty() || name.size() >= AttributeNameSize)
  {
    throw std::runtime_error(path + ": attribute name must have 1 to 63 bytes");
  }
  if (count > MaxVertexCount)
  {
    throw std::runtime_error(path + ": value count exceeds the BIN limit");
  }
  Header header = MakeBaseHeader(KindAttribute, count, 0);
  std::memcpy(header.AttributeName, name.data(), name.size());
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  for (std::uint64_t i = 0; i < count; ++i)
  {
    if (!std::isfinite(values[i]))
    {
      throw std::runtime_error(
        path + ": attribute '" + name + "' value " + std::to_string(i) + " is not finite");
    }
    low = std::min(low, static_cast<double>(values[i]));
    high = std::max(high, static_cast<double>(values[i]));
  }
  header.ValueRange[0] = count ? low : 0.0;
  header.ValueRange[1] = count ? high : 0.0;
  LayOutArrays(header);
  Payload payload;
  payload.Data[SlotValues] = values;
  Finish(header, payload);
  WriteFile(path, header, payload);
}

vtkISRBinFormat::Header vtkISRBinWriter::MakeAgentsHeader(
  const float* centers, const float* radii, std::uint64_t count)
{
  if (count > MaxVertexCount)
    throw std::runtime_error("agent count " + std::to_string(count) + " exceeds the BIN limit");
  if (count > 0 && (!centers || !radii))
    throw std::runtime_error("centres and radii are required");
  Header header = MakeBaseHeader(KindAgents, count, 0);
  double* b = header.Bounds;
  for (int c = 0; c < 3; ++c)
  {
    b[2 * c] = count ? std::numeric_limits<double>::infinity() : 0.0;
    b[2 * c + 1] = count ? -std::numeric_limits<double>::infinity() : 0.0;
  }
  double low = count ? std::numeric_limits<double>::infinity() : 0.0, high = count ? -low : 0.0;
  for (std::uint64_t i = 0; i < count; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      const float v = centers[3 * i + c];
      if (!std::isfinite(v))
        throw std::runtime_error("agent " + std::to_string(i) + " has a non-finite centre");
      b[2 * c] = std::min(b[2 * c], static_cast<double>(v));
      b[2 * c + 1] = std::max(b[2 * c + 1], static_cast<double>(v));
    }
    if (!(std::isfinite(radii[i]) && radii[i] > 0))
      throw std::runtime_error("agent " + std::to_string(i) + " has the radius " + std::to_string(radii[i]) +
                               ", not a finite one above 0");
    low = std::min(low, static_cast<double>(radii[i]));
    high = std::max(high, static_cast<double>(radii[i]));
  }
  header.ValueRange[0] = low;
  header.ValueRange[1] = high;
  LayOutArrays(header);
  return header;
}

void vtkISRBinWriter::WriteAgents(
  const std::string& path, const float* centers, const float* radii, std::uint64_t count)
{
  Header header;
  try
  {
    header = MakeAgentsHeader(centers, radii, count);
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error(path + ": " + e.what());
  }
  Payload payload;
  payload.Data[SlotPositions] = centers;
  payload.Data[SlotValues] = radii;
  Finish(header, payload);
  WriteFile(path, header, payload);
}
