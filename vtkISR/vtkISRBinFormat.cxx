#include "vtkISRBinFormat.h"
#include "vtkISRChecksum.h"

#include <cmath>
#include <cstddef>
#include <cstring>

namespace vtkISRBinFormat
{
const char* SlotName(std::uint32_t slot)
{
  switch (slot)
  {
    case SlotIndices:
      return "indices";
    case SlotPositions:
      return "positions";
    case SlotNormals:
      return "normals";
    case SlotValues:
      return "values";
    default:
      return "unknown";
  }
}

const char* KindName(std::uint32_t kind)
{
  switch (kind)
  {
    case KindMesh:
      return "mesh";
    case KindAttribute:
      return "attribute";
    case KindAgents:
      return "agents";
    default:
      return "unknown";
  }
}

std::uint32_t VersionFor(std::uint32_t kind)
{
  return kind == KindAgents ? 2 : 1;
}

std::uint64_t SlotElementBytes(std::uint32_t slot)
{
  return slot == SlotIndices ? sizeof(std::uint32_t) : sizeof(float);
}

std::uint64_t ExpectedElements(const Header& header, std::uint32_t slot)
{
  if (header.Kind == KindMesh)
  {
    switch (slot)
    {
      case SlotIndices:
        return header.TriangleCount * 3;
      case SlotPositions:
      case SlotNormals:
        return header.VertexCount * 3;
      default:
        return 0;
    }
  }
  if (header.Kind == KindAttribute && slot == SlotValues)
  {
    return header.VertexCount;
  }
  if (header.Kind == KindAgents)
  {
    return slot == SlotPositions ? header.VertexCount * 3 : slot == SlotValues ? header.VertexCount : 0;
  }
  return 0;
}

std::uint32_t ComputeHeaderChecksum(const Header& header)
{
  return vtkISRChecksum::Crc32c(&header, offsetof(Header, HeaderChecksum));
}

std::string AttributeName(const Header& header)
{
  const void* nul = std::memchr(header.AttributeName, '\0', AttributeNameSize);
  const std::size_t length =
    nul ? static_cast<std::size_t>(static_cast<const char*>(nul) - header.AttributeName) : AttributeNameSize;
  return std::string(header.AttributeName, length);
}

namespace
{
/// Agents: the centres' bounds as a mesh's; the radii's range finite, ordered and above 0.
bool ValidateAgentsHeader(const Header& header, std::string& error)
{
  for (int i = 0; i < 6; ++i)
  {
    if (!std::isfinite(header.Bounds[i]))
    {
      error = "bounds: non-finite value";
      return false;
    }
  }
  if (!std::isfinite(header.ValueRange[0]) || !std::isfinite(header.ValueRange[1]))
  {
    error = "value range: non-finite radius";
    return false;
  }
  if (header.VertexCount == 0)
    return true;
  if (header.Bounds[0] > header.Bounds[1] || header.Bounds[2] > header.Bounds[3] ||
      header.Bounds[4] > header.Bounds[5])
  {
    error = "bounds: minimum greater than maximum";
    return false;
  }
  if (header.ValueRange[0] > header.ValueRange[1])
  {
    error = "value range: minimum greater than maximum";
    return false;
  }
  if (!(header.ValueRange[0] > 0))
  {
    error = "value range: the smallest radius is " + std::to_string(header.ValueRange[0]) + ", not above 0";
    return false;
  }
  return true;
}
}

bool ValidateHeader(const Header& header, std::uint64_t fileSize, std::string& error)
{
  if (fileSize < HeaderSize)
  {
    error = "file is " + std::to_string(fileSize) + " bytes, shorter than the " + std::to_string(HeaderSize) +
            "-byte header";
    return false;
  }
  if (std::memcmp(header.Magic, Magic, sizeof(Magic)) != 0)
  {
    error = "magic: not an ISR BIN file";
    return false;
  }
  if (header.Version < OldestVersion || header.Version > Version)
  {
    error = "version: " + std::to_string(header.Version) + " is not supported (this build reads " +
            std::to_string(OldestVersion) + " to " + std::to_string(Version) + ")";
    return false;
  }
  if (header.HeaderChecksum != ComputeHeaderChecksum(header))
  {
    error = "header checksum: mismatch (the header is corrupt)";
    return false;
  }
  if (header.Kind != KindMesh && header.Kind != KindAttribute && header.Kind != KindAgents)
  {
    error = "kind: " + std::to_string(header.Kind) + " is not mesh (1), attribute (2) or agents (3)";
    return false;
  }
  if (header.Version < VersionFor(header.Kind))
  {
    error = "kind: " + std::string(KindName(header.Kind)) + " needs version " +
            std::to_string(VersionFor(header.Kind)) + ", the file is version " +
            std::to_string(header.Version);
    return false;
  }
  if (header.VertexCount > MaxVertexCount)
  {
    error = "vertex count: " + std::to_string(header.VertexCount) + " exceeds the limit of " +
            std::to_string(MaxVertexCount);
    return false;
  }
  if (header.Kind == KindMesh && header.TriangleCount > MaxTriangleCount)
  {
    error = "triangle count: " + std::to_string(header.TriangleCount) + " exceeds the limit of " +
            std::to_string(MaxTriangleCount);
    return false;
  }
  if (header.Kind != KindMesh && header.TriangleCount != 0)
  {
    error = std::string("triangle count: must be 0 in an ") + KindName(header.Kind) + " file";
    return false;
  }
  if (header.Kind == KindAgents && !ValidateAgentsHeader(header, error))
  {
    return false;
  }
  if (header.Kind == KindMesh)
  {
    for (int i = 0; i < 6; ++i)
    {
      if (!std::isfinite(header.Bounds[i]))
      {
        error = "bounds: non-finite value";
        return false;
      }
    }
    if (header.VertexCount > 0 &&
        (header.Bounds[0] > header.Bounds[1] || header.Bounds[2] > header.Bounds[3] ||
          header.Bounds[4] > header.Bounds[5]))
    {
      error = "bounds: minimum greater than maximum";
      return false;
    }
  }
  else if (header.Kind == KindAttribute)
  {
    if (!std::isfinite(header.ValueRange[0]) || !std::isfinite(header.ValueRange[1]))
    {
      error = "value range: non-finite value";
      return false;
    }
    if (header.VertexCount > 0 && header.ValueRange[0] > header.ValueRange[1])
    {
      error = "value range: minimum greater than maximum";
      return false;
    }
    const std::string name = AttributeName(header);
    if (name.empty() || name.size() >= AttributeNameSize)
    {
      error = name.empty() ? "attribute name: empty" : "attribute name: not NUL-terminated within 64 bytes";
      return false;
    }
  }

  // Counts are bounded above, so these products cannot overflow 64 bits; the explicit limits
  // above are what makes that true, which is why they are checked first.
  std::uint64_t previousEnd = HeaderSize;
  for (std::uint32_t slot = 0; slot < SlotCount; ++slot)
  {
    const ArrayRef& ref = header.Arrays[slot];
    const std::uint64_t expected = ExpectedElements(header, slot) * SlotElementBytes(slot);
    const std::string what = std::string(SlotName(slot)) + " array";
    if (expected == 0)
    {
      if (ref.Size != 0)
      {
        error = what + ": size " + std::to_string(ref.Size) + " where the header counts say 0";
        return false;
      }
      continue;
    }
    if (ref.Size != expected)
    {
      error = what + ": size " + std::to_string(ref.Size) + " bytes does not match the " +
              std::to_string(expected) + " bytes the counts require";
      return false;
    }
    if (ref.Offset % ArrayAlignment != 0)
    {
      error = what + ": offset " + std::to_string(ref.Offset) + " is not 64-byte aligned";
      return false;
    }
    if (ref.Offset < previousEnd)
    {
      error = what + ": offset " + std::to_string(ref.Offset) + " overlaps the header or the previous array";
      return false;
    }
    if (ref.Offset > fileSize || ref.Size > fileSize - ref.Offset)
    {
      error = what + ": bytes " + std::to_string(ref.Offset) + "+" + std::to_string(ref.Size) +
              " lie outside the file of " + std::to_string(fileSize) + " bytes";
      return false;
    }
    previousEnd = ref.Offset + ref.Size;
  }
  if (previousEnd != fileSize)
  {
    error = "file size: " + std::to_string(fileSize) + " bytes where the arrays end at byte " +
            std::to_string(previousEnd) + " (truncated or trailing data)";
    return false;
  }
  return true;
}
}
