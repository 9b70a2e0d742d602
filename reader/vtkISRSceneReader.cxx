#include "vtkISRSceneReader.h"

#include "vtkISRBinFile.h"
#include "vtkISRCache.h"
#include "vtkISRElementFiles.h"
#include "vtkISRPiecePartition.h"
#include "vtkISRPrefetchPlan.h"
#include "vtkISRScene.h"
#include "vtkISRSceneRequests.h"
#include "vtkISRSceneVerify.h"
#include "vtkISRZeroCopy.h"

#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataArraySelection.h"
#include "vtkDataAssembly.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleVectorKey.h"
#include "vtkInformationInformationVectorKey.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTypeInt64Array.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <stdexcept>

vtkStandardNewMacro(vtkISRSceneReader);
vtkInformationKeyRestrictedMacro(vtkISRSceneReader, SERIES_BOUNDS, DoubleVector, 6);

namespace
{
/// What a block was built from: when it is unchanged, the block keeps its polydata object.
struct BlockSource
{
  int Variant, Element, TimeStep;
  bool Proxy;
  std::vector<int> Attributes;
  std::uint64_t First, Count;
  /// The cache generations of the mesh and attribute files the block was made of: a file that
  /// changed and was loaded again makes a new block, never one of the old data.
  std::vector<std::uint64_t> Generations;
  bool operator==(const BlockSource& o) const
  {
    return Variant == o.Variant && Element == o.Element && TimeStep == o.TimeStep && Proxy == o.Proxy &&
           Attributes == o.Attributes && First == o.First && Count == o.Count && Generations == o.Generations;
  }
};

/// Bytes a cache entry set of one element at one step costs, from the limits.
std::uint64_t StepBytes(const vtkISRScene& scene, int variant, const std::vector<int>& elements,
  const std::vector<int>& attributes, int step)
{
  if (!scene.HasCachedLimits())
    return 0;
  std::uint64_t bytes = 0;
  for (const int e : elements)
  {
    const auto& l = scene.GetLimits(variant, e, step);
    bytes += 256 + 12 * l.Triangles + 24 * l.Vertices;
    for (const int a : attributes)
      if (scene.ElementHasAttribute(e, a))
        bytes += 256 + 4 * l.Vertices;
  }
  return bytes;
}
}

struct vtkISRSceneReader::Internals
{
  std::shared_ptr<vtkISRCache> Cache;
  bool OwnCache = false;
  int CacheThreads = 0;
  double CacheThrottle = 0;
  bool CacheRanges = false;
  std::string LoadedFile;
  std::vector<vtkISRCache::Pin> Pins;
  std::map<int, std::pair<BlockSource, vtkSmartPointer<vtkPolyData>>> Blocks; // by element
  int LastTimeStep = -1;
  std::map<std::string, std::array<double, 2>> StepRanges; // of the last execution
};

vtkISRSceneReader::vtkISRSceneReader()
  : ElementSelection(vtkDataArraySelection::New())
  , AttributeSelection(vtkDataArraySelection::New())
  , VariantNames(vtkStringArray::New())
  , AttributeUnits(vtkStringArray::New())
  , Internal(new Internals)
{
  this->SetNumberOfInputPorts(0);
}

vtkISRSceneReader::~vtkISRSceneReader()
{
  this->Internal->Pins.clear();
  this->SetFileName(nullptr);
  this->SetVariant(nullptr);
  this->ElementSelection->Delete();
  this->AttributeSelection->Delete();
  this->VariantNames->Delete();
  this->AttributeUnits->Delete();
}

void vtkISRSceneReader::SetFileName(const char* fileName)
{
  if ((fileName && this->FileName && !std::strcmp(fileName, this->FileName)) ||
      (!fileName && !this->FileName))
    return;
  delete[] this->FileName;
  this->FileName = nullptr;
  if (fileName)
  {
    this->FileName = new char[std::strlen(fileName) + 1];
    std::strcpy(this->FileName, fileName);
  }
  this->Modified();
}

vtkMTimeType vtkISRSceneReader::GetMTime()
{
  return std::max({ this->Superclass::GetMTime(), this->ElementSelection->GetMTime(),
    this->AttributeSelection->GetMTime() });
}

