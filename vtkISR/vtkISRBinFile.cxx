#include "vtkISRBinFile.h"
#include "vtkISRChecksum.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <future>
#include <limits>
#include <stdexcept>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
[[noreturn]] void Fail(const std::string& path, const std::string& what)
{
  throw std::runtime_error(path + ": " + what);
}

std::string FormatCount(std::uint64_t n)
{
  return std::to_string(n);
}
}

std::shared_ptr<vtkISRBinFile> vtkISRBinFile::Open(const std::string& path)
{
  return Open(path, OpenOptions());
}

namespace
{
/// Index of the first value >= limit, or count when there is none. A branch-free OR of the
/// comparisons first: it vectorises with baseline SSE2 (an unsigned maximum does not), so the
/// common, valid case is one fast pass.
std::uint64_t FindIndexOutOfRange(const std::uint32_t* indices, std::uint64_t count, std::uint32_t limit)
{
  std::uint32_t any = 0;
  for (std::uint64_t i = 0; i < count; ++i)
  {
    any |= static_cast<std::uint32_t>(indices[i] >= limit);
  }
  if (!any)
  {
    return count;
  }
  for (std::uint64_t i = 0; i < count; ++i)
  {
    if (indices[i] >= limit)
    {
      return i;
    }
  }
  return count;
}

/// Index of the first non-finite float of `count`, or `count`. An exponent of all ones is NaN or
/// infinity; the branch-free OR over a block vectorizes, and only a block that has one is searched.
std::uint64_t FindNonFinite(const float* values, std::uint64_t count)
{
  const auto* bits = reinterpret_cast<const std::uint32_t*>(values);
  const std::uint64_t block = 16 * 1024;
  for (std::uint64_t first = 0; first < count; first += block)
  {
    const std::uint64_t end = std::min(count, first + block);
    std::uint32_t any = 0;
    for (std::uint64_t i = first; i < end; ++i)
    {
      any |= static_cast<std::uint32_t>((bits[i] & 0x7f800000u) == 0x7f800000u);
    }
    if (any)
    {
      for (std::uint64_t i = first; i < end; ++i)
      {
        if ((bits[i] & 0x7f800000u) == 0x7f800000u)
        {
          return i;
        }
      }
    }
  }
  return count;
}

/// Per-component extremes and the extreme squared magnitudes of tuples, computed as VTK does
/// (vtkDataArrayPrivate: magnitudes in double, components summed in order) so the results match.
class RangeAccumulator
{
public:
  explicit RangeAccumulator(int components)
    : Components(components)
  {
    for (int c = 0; c < 3; ++c)
    {
      this->Low[c] = std::numeric_limits<float>::max();
      this->High[c] = std::numeric_limits<float>::lowest();
    }
  }

  /// `count` floats, a multiple of the components.
  void Add(const float* values, std::uint64_t count)
  {
    if (this->Components == 1)
    {
      float low = this->Low[0], high = this->High[0];
      for (std::uint64_t i = 0; i < count; ++i)
      {
        low = values[i] < low ? values[i] : low;
        high = values[i] > high ? values[i] : high;
      }
      this->Low[0] = low;
      this->High[0] = high;
      return;
    }
    for (std::uint64_t i = 0; i + 3 <= count; i += 3)
    {
      double squared = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        const float v = values[i + c];
        this->Low[c] = v < this->Low[c] ? v : this->Low[c];
        this->High[c] = v > this->High[c] ? v : this->High[c];
        squared += static_cast<double>(v) * static_cast<double>(v);
      }
      this->LowSquared = std::min(this->LowSquared, squared);
      this->HighSquared = std::max(this->HighSquared, squared);
    }
  }

  vtkISRBinFile::ArrayRanges Result() const
  {
    vtkISRBinFile::ArrayRanges ranges;
    ranges.Known = true;
    ranges.Components = this->Components;
    for (int c = 0; c < this->Components; ++c)
    {
      ranges.Component[c][0] = this->Low[c];
      ranges.Component[c][1] = this->High[c];
    }
    ranges.Magnitude[0] = this->Components == 1 ? ranges.Component[0][0] : std::sqrt(this->LowSquared);
    ranges.Magnitude[1] = this->Components == 1 ? ranges.Component[0][1] : std::sqrt(this->HighSquared);
    return ranges;
  }

private:
  int Components;
  float Low[3], High[3];
  double LowSquared = std::numeric_limits<double>::max(), HighSquared = 0.0;
};

/**
 * Fails when an array of `count` vertices of `components` floats has a non-finite value, and
 * returns the array's ranges otherwise (unknown for an empty array). A
 * mapped file is read through the descriptor in cache-sized chunks instead of through the
 * mapping: touching mapped pages faults them in one by one, which costs several times the
 * read (docs/performance.md), and the mapping stays untouched until OpenGL reads it.
 */
