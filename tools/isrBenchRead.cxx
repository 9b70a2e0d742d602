// `isr bench read`: render-ready polydata from BIN versus .vtp (raw and zlib) versus a plain copy.
#include "isrBench.h"

#include "vtkISRBinReader.h"
#include "vtkISRDemoScene.h"
#include "vtkISRScene.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <fcntl.h>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>
#include <vector>

namespace
{
vtkSmartPointer<vtkPolyData> ReadBin(const std::string& path)
{
  vtkNew<vtkISRBinReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  if (reader->GetOutput()->GetNumberOfPoints() == 0)
    throw std::runtime_error(path + ": the BIN reader produced no points");
  return reader->GetOutput();
}

vtkSmartPointer<vtkPolyData> ReadVtp(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  if (reader->GetOutput()->GetNumberOfPoints() == 0)
    throw std::runtime_error(path + ": the VTP reader produced no points");
  return reader->GetOutput();
}

void WriteVtp(vtkPolyData* data, const std::string& path, bool zlib)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  if (zlib)
    writer->SetCompressorTypeToZLib();
  else
    writer->SetCompressorTypeToNone();
  if (!writer->Write())
    throw std::runtime_error(path + ": cannot write");
}

std::uint64_t CopyFile(const std::string& path, std::vector<char>& buffer)
{
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0)
    throw std::runtime_error(path + ": cannot open");
  std::uint64_t total = 0;
  for (;;)
  {
    if (buffer.size() < total + (1 << 20))
      buffer.resize(total + (64 << 20));
    const ssize_t n = ::read(fd, buffer.data() + total, buffer.size() - total);
    if (n <= 0)
      break;
    total += static_cast<std::uint64_t>(n);
  }
  ::close(fd);
  return total;
}
}

int isrBenchRead(const isrBenchContext& context)
{
  namespace fs = std::filesystem;
  vtkISRDemoScene::Options options;
  options.TimeSteps = 1;
  options.Proxies = false;
  if (!vtkISRDemoScene::ParseSize(context.Size.empty() ? "large" : context.Size, options.MeshSize))
    throw std::runtime_error("--size: \"" + context.Size + "\" is not small, medium or large");
  const std::string scenePath = vtkISRDemoScene::Generate(context.WorkDirectory + "/scene", options);
  const vtkISRScene scene = vtkISRScene::Load(scenePath);

  // The whole time step of the full variant: every element with its attributes.
  std::vector<std::string> binFiles, meshes, rawFiles, zlibFiles;
  for (int e = 0; e < static_cast<int>(scene.Elements.size()); ++e)
  {
    const std::string mesh = scene.MeshPath(0, e, 0);
    meshes.push_back(mesh);
    binFiles.push_back(mesh);
    for (int a = 0; a < static_cast<int>(scene.Attributes.size()); ++a)
      if (scene.ElementHasAttribute(e, a))
        binFiles.push_back(vtkISRScene::AttributePath(mesh, scene.Attributes[a].Name));
    auto data = ReadBin(mesh);
    rawFiles.push_back(context.WorkDirectory + "/" + scene.Elements[e].Name + ".raw.vtp");
    zlibFiles.push_back(context.WorkDirectory + "/" + scene.Elements[e].Name + ".zlib.vtp");
    WriteVtp(data, rawFiles.back(), false);
    WriteVtp(data, zlibFiles.back(), true);
  }

  std::vector<vtkSmartPointer<vtkPolyData>> keep;
  const double binMs = isrMedianMs(context.Repeats,
    [&]()
    {
      keep.clear();
      for (const auto& mesh : meshes)
        keep.push_back(ReadBin(mesh));
    });
  const double rawMs = isrMedianMs(context.Repeats,
    [&]()
    {
      keep.clear();
      for (const auto& file : rawFiles)
        keep.push_back(ReadVtp(file));
    });
  const double zlibMs = isrMedianMs(context.Repeats,
    [&]()
    {
      keep.clear();
      for (const auto& file : zlibFiles)
        keep.push_back(ReadVtp(file));
    });
  std::vector<char> buffer;
  std::uint64_t bytes = 0;
  const double copyMs = isrMedianMs(context.Repeats,
    [&]()
    {
      bytes = 0;
      for (const auto& file : binFiles)
        bytes += CopyFile(file, buffer);
    });
  keep.clear();

  const std::string suite = "read";
  context.Report(suite, "bytes", static_cast<double>(bytes), "B");
  context.Report(suite, "bin_ms", binMs, "ms");
  context.Report(suite, "vtp_raw_ms", rawMs, "ms");
  context.Report(suite, "vtp_zlib_ms", zlibMs, "ms");
  context.Report(suite, "copy_ms", copyMs, "ms");
  context.Report(suite, "speedup_vs_vtp_raw", rawMs / binMs, "x");
  context.Report(suite, "ratio_to_copy", binMs / copyMs, "x");
  return 0;
}