int vtkISRSceneReader::CanReadFile(const char* fileName)
{
  if (!fileName)
    return 0;
  const std::string name = fileName;
  if (name.size() > 4)
  {
    std::string extension = name.substr(name.size() - 4);
    std::transform(extension.begin(), extension.end(), extension.begin(),
      [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension == ".isr")
      return 1;
  }
  std::ifstream in(fileName, std::ios::binary);
  char head[512] = {};
  in.read(head, sizeof(head) - 1);
  return std::strstr(head, "\"isr-scene\"") ? 1 : 0;
}

void vtkISRSceneReader::SetCache(const std::shared_ptr<vtkISRCache>& cache)
{
  this->Internal->Pins.clear();
  this->Internal->Cache = cache;
  this->Internal->OwnCache = false;
  this->Modified();
}

std::shared_ptr<vtkISRCache> vtkISRSceneReader::GetCache()
{
  Internals& in = *this->Internal;
  const std::uint64_t budget = static_cast<std::uint64_t>(this->CacheBudgetMB * 1024 * 1024);
  if (in.Cache && in.OwnCache &&
      (in.CacheThreads != this->IOThreads || in.CacheThrottle != this->ThrottleMBPerSecond ||
        in.CacheRanges != this->ComputeArrayRanges))
  {
    in.Pins.clear();
    in.Cache.reset(); // settings that need new threads: a new cache
  }
  if (!in.Cache)
  {
    vtkISRCache::Options options;
    options.BudgetBytes = budget;
    options.Threads = this->IOThreads;
    options.ThrottleBytesPerSecond = static_cast<std::uint64_t>(this->ThrottleMBPerSecond * 1024 * 1024);
    options.ComputeRanges = this->ComputeArrayRanges;
    in.Cache = std::make_shared<vtkISRCache>(options);
    in.OwnCache = true;
    in.CacheRanges = this->ComputeArrayRanges;
    in.CacheThreads = this->IOThreads;
    in.CacheThrottle = this->ThrottleMBPerSecond;
  }
  else if (in.OwnCache && in.Cache->GetBudgetBytes() != (budget ? budget : vtkISRCache::DefaultBudget()))
  {
    in.Cache->SetBudgetBytes(budget);
  }
  return in.Cache;
}

int vtkISRSceneReader::GetNumberOfVariants() const
{
  return this->Scene ? static_cast<int>(this->Scene->Variants.size()) : 0;
}

vtkStringArray* vtkISRSceneReader::GetVariantNames()
{
  this->VariantNames->Initialize();
  if (this->Scene)
    for (const auto& variant : this->Scene->Variants)
      this->VariantNames->InsertNextValue(variant);
  return this->VariantNames;
}

vtkStringArray* vtkISRSceneReader::GetAttributeUnits()
{
  this->AttributeUnits->Initialize();
  if (this->Scene)
    for (const auto& attribute : this->Scene->Attributes)
      if (!attribute.Unit.empty())
      {
        this->AttributeUnits->InsertNextValue(attribute.Name);
        this->AttributeUnits->InsertNextValue(attribute.Unit);
      }
  return this->AttributeUnits;
}

const char* vtkISRSceneReader::GetTimeLabel()
{
  this->TimeLabel =
    this->Scene && !this->Scene->TimeUnit.empty() ? "Time (" + this->Scene->TimeUnit + ")" : "Time";
  return this->TimeLabel.c_str();
}

const char* vtkISRSceneReader::GetVariantName(int index) const
{
  if (!this->Scene || index < 0 || index >= static_cast<int>(this->Scene->Variants.size()))
    return nullptr;
  return this->Scene->Variants[index].c_str();
}

bool vtkISRSceneReader::GetSeriesBounds(double bounds[6]) const
{
  if (!this->Scene || !this->Scene->HasCachedLimits())
    return false;
  const int variant = this->Variant && *this->Variant ? this->Scene->FindVariant(this->Variant) : 0;
  const auto b = this->Scene->GetSeriesBounds(std::max(variant, 0));
  std::copy(b.begin(), b.end(), bounds);
  return true;
}

bool vtkISRSceneReader::GetSeriesRange(const char* attribute, double range[2]) const
{
  if (!this->Scene || !attribute)
    return false;
  const int a = this->Scene->FindAttribute(attribute);
  if (a < 0 || !this->Scene->Attributes[a].HasRange)
    return false;
  range[0] = this->Scene->Attributes[a].Range[0];
  range[1] = this->Scene->Attributes[a].Range[1];
  return true;
}

bool vtkISRSceneReader::GetTimeStepRange(const char* attribute, double range[2]) const
{
  if (!attribute)
    return false;
  const auto found = this->Internal->StepRanges.find(attribute);
  if (found == this->Internal->StepRanges.end())
    return false;
  range[0] = found->second[0];
  range[1] = found->second[1];
  return true;
}

int vtkISRSceneReader::GetTimeStepIndex(double time) const
{
  if (!this->Scene)
    return -1;
  const auto& steps = this->Scene->TimeSteps;
  // The last step at or before the time, with a tolerance for times that went through floats.
  int index = 0;
  for (int t = 0; t < static_cast<int>(steps.size()); ++t)
  {
    const double tolerance = 1e-9 * std::max(1.0, std::abs(steps[t].Time));
    if (steps[t].Time <= time + tolerance)
      index = t;
  }
  return index;
}

int vtkISRSceneReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "No FileName set.");
    return 0;
  }
  Internals& in = *this->Internal;
  if (!this->Scene || in.LoadedFile != this->FileName)
  {
    try
    {
      vtkISRScene::LoadOptions options;
      options.AllowOutsidePaths = this->AllowOutsidePaths;
      auto scene = std::make_unique<vtkISRScene>(vtkISRScene::Load(this->FileName, options));
      if (!scene->HasCachedLimits())
      {
        std::vector<std::string> problems;
        vtkISRSceneVerify::ReadLimits(*scene, this->IOThreads, problems);
        for (const auto& problem : problems)
          vtkWarningMacro(<< problem);
      }
      this->Scene = std::move(scene);
    }
    catch (const std::exception& e)
    {
      this->Scene.reset();
      in.LoadedFile.clear();
      vtkErrorMacro(<< e.what());
      return 0;
    }
    in.LoadedFile = this->FileName;
    in.Pins.clear();
    in.Blocks.clear();
    if (in.Cache)
      in.Cache->Clear();
    // Keep the user's choices for names that still exist; new names start as the scene says.
    for (const auto& element : this->Scene->Elements)
      if (!this->ElementSelection->ArrayExists(element.Name.c_str()))
        this->ElementSelection->AddArray(element.Name.c_str(), element.Visible);
    for (const auto& attribute : this->Scene->Attributes)
      if (!this->AttributeSelection->ArrayExists(attribute.Name.c_str()))
        this->AttributeSelection->AddArray(attribute.Name.c_str(), true);
  }

  vtkInformation* info = outputVector->GetInformationObject(0);
  const std::vector<double> times = this->Scene->GetTimes();
  info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
  const double range[2] = { times.front(), times.back() };
  info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  info->Set(CAN_HANDLE_PIECE_REQUEST(), 1);
  double bounds[6];
  if (this->GetSeriesBounds(bounds))
    info->Set(SERIES_BOUNDS(), bounds, 6);
  return 1;
}

