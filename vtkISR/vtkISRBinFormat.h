/**
 * @class   vtkISRBinFormat
 * @brief   On-disk layout of ISR BIN files (docs/bin-format.md) and their header validation.
 *
 * A BIN file holds a triangle mesh or one per-vertex float attribute, as in the original ISR
 * Viewer (Molenaar 2016, section 2.1.1), or (version 2) agents: spheres given by their centres
 * and radii, ISR3D's cells. Contiguous little-endian arrays that go to OpenGL unchanged. A fixed 256-byte
 * header describes the arrays; every array starts on a 64-byte boundary so it can be used in place from a
 * memory map.
 *
 * Validation is split in two: ValidateHeader() checks everything the header claims against the
 * file size (cheap, on every open), and the index range check is one pass over the indices done
 * by vtkISRBinFile. Checksums of the payload are only checked on request (`isr verify`).
 */
#ifndef vtkISRBinFormat_h
#define vtkISRBinFormat_h

#include "vtkISRCoreModule.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace vtkISRBinFormat
{
constexpr char Magic[8] = { 'I', 'S', 'R', '-', 'B', 'I', 'N', '\n' };
/// The versions this build reads. A file is written with the oldest version that holds its kind
/// (VersionFor): meshes and attributes stay version 1, so builds that read only version 1 still
/// read them; agents need version 2.
constexpr std::uint32_t OldestVersion = 1;
constexpr std::uint32_t Version = 2;
constexpr std::uint32_t HeaderSize = 256;
constexpr std::uint32_t ArrayAlignment = 64;
constexpr std::size_t AttributeNameSize = 64;
/// VTK stores the triangles in 32-bit cell arrays: counts must fit in a signed 32-bit index.
constexpr std::uint64_t MaxVertexCount = 0x7FFFFFFFull;
constexpr std::uint64_t MaxTriangleCount = 0x7FFFFFFFull / 3;

enum Kind : std::uint32_t
{
  KindMesh = 1,
  KindAttribute = 2,
  KindAgents = 3 ///< version 2: centres (positions) and radii (values), no triangles
};

enum ArraySlot : std::uint32_t
{
  SlotIndices = 0,
  SlotPositions = 1,
  SlotNormals = 2,
  SlotValues = 3,
  SlotCount = 4
};

enum Flags : std::uint32_t
{
  FlagPayloadChecksum = 1u << 0
};

struct ArrayRef
{
  std::uint64_t Offset;
  std::uint64_t Size;
};

/// Exactly the 256 bytes at the start of the file (little-endian).
struct Header
{
  char Magic[8];
  std::uint32_t Version;
  std::uint32_t Kind;
  std::uint64_t VertexCount;
  std::uint64_t TriangleCount;
  double Bounds[6];     // xmin, xmax, ymin, ymax, zmin, zmax
  double ValueRange[2]; // attributes only: min, max of the values
  char AttributeName[AttributeNameSize];
  ArrayRef Arrays[SlotCount];
  std::uint64_t PayloadChecksum; // CRC32C over all arrays in slot order, when flagged
  std::uint32_t Flags;
  std::uint8_t Reserved[16];
  std::uint32_t HeaderChecksum; // CRC32C of the 252 bytes before it
};
static_assert(sizeof(Header) == HeaderSize, "the BIN header must be 256 bytes");

VTKISRCORE_EXPORT const char* SlotName(std::uint32_t slot);
VTKISRCORE_EXPORT const char* KindName(std::uint32_t kind);
/// The version a file of `kind` is written with: the oldest that has the kind.
VTKISRCORE_EXPORT std::uint32_t VersionFor(std::uint32_t kind);

/// Element size in bytes of an array slot (indices: uint32, others: float32).
VTKISRCORE_EXPORT std::uint64_t SlotElementBytes(std::uint32_t slot);

/// Number of elements a slot must hold for the header's counts, 0 when absent for its kind.
VTKISRCORE_EXPORT std::uint64_t ExpectedElements(const Header& header, std::uint32_t slot);

/// CRC32C of the header bytes before HeaderChecksum.
VTKISRCORE_EXPORT std::uint32_t ComputeHeaderChecksum(const Header& header);

/// Attribute name as a string (stops at the first NUL, never reads past the field).
VTKISRCORE_EXPORT std::string AttributeName(const Header& header);

/**
 * Checks the header against the size of its file. On failure returns false and sets `error` to
 * a message naming the field ("triangle count: ..."); the caller prefixes the file name.
 */
VTKISRCORE_EXPORT bool ValidateHeader(const Header& header, std::uint64_t fileSize, std::string& error);
}

#endif
