/**
 * @class   vtkISRSceneReader
 * @brief   Streams the time steps of an ISR scene (`.isr`) through the pipeline from a cache.
 *
 * Output: a vtkPartitionedDataSetCollection with one partitioned data set per enabled element (in
 * scene order, named after it in the collection's metadata and in a vtkDataAssembly), each holding
 * polydata with `Normals` and the enabled attributes as point arrays. The collection type is the
 * one VTK 9 and ParaView 5.11 build their composite handling on (assembly-based block selection,
 * per-partition parallel distribution); every front end of this project uses it.
 *
 * MultiBlockOutput: a vtkMultiBlockDataSet with one polydata block per element instead (the same
 * polydata objects, names and field data; an element this piece has no share of is a null block).
 * ParaView's plugin turns it on: ParaView's geometry filter merges every vtkPartitionedDataSet it
 * renders with vtkAppendPolyData, a deep copy of the whole scene on every time step (and of its
 * array ranges with it), where it passes multiblock leaves through.
 *
 * RequestInformation reports TIME_STEPS and TIME_RANGE from the scene file alone: with cached
 * limits opening a scene opens no mesh file; without, only the 256-byte headers are read, in
 * parallel. SERIES_BOUNDS() (and the field array `ISRSeriesBounds`) carry the bounds of the whole
 * series of the selected variant, so views can size themselves once.
 *
 * The output's field data: `ISRSeriesBounds`, `ISRTimeStep` (the step's position in the series),
 * `ISRTimeStepIndex` (the scene's index of it, e.g. ISR3D's iteration) and, when the scene has
 * one, `ISRAxis` (the vessel's axis, which vtkISRQuantitiesOverTime measures along).
 *
 * Data comes from a vtkISRCache (shared with the app when it provides one): whole meshes are
 * zero-copy, and after each execution the neighbouring time steps are prefetched in the playing
 * direction (vtkISRPrefetchPlan). Blocks whose inputs did not change keep their polydata object,
 * so downstream filters and mappers see no change.
 *
 * Pieces: with N pieces each gets a contiguous share of the selected elements' triangles,
 * concatenated in element order, so a large element is split when there are fewer elements than
 * pieces; the union of the pieces is exactly the serial output. Every piece has the same
 * collection structure (an element it has no share of is an empty partitioned data set).
 *
 * A file that cannot be read is reported with vtkErrorMacro naming it and the rest of the output
 * is delivered: a mesh leaves its block empty, an attribute drops that array (vtkISRElementFiles,
 * whose rules the GPU residency pool shares).
 */
#ifndef vtkISRSceneReader_h
#define vtkISRSceneReader_h

#include "vtkISROptionSchema.h"
#include "vtkISRReaderModule.h"
#include "vtkPartitionedDataSetCollectionAlgorithm.h"
#include "vtkSmartPointer.h"

#include <memory>
#include <string>
#include <vector>

class vtkPolyData;

class vtkDataArraySelection;
class vtkDataSet;
class vtkStringArray;
class vtkInformationDoubleVectorKey;
class vtkISRCache;
class vtkISRScene;