int vtkISRSceneReader::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataObjectTree");
  return 1;
}

int vtkISRSceneReader::RequestDataObject(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  vtkDataObject* output = info->Get(vtkDataObject::DATA_OBJECT());
  const bool wanted = this->MultiBlockOutput
                        ? vtkMultiBlockDataSet::SafeDownCast(output) != nullptr
                        : vtkPartitionedDataSetCollection::SafeDownCast(output) != nullptr;
  if (!wanted)
  {
    vtkSmartPointer<vtkDataObject> created;
    if (this->MultiBlockOutput)
      created = vtkSmartPointer<vtkMultiBlockDataSet>::New();
    else
      created = vtkSmartPointer<vtkPartitionedDataSetCollection>::New();
    info->Set(vtkDataObject::DATA_OBJECT(), created);
  }
  return 1;
}

namespace
{
/// The element's material from the scene as field data of its block (ISRElementColor: RGB;
/// ISRElementSpecular: specular, specular power), for front ends that colour blocks (the
/// ParaView ISR View uses them as the blocks' default colours).
void AddElementMaterial(vtkPolyData* block, const vtkISRScene::Element& element)
{
  vtkNew<vtkDoubleArray> color;
  color->SetName("ISRElementColor");
  color->SetNumberOfComponents(3);
  color->InsertNextTuple(element.Color.data());
  block->GetFieldData()->AddArray(color);
  vtkNew<vtkDoubleArray> specular;
  specular->SetName("ISRElementSpecular");
  specular->SetNumberOfComponents(2);
  const double values[2] = { element.Specular, element.SpecularPower };
  specular->InsertNextTuple(values);
  block->GetFieldData()->AddArray(specular);
}

/// A new block's material, attribute units and active scalars.
void DescribeBlock(vtkPolyData* block, const vtkISRScene& scene, int element, const std::vector<int>& own)
{
  AddElementMaterial(block, scene.Elements[element]);
  for (const int a : own)
    if (vtkDataArray* array = block->GetPointData()->GetArray(scene.Attributes[a].Name.c_str()))
      if (!scene.Attributes[a].Unit.empty())
        array->GetInformation()->Set(vtkDataArray::UNITS_LABEL(), scene.Attributes[a].Unit.c_str());
  // The first selected attribute is the active scalars: ParaView (and any VTK mapper with
  // scalar visibility) colours by it without being told.
  vtkPointData* point = block->GetPointData();
  for (int k = 0; k < point->GetNumberOfArrays(); ++k)
    if (point->GetArray(k) != point->GetNormals())
    {
      point->SetActiveScalars(point->GetArray(k)->GetName());
      break;
    }
}

/// The collection as a multiblock data set: the same polydata, names and field data.
void ToMultiBlock(vtkPartitionedDataSetCollection* collection, vtkMultiBlockDataSet* blocks)
{
  blocks->Initialize();
  const unsigned int count = collection->GetNumberOfPartitionedDataSets();
  blocks->SetNumberOfBlocks(count);
  for (unsigned int i = 0; i < count; ++i)
  {
    vtkPartitionedDataSet* partitioned = collection->GetPartitionedDataSet(i);
    blocks->SetBlock(
      i, partitioned && partitioned->GetNumberOfPartitions() > 0 ? partitioned->GetPartition(0) : nullptr);
    blocks->GetMetaData(i)->Set(
      vtkCompositeDataSet::NAME(), collection->GetMetaData(i)->Get(vtkCompositeDataSet::NAME()));
  }
  blocks->GetFieldData()->ShallowCopy(collection->GetFieldData());
}
}

