/**
 * @class   vtkISRBinReader
 * @brief   Reads one ISR BIN mesh or agents file and its attribute files into render-ready
 *          vtkPolyData.
 *
 * Attributes are found by the naming convention of docs/bin-format.md: next to `mesh.bin`, every
 * `mesh.<attribute>.bin` whose header says it is an attribute. They are listed in
 * RequestInformation (headers only) and selected through GetAttributeSelection().
 *
 * Output: triangles in 32-bit vtkCellArray storage over the file's indices, `Normals` as the
 * active point normals, one float point array per enabled attribute; for agents (BIN version 2)
 * the centres as points with a vertex cell each and their radii as the point array `radius`
 * (vtkISRZeroCopy::MakeAgentsPolyData; ParaView's Point Gaussian representation scaled by it, or
 * vtkISRAgentMapper, draws them as spheres). Positions, normals,
 * indices and values are used in place from the file's bytes read into memory (vtkISRZeroCopy),
 * which live as long as any array using them: a file rewritten or truncated afterwards cannot
 * change or take away data in use. Errors name the file and the field.
 */
#ifndef vtkISRBinReader_h
#define vtkISRBinReader_h

#include "vtkISRReaderModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <memory>
#include <string>
#include <vector>

class vtkDataArraySelection;
class vtkISRMappedFile;

class VTKISRREADER_EXPORT vtkISRBinReader : public vtkPolyDataAlgorithm
{
public:
  static vtkISRBinReader* New();
  vtkTypeMacro(vtkISRBinReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

  /// Attributes found next to the mesh; all enabled by default.
  vtkGetObjectMacro(AttributeSelection, vtkDataArraySelection);

  /// Map the files (zero-copy) instead of reading them (default off). A mapped file truncated by
  /// another program loses its pages: they read as zeros (vtkISRMappingGuard, no crash) and the
  /// next update reports the file and reads it again.
  vtkSetMacro(UseMemoryMap, bool);
  vtkGetMacro(UseMemoryMap, bool);
  vtkBooleanMacro(UseMemoryMap, bool);

  /// Quick check used by ParaView's reader factory: the file starts with the BIN magic.
  static int CanReadFile(const char* fileName);

  /// Also modified when a file of the last output changed on disk since it was read.
  vtkMTimeType GetMTime() override;

protected:
  vtkISRBinReader();
  ~vtkISRBinReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  bool UseMemoryMap = false;
  vtkDataArraySelection* AttributeSelection;

private:
  vtkISRBinReader(const vtkISRBinReader&) = delete;
  void operator=(const vtkISRBinReader&) = delete;

  /// Attribute files next to the mesh, with the name from each header.
  std::vector<std::pair<std::string, std::string>> FindAttributeFiles() const;
  std::string ScannedFileName;
  std::vector<std::pair<std::string, std::string>> AttributeFiles; ///< (name, path)
  /// The files of the last output: one that changed on disk (or whose mapping lost its pages)
  /// since makes the reader modified, so the next update reads it again.
  std::vector<std::weak_ptr<vtkISRMappedFile>> ReadFiles;
  bool FilesChanged();
};

#endif