vtkISRBinFile::ArrayRanges CheckFinite(const std::string& path, const vtkISRBinFile& file, int fd,
  std::uint32_t slot, const char* array, int components, bool computeRanges)
{
  const auto& ref = file.GetHeader().Arrays[slot];
  const std::uint64_t total = ref.Size / 4;
  if (total == 0)
  {
    return {};
  }
  RangeAccumulator ranges(components);
  std::uint64_t bad = total;
  const std::uint8_t* data = file.GetMapping()->GetData() + ref.Offset;
  if (file.GetMapping()->IsMapped())
  {
    // Whole tuples per chunk (about 256 KiB of floats), for the ranges.
    const std::uint64_t chunk = (64 * 1024 / components) * components;
    std::vector<float> buffer(static_cast<std::size_t>(std::min(chunk, total)));
    for (std::uint64_t first = 0; first < total && bad == total; first += chunk)
    {
      const std::uint64_t n = std::min(chunk, total - first);
      vtkISRMappedFile::ReadExactly(
        fd, path, reinterpret_cast<std::uint8_t*>(buffer.data()), n * 4, ref.Offset + first * 4);
      const std::uint64_t local = FindNonFinite(buffer.data(), n);
      if (local < n)
      {
        bad = first + local;
      }
      else if (computeRanges)
      {
        ranges.Add(buffer.data(), n);
      }
    }
  }
  else
  {
    bad = FindNonFinite(reinterpret_cast<const float*>(data), total);
    if (bad == total && computeRanges)
    {
      ranges.Add(reinterpret_cast<const float*>(data), total);
    }
  }
  if (bad < total)
  {
    Fail(path, std::string(array) + " array: non-finite value at vertex " + FormatCount(bad / components) +
                 (components == 1 ? std::string() : " component " + FormatCount(bad % components)));
  }
  return computeRanges ? ranges.Result() : vtkISRBinFile::ArrayRanges{};
}

/// Files from this size on check their floats on a second thread (a thread costs ~50 us).
constexpr std::uint64_t ParallelCheckBytes = 4 << 20;

/// A mapping that lost its pages while being validated validated zeros, not the file.
void RefuseFaulted(const vtkISRBinFile& file)
{
  if (file.GetMapping()->HasFaulted())
  {
    throw vtkISRFileChanged(file.GetPath() + ": truncated or rewritten while being read");
  }
}

struct Descriptor
{
  int Fd;
  ~Descriptor() { ::close(this->Fd); }
};
}