/// What one execution reads and what it collects on the way.
struct vtkISRSceneReader::Execution
{
  int Variant = 0;
  int Step = 0;
  int Piece = 0;
  int Pieces = 1;
  bool Proxy = false;
  std::vector<int> Elements, Attributes; ///< the selected ones
  /// This piece's share of each selected element's triangles, and their counts (pieces > 1).
  std::vector<vtkISRPiecePartition::Range> Shares;
  std::vector<std::uint64_t> Triangles;
  std::vector<int> Mine; ///< elements this piece has a share of, for prefetching
  std::shared_ptr<vtkISRCache> Cache;
  std::vector<vtkISRCache::Pin> Pins;                      ///< of the new blocks
  std::map<std::string, std::array<double, 2>> StepRanges; ///< per attribute name
};

int vtkISRSceneReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (!this->Scene)
  {
    vtkErrorMacro(<< "No scene loaded.");
    return 0;
  }
  vtkInformation* info = outputVector->GetInformationObject(0);
  auto* blocksOutput = vtkMultiBlockDataSet::GetData(info);
  vtkSmartPointer<vtkPartitionedDataSetCollection> output = vtkPartitionedDataSetCollection::GetData(info);
  if (blocksOutput)
    output = vtkSmartPointer<vtkPartitionedDataSetCollection>::New();
  if (!output)
  {
    vtkErrorMacro(<< "The output is neither a vtkPartitionedDataSetCollection nor a vtkMultiBlockDataSet.");
    return 0;
  }
  Execution execution;
  if (!this->ResolveExecution(info, execution))
    return 0;
  this->ShareTriangles(execution);
  std::vector<vtkSmartPointer<vtkPolyData>> blocks(execution.Elements.size());
  for (std::size_t i = 0; i < blocks.size(); ++i)
    blocks[i] = this->BuildBlock(execution, i);
  Internals& in = *this->Internal;
  for (auto it = in.Blocks.begin(); it != in.Blocks.end();)
    it =
      std::find(execution.Elements.begin(), execution.Elements.end(), it->first) == execution.Elements.end()
        ? in.Blocks.erase(it)
        : std::next(it);
  this->AssembleOutput(execution, blocks, output);
  if (blocksOutput)
    ToMultiBlock(output, blocksOutput);
  vtkDataObject::GetData(info)->GetInformation()->Set(
    vtkDataObject::DATA_TIME_STEP(), this->Scene->TimeSteps[execution.Step].Time);

  // The new pins replace the old ones only now: data shown before stays pinned until replaced.
  in.Pins.swap(execution.Pins);
  execution.Pins.clear();
  in.StepRanges.swap(execution.StepRanges);
  this->PrefetchAround(execution);
  return 1;
}

