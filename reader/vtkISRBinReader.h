/**
 * @class   vtkISRBinReader
 * @brief   Reads one ISR BIN mesh and its attribute files into render-ready vtkPolyData.
 *
 * Attributes are found by the naming convention of docs/bin-format.md: next to `mesh.bin`, every
 * `mesh.<attribute>.bin` whose header says it is an attribute. They are listed in
 * RequestInformation (headers only) and selected through GetAttributeSelection().
 *
 * Output: triangles in 32-bit vtkCellArray storage over the mapped indices, `Normals` as the
 * active point normals, one float point array per enabled attribute. Positions, normals,
 * indices and values are used in place from a private memory map (vtkISRZeroCopy); the
 * mapping lives as long as any array using it. Errors name the file and the field.
 */
#ifndef vtkISRBinReader_h
#define vtkISRBinReader_h

#include "vtkISRReaderModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>
#include <vector>

class vtkDataArraySelection;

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

  /// Read with pread into an owned buffer instead of mapping (file systems that cannot map).
  vtkSetMacro(UseMemoryMap, bool);
  vtkGetMacro(UseMemoryMap, bool);
  vtkBooleanMacro(UseMemoryMap, bool);

  /// Quick check used by ParaView's reader factory: the file starts with the BIN magic.
  static int CanReadFile(const char* fileName);

  vtkMTimeType GetMTime() override;

protected:
  vtkISRBinReader();
  ~vtkISRBinReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  bool UseMemoryMap = true;
  vtkDataArraySelection* AttributeSelection;

private:
  vtkISRBinReader(const vtkISRBinReader&) = delete;
  void operator=(const vtkISRBinReader&) = delete;

  /// Attribute files next to the mesh, with the name from each header.
  std::vector<std::pair<std::string, std::string>> FindAttributeFiles() const;
  std::string ScannedFileName;
  std::vector<std::pair<std::string, std::string>> AttributeFiles; ///< (name, path)
};

#endif