std::shared_ptr<vtkISRBinFile> vtkISRBinFile::Open(const std::string& path, const OpenOptions& options)
{
  std::uint64_t size = 0;
  const Descriptor file{ vtkISRMappedFile::OpenDescriptor(path, size) };
  std::shared_ptr<vtkISRBinFile> result(new vtkISRBinFile);
  if (size < vtkISRBinFormat::HeaderSize)
  {
    Fail(path, "file is " + FormatCount(size) + " bytes, shorter than the 256-byte header");
  }
  vtkISRMappedFile::ReadExactly(
    file.Fd, path, reinterpret_cast<std::uint8_t*>(&result->Header), sizeof(result->Header), 0);
  std::string error;
  if (!vtkISRBinFormat::ValidateHeader(result->Header, size, error))
  {
    Fail(path, error);
  }
  result->File = vtkISRMappedFile::FromDescriptor(file.Fd, path, size, options.Mode);
  // A NaN position or normal is not an error OpenGL reports: the triangle just vanishes or is lit
  // black. A wrong picture is worse than a refused file.
  auto checkFinite = [&path, &result, fd = file.Fd, ranges = options.ComputeRanges]()
  {
    if (result->IsMesh())
    {
      for (const auto slot : { vtkISRBinFormat::SlotPositions, vtkISRBinFormat::SlotNormals })
      {
        result->Ranges[slot] = CheckFinite(path, *result, fd, slot,
          slot == vtkISRBinFormat::SlotPositions ? "positions" : "normals", 3, ranges);
      }
    }
    else if (result->IsAgents())
    {
      result->Ranges[vtkISRBinFormat::SlotPositions] =
        CheckFinite(path, *result, fd, vtkISRBinFormat::SlotPositions, "positions", 3, ranges);
      // The radii's range is found in the same pass, whatever `ranges` says: a sphere of radius
      // 0 or less would not be drawn, so such a file is refused.
      const auto radii = CheckFinite(path, *result, fd, vtkISRBinFormat::SlotValues, "radii", 1, true);
      if (radii.Known && !(radii.Component[0][0] > 0))
      {
        Fail(path,
          "radii array: the smallest radius is " + std::to_string(radii.Component[0][0]) + ", not above 0");
      }
      result->Ranges[vtkISRBinFormat::SlotValues] = ranges ? radii : vtkISRBinFile::ArrayRanges{};
    }
    else
    {
      result->Ranges[vtkISRBinFormat::SlotValues] =
        CheckFinite(path, *result, fd, vtkISRBinFormat::SlotValues, "values", 1, ranges);
    }
  };
  const bool checkIndices = options.CheckIndices && result->IsMesh();
  if (!checkIndices)
  {
    if (options.CheckFinite)
    {
      checkFinite();
    }
    RefuseFaulted(*result);
    return result;
  }
  // A large mesh has its floats checked on a second thread while this one copies and checks the
  // indices: both are bound by memory bandwidth per core, and the reader must not cost much more
  // than reading the file (docs/performance.md). The future joins before any error leaves.
  std::future<void> finite;
  const bool parallel = options.CheckFinite && size >= ParallelCheckBytes;
  if (parallel)
  {
    finite = std::async(std::launch::async, checkFinite);
  }

  const std::uint64_t count = result->Header.TriangleCount * 3;
  const auto vertexCount = static_cast<std::uint32_t>(result->Header.VertexCount);
  std::uint64_t bad = count;
  if (result->File->IsMapped() && count > 0)
  {
    // Touching mapped pages costs a page-table update each, more than copying the same bytes
    // into huge pages; the copy is made in cache-sized chunks and validated while hot.
    const std::uint64_t bytes = result->Header.Arrays[vtkISRBinFormat::SlotIndices].Size;
    result->OwnedIndices = vtkISRMappedFile::AllocateBuffer(bytes);
    auto* target = reinterpret_cast<std::uint32_t*>(result->OwnedIndices.get());
    const std::uint64_t chunk = 64 * 1024; // indices per chunk (256 KiB)
    for (std::uint64_t first = 0; first < count && bad == count; first += chunk)
    {
      const std::uint64_t n = std::min(chunk, count - first);
      vtkISRMappedFile::ReadExactly(file.Fd, path, reinterpret_cast<std::uint8_t*>(target + first), n * 4,
        result->Header.Arrays[vtkISRBinFormat::SlotIndices].Offset + first * 4);
      const std::uint64_t local = FindIndexOutOfRange(target + first, n, vertexCount);
      if (local < n)
      {
        bad = first + local;
      }
    }
  }
  else
  {
    bad = FindIndexOutOfRange(result->GetIndices(), count, vertexCount);
  }
  if (bad < count)
  {
    if (finite.valid())
    {
      finite.wait();
    }
    Fail(path, "indices array: index " + FormatCount(result->GetIndices()[bad]) + " at position " +
                 FormatCount(bad) + " (triangle " + FormatCount(bad / 3) +
                 ") is not below the vertex count " + FormatCount(vertexCount));
  }
  if (parallel)
  {
    finite.get(); // rethrows the check's error
  }
  else if (options.CheckFinite)
  {
    checkFinite();
  }
  RefuseFaulted(*result);
  return result;
}

vtkISRBinFormat::Header vtkISRBinFile::ReadHeader(const std::string& path)
{
  std::uint64_t size = 0;
  const Descriptor file{ vtkISRMappedFile::OpenDescriptor(path, size) };
  if (size < vtkISRBinFormat::HeaderSize)
  {
    Fail(path, "file is " + FormatCount(size) + " bytes, shorter than the 256-byte header");
  }
  vtkISRBinFormat::Header header{};
  vtkISRMappedFile::ReadExactly(file.Fd, path, reinterpret_cast<std::uint8_t*>(&header), sizeof(header), 0);
  std::string error;
  if (!vtkISRBinFormat::ValidateHeader(header, size, error))
  {
    Fail(path, error);
  }
  return header;
}

const std::uint8_t* vtkISRBinFile::SlotData(std::uint32_t slot) const
{
  if (this->Header.Arrays[slot].Size == 0)
  {
    return nullptr;
  }
  return this->File->GetData() + this->Header.Arrays[slot].Offset;
}

std::shared_ptr<const void> vtkISRBinFile::GetIndicesOwner() const
{
  if (this->OwnedIndices)
  {
    return this->OwnedIndices;
  }
  return this->File;
}

const std::uint32_t* vtkISRBinFile::GetIndices() const
{
  if (this->OwnedIndices)
  {
    return reinterpret_cast<const std::uint32_t*>(this->OwnedIndices.get());
  }
  return reinterpret_cast<const std::uint32_t*>(this->SlotData(vtkISRBinFormat::SlotIndices));
}