bool vtkISRSceneReader::ResolveExecution(vtkInformation* info, Execution& execution)
{
  const vtkISRScene& scene = *this->Scene;
  if (this->Variant && *this->Variant)
  {
    execution.Variant = scene.FindVariant(this->Variant);
    if (execution.Variant < 0)
    {
      vtkErrorMacro(<< this->FileName << ": no variant \"" << this->Variant << "\"");
      return false;
    }
  }
  using Pipeline = vtkStreamingDemandDrivenPipeline;
  if (info->Has(Pipeline::UPDATE_TIME_STEP()))
    execution.Step = this->GetTimeStepIndex(info->Get(Pipeline::UPDATE_TIME_STEP()));
  if (info->Has(Pipeline::UPDATE_PIECE_NUMBER()))
    execution.Piece = info->Get(Pipeline::UPDATE_PIECE_NUMBER());
  if (info->Has(Pipeline::UPDATE_NUMBER_OF_PIECES()))
    execution.Pieces = std::max(1, info->Get(Pipeline::UPDATE_NUMBER_OF_PIECES()));
  execution.Proxy = this->UseProxies && scene.HasProxies();
  for (int e = 0; e < static_cast<int>(scene.Elements.size()); ++e)
    if (this->ElementSelection->ArrayIsEnabled(scene.Elements[e].Name.c_str()))
      execution.Elements.push_back(e);
  for (int a = 0; a < static_cast<int>(scene.Attributes.size()); ++a)
    if (this->AttributeSelection->ArrayIsEnabled(scene.Attributes[a].Name.c_str()))
      execution.Attributes.push_back(a);
  execution.Cache = this->GetCache();
  return true;
}

void vtkISRSceneReader::ShareTriangles(Execution& execution)
{
  const std::size_t count = execution.Elements.size();
  execution.Shares.assign(count, {});
  execution.Triangles.assign(count, 0);
  if (execution.Pieces == 1)
    return;
  const vtkISRScene& scene = *this->Scene;
  for (std::size_t i = 0; i < count; ++i)
  {
    const int e = execution.Elements[i];
    try
    {
      execution.Triangles[i] =
        execution.Proxy
          ? vtkISRBinFile::ReadHeader(scene.ProxyPath(execution.Variant, e, execution.Step)).TriangleCount
          : scene.GetLimits(execution.Variant, e, execution.Step).Triangles;
    }
    catch (const std::exception& ex)
    {
      vtkErrorMacro(<< ex.what());
    }
  }
  execution.Shares = vtkISRPiecePartition::Share(execution.Triangles, execution.Piece, execution.Pieces);
}

