/**
 * @class   vtkISRBinFile
 * @brief   An opened, validated ISR BIN file whose arrays are used in place.
 *
 * Open() maps the file, validates the header against the file size (vtkISRBinFormat) and, for
 * meshes, checks every index against the vertex count in one pass, so that nothing downstream
 * (VTK filters, OpenGL) can read past the positions. Positions, normals and values are read once
 * to check that they are finite (a NaN vertex would silently vanish from the picture), never
 * copied. Errors throw std::runtime_error with "PATH: field: problem", also for a file that
 * changed while it was opened (vtkISRMappedFile).
 */
#ifndef vtkISRBinFile_h
#define vtkISRBinFile_h

#include "vtkISRBinFormat.h"
#include "vtkISRCoreModule.h"
#include "vtkISRMappedFile.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

class VTKISRCORE_EXPORT vtkISRBinFile
{
public:
  struct OpenOptions
  {
    /// Read by default: the bytes are then the process's own and cannot change under it.
    vtkISRMappedFile::Mode Mode = vtkISRMappedFile::Mode::Read;
    bool CheckIndices = true;
    /// Positions, normals and values must be finite (NaN or infinity: the file is refused).
    bool CheckFinite = true;
    /// Also find the arrays' ranges in that pass (GetRanges()). Off by default: it costs several
    /// times the check itself (docs/performance.md, `paraview`); a cache can turn it on.
    bool ComputeRanges = false;
  };

  static std::shared_ptr<vtkISRBinFile> Open(const std::string& path);
  static std::shared_ptr<vtkISRBinFile> Open(const std::string& path, const OpenOptions& options);

  /// Reads and validates only the header (256 bytes and the file size): no mapping.
  static vtkISRBinFormat::Header ReadHeader(const std::string& path);

  const vtkISRBinFormat::Header& GetHeader() const { return this->Header; }
  const std::string& GetPath() const { return this->File->GetPath(); }
  const std::shared_ptr<vtkISRMappedFile>& GetMapping() const { return this->File; }
  /// Owner of the indices: the validated copy, or the mapping when they were not copied.
  std::shared_ptr<const void> GetIndicesOwner() const;

  bool IsMesh() const { return this->Header.Kind == vtkISRBinFormat::KindMesh; }
  bool IsAttribute() const { return this->Header.Kind == vtkISRBinFormat::KindAttribute; }
  /// Agents: GetPositions() are the centres, GetValues() the radii (finite and above 0 once opened
  /// with OpenOptions::CheckFinite, the default; VerifyPayload checks them otherwise).
  bool IsAgents() const { return this->Header.Kind == vtkISRBinFormat::KindAgents; }
  std::uint64_t GetVertexCount() const { return this->Header.VertexCount; }
  std::uint64_t GetTriangleCount() const { return this->Header.TriangleCount; }
  std::string GetAttributeName() const { return vtkISRBinFormat::AttributeName(this->Header); }
  /// Empty, or the message for an attribute file whose name is not the `expected` one of the
  /// scene (a mislabelled file would colour with another quantity's values).
  std::string AttributeNameProblem(const std::string& expected) const;

  const std::uint32_t* GetIndices() const;
  const float* GetPositions() const;
  const float* GetNormals() const;
  const float* GetValues() const;

  /**
   * What vtkDataArray::GetRange computes for an array (per component and, for several
   * components, of the tuples' magnitude), found in the pass in which Open() checks the array for
   * finite values: known only when it did (OpenOptions::CheckFinite and ComputeRanges) and the
   * array is not empty.
   * Every value is then finite, so the finite ranges are the same. Found on the thread that opens
   * the file (a cache's IO thread), so that consumers of the ranges (ParaView's data information
   * on every time step) do not compute them again.
   */
  struct ArrayRanges
  {
    bool Known = false;
    int Components = 0;
    double Component[3][2] = {};
    double Magnitude[2] = {};
  };
  /// Ranges of the positions, normals or values (vtkISRBinFormat slots).
  const ArrayRanges& GetRanges(std::uint32_t slot) const { return this->Ranges[slot]; }

  /// Bytes of all arrays (what a cache accounts for this file).
  std::uint64_t GetPayloadBytes() const;

  /**
   * Full check for `isr verify`: payload checksum (when the file has one), finite positions,
   * normals and values, positions inside the header's bounds, values inside the header's range.
   * Appends one message per problem to `problems`; returns true when there is none.
   */
  bool VerifyPayload(std::vector<std::string>& problems) const;

  /// CRC32C over the arrays in slot order, as stored in PayloadChecksum.
  std::uint32_t ComputePayloadChecksum() const;

private:
  /// The payload checks of an agents file (VerifyPayload).
  void VerifyAgents(std::vector<std::string>& problems) const;
  vtkISRBinFile() = default;
  const std::uint8_t* SlotData(std::uint32_t slot) const;

  std::shared_ptr<vtkISRMappedFile> File;
  std::shared_ptr<std::uint8_t> OwnedIndices;
  vtkISRBinFormat::Header Header{};
  ArrayRanges Ranges[vtkISRBinFormat::SlotCount];
};

#endif
