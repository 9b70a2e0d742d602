#include "vtkISRBinReader.h"

#include "vtkISRBinFile.h"
#include "vtkISRZeroCopy.h"

#include "vtkDataArraySelection.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <dirent.h>
#include <stdexcept>

vtkStandardNewMacro(vtkISRBinReader);

vtkISRBinReader::vtkISRBinReader()
  : AttributeSelection(vtkDataArraySelection::New())
{
  this->SetNumberOfInputPorts(0);
}

vtkISRBinReader::~vtkISRBinReader()
{
  this->SetFileName(nullptr);
  this->AttributeSelection->Delete();
}

bool vtkISRBinReader::FilesChanged()
{
  for (const auto& weak : this->ReadFiles)
  {
    const std::shared_ptr<vtkISRMappedFile> file = weak.lock();
    if (file && (file->HasFaulted() || vtkISRFileStamp::OfPath(file->GetPath()) != file->GetStamp()))
      return true;
  }
  return false;
}

vtkMTimeType vtkISRBinReader::GetMTime()
{
  if (this->FilesChanged())
  {
    this->ReadFiles.clear();
    this->Modified();
  }
  return std::max(this->Superclass::GetMTime(), this->AttributeSelection->GetMTime());
}

int vtkISRBinReader::CanReadFile(const char* fileName)
{
  if (!fileName)
  {
    return 0;
  }
  std::FILE* file = std::fopen(fileName, "rb");
  if (!file)
  {
    return 0;
  }
  char magic[sizeof(vtkISRBinFormat::Magic)] = {};
  const bool ok = std::fread(magic, 1, sizeof(magic), file) == sizeof(magic) &&
                  std::memcmp(magic, vtkISRBinFormat::Magic, sizeof(magic)) == 0;
  std::fclose(file);
  return ok ? 1 : 0;
}

std::vector<std::pair<std::string, std::string>> vtkISRBinReader::FindAttributeFiles() const
{
  std::vector<std::pair<std::string, std::string>> found;
  const std::string mesh = this->FileName;
  const std::size_t slash = mesh.rfind('/');
  const std::string directory = slash == std::string::npos ? "." : mesh.substr(0, slash);
  std::string stem = slash == std::string::npos ? mesh : mesh.substr(slash + 1);
  if (stem.size() > 4 && stem.compare(stem.size() - 4, 4, ".bin") == 0)
  {
    stem.resize(stem.size() - 4);
  }
  DIR* dir = ::opendir(directory.c_str());
  if (!dir)
  {
    return found;
  }
  const std::string prefix = stem + ".";
  while (const dirent* entry = ::readdir(dir))
  {
    const std::string name = entry->d_name;
    if (name.size() <= prefix.size() + 4 || name.compare(0, prefix.size(), prefix) != 0 ||
        name.compare(name.size() - 4, 4, ".bin") != 0)
    {
      continue;
    }
    const std::string middle = name.substr(prefix.size(), name.size() - prefix.size() - 4);
    // `mesh.proxy.wss.bin` belongs to the proxy (`mesh.proxy.bin`, itself skipped below because
    // its header says mesh), not to this mesh.
    if (middle.find('.') != std::string::npos)
    {
      continue;
    }
    const std::string path = directory + "/" + name;
    try
    {
      const vtkISRBinFormat::Header header = vtkISRBinFile::ReadHeader(path);
      if (header.Kind == vtkISRBinFormat::KindAttribute)
      {
        found.emplace_back(vtkISRBinFormat::AttributeName(header), path);
      }
    }
    catch (const std::exception& e)
    {
      vtkWarningMacro(<< "Skipping attribute file " << e.what());
    }
  }
  ::closedir(dir);
  std::sort(found.begin(), found.end());
  return found;
}

int vtkISRBinReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // A failure here leaves the pipeline's output as it was: cleared, so that data of a file that
  // has become unreadable (or whose mapping lost its pages) is not shown on.
  auto fail = [this, outputVector](const std::string& message)
  {
    vtkErrorMacro(<< message);
    if (vtkPolyData* output = vtkPolyData::GetData(outputVector, 0))
      output->Initialize();
    this->ReadFiles.clear();
    return 0;
  };
  if (!this->FileName || !*this->FileName)
    return fail("No FileName set.");
  try
  {
    const vtkISRBinFormat::Header header = vtkISRBinFile::ReadHeader(this->FileName);
    if (header.Kind == vtkISRBinFormat::KindAttribute)
      return fail(std::string(this->FileName) + ": kind: an attribute file, not a mesh or agents");
  }
  catch (const std::exception& e)
  {
    return fail(e.what());
  }
  if (this->ScannedFileName != this->FileName)
  {
    // Keep the user's choices for attributes that still exist; new ones start enabled.
    this->AttributeFiles = this->FindAttributeFiles();
    for (const auto& attribute : this->AttributeFiles)
    {
      if (!this->AttributeSelection->ArrayExists(attribute.first.c_str()))
      {
        this->AttributeSelection->AddArray(attribute.first.c_str(), true);
      }
    }
    this->ScannedFileName = this->FileName;
  }
  return 1;
}

int vtkISRBinReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  try
  {
    vtkISRBinFile::OpenOptions options;
    options.Mode = this->UseMemoryMap ? vtkISRMappedFile::Mode::Map : vtkISRMappedFile::Mode::Read;
    auto file = vtkISRBinFile::Open(this->FileName, options);
    std::vector<std::shared_ptr<vtkISRBinFile>> attributes;
    for (const auto& attribute : this->AttributeFiles)
    {
      if (this->AttributeSelection->ArrayIsEnabled(attribute.first.c_str()))
      {
        attributes.push_back(vtkISRBinFile::Open(attribute.second, options));
      }
    }
    output->ShallowCopy(file->IsAgents() ? vtkISRZeroCopy::MakeAgentsPolyData(file, attributes)
                                         : vtkISRZeroCopy::MakePolyData(file, attributes));
    this->ReadFiles = { file->GetMapping() };
    for (const auto& attribute : attributes)
      this->ReadFiles.push_back(attribute->GetMapping());
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    output->Initialize();
    this->ReadFiles.clear();
    return 0;
  }
  return 1;
}

void vtkISRBinReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "UseMemoryMap: " << this->UseMemoryMap << "\n";
  os << indent << "Attributes: " << this->AttributeSelection->GetNumberOfArrays() << "\n";
}