vtkSmartPointer<vtkPolyData> vtkISRSceneReader::BuildBlock(Execution& execution, std::size_t i)
{
  const vtkISRScene& scene = *this->Scene;
  Internals& in = *this->Internal;
  const int e = execution.Elements[i];
  const auto share = execution.Shares[i];
  if (execution.Pieces > 1 && share.Count == 0)
    return nullptr;
  const bool whole = execution.Pieces == 1 || share.IsWhole(execution.Triangles[i]);
  execution.Mine.push_back(e);
  std::vector<std::string> errors;
  vtkISRElementFiles files = vtkISRElementFiles::Pin(*execution.Cache, scene,
    { execution.Variant, e, execution.Step, execution.Proxy, execution.Attributes },
    vtkISRElementFiles::Mode::Load, errors);
  for (const auto& error : errors)
    vtkErrorMacro(<< error);
  if (!files)
  {
    in.Blocks.erase(e);
    return nullptr;
  }
  for (std::size_t k = 0; k < files.GetAttributeIndices().size(); ++k)
  {
    const double* range = files.GetAttributeFiles()[k]->GetHeader().ValueRange;
    auto inserted = execution.StepRanges.emplace(
      scene.Attributes[files.GetAttributeIndices()[k]].Name, std::array<double, 2>{ { range[0], range[1] } });
    if (!inserted.second)
      inserted.first->second = { { std::min(inserted.first->second[0], range[0]),
        std::max(inserted.first->second[1], range[1]) } };
  }
  const BlockSource source{ execution.Variant, e, execution.Step, execution.Proxy,
    files.GetAttributeIndices(), whole ? 0 : share.First, whole ? 0 : share.Count, files.GetGenerations() };
  vtkSmartPointer<vtkPolyData> block;
  auto previous = in.Blocks.find(e);
  if (previous != in.Blocks.end() && previous->second.first == source)
    block = previous->second.second;
  else
  {
    try
    {
      block = whole ? vtkISRZeroCopy::MakePolyData(files.GetMesh(), files.GetAttributeFiles())
                    : vtkISRZeroCopy::MakePolyDataSubset(
                        files.GetMesh(), files.GetAttributeFiles(), share.First, share.Count);
    }
    catch (const std::exception& ex)
    {
      in.Blocks.erase(e);
      vtkErrorMacro(<< ex.what());
      return nullptr;
    }
    DescribeBlock(block, scene, e, files.GetAttributeIndices());
  }
  in.Blocks[e] = { source, block };
  for (auto& pin : files.GetPins())
    execution.Pins.push_back(std::move(pin));
  return block;
}

void vtkISRSceneReader::AssembleOutput(const Execution& execution,
  const std::vector<vtkSmartPointer<vtkPolyData>>& blocks, vtkPartitionedDataSetCollection* output)
{
  output->Initialize();
  output->SetNumberOfPartitionedDataSets(static_cast<unsigned int>(blocks.size()));
  vtkNew<vtkDataAssembly> assembly;
  assembly->SetRootNodeName("Scene");
  for (std::size_t i = 0; i < blocks.size(); ++i)
  {
    vtkNew<vtkPartitionedDataSet> partitioned;
    if (blocks[i])
    {
      this->SetReportedRanges(blocks[i]);
      partitioned->SetPartition(0, blocks[i]);
    }
    output->SetPartitionedDataSet(static_cast<unsigned int>(i), partitioned);
    const std::string& name = this->Scene->Elements[execution.Elements[i]].Name;
    output->GetMetaData(static_cast<unsigned int>(i))->Set(vtkCompositeDataSet::NAME(), name.c_str());
    const int node = assembly->AddNode(vtkDataAssembly::MakeValidNodeName(name.c_str()).c_str());
    assembly->AddDataSetIndex(node, static_cast<unsigned int>(i));
  }
  output->SetDataAssembly(assembly);
  double bounds[6];
  if (this->GetSeriesBounds(bounds))
  {
    vtkNew<vtkDoubleArray> seriesBounds;
    seriesBounds->SetName("ISRSeriesBounds");
    seriesBounds->SetNumberOfValues(6);
    for (int k = 0; k < 6; ++k)
      seriesBounds->SetValue(k, bounds[k]);
    output->GetFieldData()->AddArray(seriesBounds);
  }
  vtkNew<vtkIntArray> stepArray;
  stepArray->SetName("ISRTimeStep");
  stepArray->InsertNextValue(execution.Step);
  output->GetFieldData()->AddArray(stepArray);
  // The scene's own index of the step (ISR3D's iteration) and its axis: vtkISRQuantitiesOverTime.
  vtkNew<vtkTypeInt64Array> indexArray;
  indexArray->SetName("ISRTimeStepIndex");
  indexArray->InsertNextValue(this->Scene->TimeSteps[execution.Step].Index);
  output->GetFieldData()->AddArray(indexArray);
  if (this->Scene->HasAxis())
  {
    vtkNew<vtkDoubleArray> axis;
    axis->SetName("ISRAxis");
    axis->SetNumberOfComponents(3);
    axis->InsertNextTuple(this->Scene->Axis.data());
    output->GetFieldData()->AddArray(axis);
  }
}