const float* vtkISRBinFile::GetPositions() const
{
  return reinterpret_cast<const float*>(this->SlotData(vtkISRBinFormat::SlotPositions));
}

const float* vtkISRBinFile::GetNormals() const
{
  return reinterpret_cast<const float*>(this->SlotData(vtkISRBinFormat::SlotNormals));
}

const float* vtkISRBinFile::GetValues() const
{
  return reinterpret_cast<const float*>(this->SlotData(vtkISRBinFormat::SlotValues));
}

std::uint64_t vtkISRBinFile::GetPayloadBytes() const
{
  std::uint64_t total = 0;
  for (const auto& ref : this->Header.Arrays)
  {
    total += ref.Size;
  }
  return total;
}

std::uint32_t vtkISRBinFile::ComputePayloadChecksum() const
{
  std::uint32_t crc = 0;
  for (std::uint32_t slot = 0; slot < vtkISRBinFormat::SlotCount; ++slot)
  {
    if (const std::uint8_t* data = this->SlotData(slot))
    {
      crc = vtkISRChecksum::Crc32c(data, this->Header.Arrays[slot].Size, crc);
    }
  }
  return crc;
}

std::string vtkISRBinFile::AttributeNameProblem(const std::string& expected) const
{
  const std::string name = this->GetAttributeName();
  if (name == expected)
  {
    return std::string();
  }
  return this->GetPath() + ": attribute name: \"" + name + "\" where the scene expects \"" + expected + "\"";
}

bool vtkISRBinFile::VerifyPayload(std::vector<std::string>& problems) const
{
  const std::size_t before = problems.size();
  const std::string& path = this->GetPath();
  if (this->Header.Flags & vtkISRBinFormat::FlagPayloadChecksum)
  {
    const std::uint32_t actual = this->ComputePayloadChecksum();
    if (actual != this->Header.PayloadChecksum)
    {
      problems.push_back(path + ": payload checksum: mismatch (the arrays are corrupt)");
    }
  }
  const std::uint64_t n = this->Header.VertexCount;
  if (this->IsMesh())
  {
    const float* p = this->GetPositions();
    const float* nrm = this->GetNormals();
    const double* b = this->Header.Bounds;
    // The writer stores the exact float32 extremes as float64, so an exact comparison is right.
    bool nonFinite = false, outside = false, badNormal = false;
    for (std::uint64_t i = 0; i < n; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        const float v = p[3 * i + c];
        if (!std::isfinite(v))
        {
          nonFinite = true;
        }
        else if (v < b[2 * c] || v > b[2 * c + 1])
        {
          outside = true;
        }
        if (!std::isfinite(nrm[3 * i + c]))
        {
          badNormal = true;
        }
      }
    }
    if (nonFinite)
      problems.push_back(path + ": positions array: non-finite coordinates");
    if (outside)
      problems.push_back(path + ": positions array: points outside the header's bounds");
    if (badNormal)
      problems.push_back(path + ": normals array: non-finite components");
  }
  else if (this->IsAgents())
  {
    this->VerifyAgents(problems);
  }
  else
  {
    const float* v = this->GetValues();
    bool nonFinite = false, outside = false;
    for (std::uint64_t i = 0; i < n; ++i)
    {
      if (!std::isfinite(v[i]))
        nonFinite = true;
      else if (v[i] < this->Header.ValueRange[0] || v[i] > this->Header.ValueRange[1])
        outside = true;
    }
    if (nonFinite)
      problems.push_back(path + ": values array: non-finite values");
    if (outside)
      problems.push_back(path + ": values array: values outside the header's range");
  }
  return problems.size() == before;
}

void vtkISRBinFile::VerifyAgents(std::vector<std::string>& problems) const
{
  const std::string& path = this->GetPath();
  const float* centers = this->GetPositions();
  const float* radii = this->GetValues();
  const double* b = this->Header.Bounds;
  bool nonFinite = false, outside = false, badRadius = false, radiusOutside = false;
  for (std::uint64_t i = 0; i < this->Header.VertexCount; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      const float v = centers[3 * i + c];
      nonFinite |= !std::isfinite(v);
      outside |= std::isfinite(v) && (v < b[2 * c] || v > b[2 * c + 1]);
    }
    badRadius |= !(std::isfinite(radii[i]) && radii[i] > 0);
    radiusOutside |= radii[i] < this->Header.ValueRange[0] || radii[i] > this->Header.ValueRange[1];
  }
  if (nonFinite)
    problems.push_back(path + ": positions array: non-finite centres");
  if (outside)
    problems.push_back(path + ": positions array: centres outside the header's bounds");
  if (badRadius)
    problems.push_back(path + ": values array: radii that are not finite and above 0");
  if (radiusOutside)
    problems.push_back(path + ": values array: radii outside the header's range");
}