class VTKISRREADER_EXPORT vtkISRSceneReader : public vtkPartitionedDataSetCollectionAlgorithm
{
public:
  static vtkISRSceneReader* New();
  vtkTypeMacro(vtkISRSceneReader, vtkPartitionedDataSetCollectionAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetFileName(const char* fileName);
  vtkGetStringMacro(FileName);

  /// Variant by name; empty or unset: the scene's first variant.
  vtkSetStringMacro(Variant);
  vtkGetStringMacro(Variant);

  vtkGetObjectMacro(ElementSelection, vtkDataArraySelection);
  vtkGetObjectMacro(AttributeSelection, vtkDataArraySelection);

  /// Deliver the low-polygon proxies instead of the full meshes.
  vtkSetMacro(UseProxies, bool);
  vtkGetMacro(UseProxies, bool);
  vtkBooleanMacro(UseProxies, bool);

  /// Paths may leave the scene's folder (off: such a scene is rejected).
  vtkSetMacro(AllowOutsidePaths, bool);
  vtkGetMacro(AllowOutsidePaths, bool);

  ///@{
  /// Cache settings, used when the reader creates its own cache. Budget 0: a quarter of memory.
  vtkSetClampMacro(CacheBudgetMB, double, vtkISROptionSchema::cache_budget::Minimum,
    vtkISROptionSchema::cache_budget::Maximum);
  vtkGetMacro(CacheBudgetMB, double);
  vtkSetClampMacro(
    IOThreads, int, vtkISROptionSchema::io_threads::Minimum, vtkISROptionSchema::io_threads::Maximum);
  vtkGetMacro(IOThreads, int);
  vtkSetClampMacro(PrefetchWindow, int, vtkISROptionSchema::prefetch_window::Minimum,
    vtkISROptionSchema::prefetch_window::Maximum);
  vtkGetMacro(PrefetchWindow, int);
  vtkSetMacro(Prefetch, bool);
  vtkGetMacro(Prefetch, bool);
  vtkBooleanMacro(Prefetch, bool);
  /// Also prefetch the proxies of the prefetched steps (when the full meshes are delivered), for
  /// a GPU pool that shows them while a step's full meshes upload (vtkISRResidencyPool).
  vtkSetMacro(PrefetchProxies, bool);
  vtkGetMacro(PrefetchProxies, bool);
  vtkBooleanMacro(PrefetchProxies, bool);
  /// Test and benchmark only: a simulated disk bandwidth for the cache's loads (0: off).
  /// The attribute arrays report the scene file's whole-series range as their range
  /// (vtkDataArray::GetRange, and so ParaView's data information and colour-map rescaling),
  /// so colours mean the same at every time step. Off by default: the arrays' own ranges.
  vtkSetMacro(ReportSeriesRanges, bool);
  vtkGetMacro(ReportSeriesRanges, bool);
  vtkBooleanMacro(ReportSeriesRanges, bool);

  /// The reader's own cache finds every array's range on its IO threads (in the pass that checks
  /// the values are finite) and the arrays carry them as their cached ranges, so a consumer
  /// asking for ranges (ParaView's data information, on every time step) does not scan them.
  /// Off by default: it costs the IO threads several times that check (docs/performance.md).
  vtkSetMacro(ComputeArrayRanges, bool);
  vtkGetMacro(ComputeArrayRanges, bool);
  vtkBooleanMacro(ComputeArrayRanges, bool);

  /// Output a vtkMultiBlockDataSet (one polydata block per element) instead of the collection.
  vtkSetMacro(MultiBlockOutput, bool);
  vtkGetMacro(MultiBlockOutput, bool);
  vtkBooleanMacro(MultiBlockOutput, bool);

  vtkSetMacro(ThrottleMBPerSecond, double);
  vtkGetMacro(ThrottleMBPerSecond, double);
  ///@}

  /// Uses `cache` instead of an own one (the app shares its cache with the reader).
  void SetCache(const std::shared_ptr<vtkISRCache>& cache);
  /// The cache in use, created on first need.
  std::shared_ptr<vtkISRCache> GetCache();

  /// The loaded scene, or nullptr before RequestInformation succeeded.
  const vtkISRScene* GetScene() const { return this->Scene.get(); }

  int GetNumberOfVariants() const;
  const char* GetVariantName(int index) const;
  /// The variant names (ParaView's drop-down reads them through a string array).
  vtkStringArray* GetVariantNames();

  /// The attributes with a unit, as name, unit pairs (ParaView's scalar bar titles read them).
  vtkStringArray* GetAttributeUnits();
  /// "Time (UNIT)" with the scene's time unit, else "Time" (ParaView's time label).
  const char* GetTimeLabel();

  /// Whole-series bounds of the selected variant; false when unknown.
  bool GetSeriesBounds(double bounds[6]) const;

  ///@{
  /// Colour ranges of an attribute: over the whole series (the scene file's), or over the
  /// blocks of the last execution (from the attribute files' headers). False when unknown.
  bool GetSeriesRange(const char* attribute, double range[2]) const;
  bool GetTimeStepRange(const char* attribute, double range[2]) const;
  ///@}

  /// Index of the time step shown for `time`: the last one at or before it (clamped).
  int GetTimeStepIndex(double time) const;
  /// Index of the time step of the last execution (-1 before any).
  vtkGetMacro(CurrentTimeStep, int);

  /// Whole-series bounds of the selected variant, in the output information.
  static vtkInformationDoubleVectorKey* SERIES_BOUNDS();

  /// 1 for a file named *.isr, whatever it holds (so that a bad scene file gets this reader's
  /// precise error, not "no reader found"), and for any file that names the "isr-scene" format.
  static int CanReadFile(const char* fileName);

  vtkMTimeType GetMTime() override;

protected:
  vtkISRSceneReader();
  ~vtkISRSceneReader() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  char* Variant = nullptr;
  bool UseProxies = false;
  bool AllowOutsidePaths = false;
  double CacheBudgetMB = vtkISROptionSchema::cache_budget::Default; // defaults and ranges: the schema's
  int IOThreads = vtkISROptionSchema::io_threads::Default;
  int PrefetchWindow = vtkISROptionSchema::prefetch_window::Default;
  bool Prefetch = true;
  bool PrefetchProxies = false;
  bool ReportSeriesRanges = false;
  bool MultiBlockOutput = false;
  bool ComputeArrayRanges = false;
  double ThrottleMBPerSecond = 0.0;
  int CurrentTimeStep = -1;
  vtkDataArraySelection* ElementSelection;
  vtkDataArraySelection* AttributeSelection;
  vtkStringArray* VariantNames;
  vtkStringArray* AttributeUnits;
  std::string TimeLabel;

private:
  // RequestData's steps, in order.
  struct Execution;
  bool ResolveExecution(vtkInformation* info, Execution& execution);
  void ShareTriangles(Execution& execution);
  vtkSmartPointer<vtkPolyData> BuildBlock(Execution& execution, std::size_t index);
  void AssembleOutput(const Execution& execution, const std::vector<vtkSmartPointer<vtkPolyData>>& blocks,
    vtkPartitionedDataSetCollection* output);
  void PrefetchAround(const Execution& execution);
  void SetReportedRanges(vtkDataSet* block) const;
  vtkISRSceneReader(const vtkISRSceneReader&) = delete;
  void operator=(const vtkISRSceneReader&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
  std::unique_ptr<vtkISRScene> Scene;
};

#endif