void vtkISRSceneReader::PrefetchAround(const Execution& execution)
{
  Internals& in = *this->Internal;
  const vtkISRScene& scene = *this->Scene;
  const int step = execution.Step;
  const int direction =
    in.LastTimeStep < 0 || in.LastTimeStep == step ? 0 : (step > in.LastTimeStep ? 1 : -1);
  in.LastTimeStep = step;
  this->CurrentTimeStep = step;
  std::vector<vtkISRCache::Request> wanted;
  if (this->Prefetch)
  {
    const std::uint64_t stepBytes =
      StepBytes(scene, execution.Variant, execution.Mine, execution.Attributes, step);
    for (const int t : vtkISRPrefetchPlan::Plan(step, direction, static_cast<int>(scene.TimeSteps.size()),
           this->PrefetchWindow, stepBytes, execution.Cache->GetBudgetBytes()))
    {
      for (const int e : execution.Mine)
      {
        // Proxies are a small fraction of a step and stand in for it until its meshes are on
        // the GPU: they go first.
        auto add = [&](bool proxies)
        {
          for (auto& request :
            vtkISRSceneRequests::ForElement(scene, execution.Variant, e, t, proxies, execution.Attributes))
            wanted.push_back(std::move(request));
        };
        if (this->PrefetchProxies && !execution.Proxy && scene.HasProxies())
          add(true);
        add(execution.Proxy);
      }
    }
  }
  execution.Cache->Prefetch(wanted);
}

void vtkISRSceneReader::SetReportedRanges(vtkDataSet* block) const
{
  // vtkDataArray::GetRange answers from these keys when they are present (it caches its own
  // results there), so the series range is what every consumer of the range sees.
  vtkPointData* point = block->GetPointData();
  for (int k = 0; k < point->GetNumberOfArrays(); ++k)
  {
    vtkDataArray* array = point->GetArray(k);
    double range[2];
    if (!array || array->GetNumberOfComponents() != 1 || array == point->GetNormals())
      continue;
    vtkInformation* info = array->GetInformation();
    const bool known = this->GetSeriesRange(array->GetName(), range);
    if (!this->ReportSeriesRanges || !known)
    {
      // The array may carry its own range, found when its file was loaded (vtkISRZeroCopy);
      // remove only a series range set here before (then the array's own is computed on demand).
      vtkInformationVector* cached = info->Get(vtkDataArray::PER_COMPONENT());
      const double* reported = cached && cached->GetNumberOfInformationObjects() == 1
                                 ? cached->GetInformationObject(0)->Get(vtkDataArray::COMPONENT_RANGE())
                                 : nullptr;
      if (known && reported && reported[0] == range[0] && reported[1] == range[1])
      {
        info->Remove(vtkDataArray::PER_COMPONENT());
        info->Remove(vtkDataArray::PER_FINITE_COMPONENT());
      }
      continue;
    }
    for (vtkInformationInformationVectorKey* key :
      { vtkDataArray::PER_COMPONENT(), vtkDataArray::PER_FINITE_COMPONENT() })
    {
      vtkNew<vtkInformationVector> components;
      components->SetNumberOfInformationObjects(1);
      components->GetInformationObject(0)->Set(vtkDataArray::COMPONENT_RANGE(), range, 2);
      info->Set(key, components);
    }
  }
}

void vtkISRSceneReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Variant: " << (this->Variant ? this->Variant : "(first)") << "\n";
  os << indent << "UseProxies: " << this->UseProxies << "\n";
  os << indent << "AllowOutsidePaths: " << this->AllowOutsidePaths << "\n";
  os << indent << "CacheBudgetMB: " << this->CacheBudgetMB << "\n";
  os << indent << "IOThreads: " << this->IOThreads << "\n";
  os << indent << "Prefetch: " << this->Prefetch << " (window " << this->PrefetchWindow << ", proxies "
     << this->PrefetchProxies << ")\n";
  os << indent << "ReportSeriesRanges: " << this->ReportSeriesRanges << "\n";
  os << indent << "MultiBlockOutput: " << this->MultiBlockOutput << "\n";
  os << indent << "ComputeArrayRanges: " << this->ComputeArrayRanges << "\n";
  os << indent << "CurrentTimeStep: " << this->CurrentTimeStep << "\n";
}
