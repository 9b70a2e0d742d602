#include "vtkISRSceneVerify.h"

#include "vtkISRBinFile.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>

namespace
{
struct MeshJob
{
  int Variant, Element, TimeStep;
  bool Proxy;
};

std::string LimitsMismatch(const vtkISRScene::Limits& cached, const vtkISRBinFormat::Header& header)
{
  if (cached.Vertices != header.VertexCount)
    return "vertex count " + std::to_string(header.VertexCount) + " but the scene's cached limits say " +
           std::to_string(cached.Vertices);
  if (cached.Triangles != header.TriangleCount)
    return "triangle count " + std::to_string(header.TriangleCount) + " but the scene's cached limits say " +
           std::to_string(cached.Triangles);
  for (int i = 0; i < 6; ++i)
  {
    if (cached.Bounds[i] != header.Bounds[i])
      return "bounds differ from the scene's cached limits";
  }
  return std::string();
}
}

void vtkISRSceneVerify::ParallelFor(
  std::size_t count, int threads, const std::function<void(std::size_t)>& task)
{
  std::atomic<std::size_t> next{ 0 };
  auto run = [&]()
  {
    for (std::size_t i = next++; i < count; i = next++)
      task(i);
  };
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(count)));
  std::vector<std::thread> pool;
  for (int i = 1; i < n; ++i)
    pool.emplace_back(run);
  run();
  for (auto& thread : pool)
    thread.join();
}

vtkISRSceneVerify::Report vtkISRSceneVerify::Verify(const vtkISRScene& scene, int threads)
{
  std::vector<MeshJob> jobs;
  for (int v = 0; v < static_cast<int>(scene.Variants.size()); ++v)
    for (int e = 0; e < static_cast<int>(scene.Elements.size()); ++e)
      for (int t = 0; t < static_cast<int>(scene.TimeSteps.size()); ++t)
        for (const bool proxy : { false, true })
          if (!proxy || scene.HasProxies())
            jobs.push_back({ v, e, t, proxy });

  Report report;
  std::mutex mutex;
  // Per-job problem lists keep the report in a stable order whatever the thread timing.
  std::vector<std::vector<std::string>> problems(jobs.size());
  std::atomic<std::uint64_t> files{ 0 }, bytes{ 0 };

  ParallelFor(jobs.size(), threads,
    [&](std::size_t j)
    {
      const MeshJob& job = jobs[j];
      std::vector<std::string>& out = problems[j];
      std::string meshPath;
      try
      {
        meshPath = job.Proxy ? scene.ProxyPath(job.Variant, job.Element, job.TimeStep)
                             : scene.MeshPath(job.Variant, job.Element, job.TimeStep);
      }
      catch (const std::exception& e)
      {
        out.push_back(e.what());
        return;
      }
      std::shared_ptr<vtkISRBinFile> mesh;
      try
      {
        vtkISRBinFile::OpenOptions options;
        options.Mode = vtkISRMappedFile::Mode::Read;
        options.CheckFinite = false; // VerifyPayload reports every payload problem at once
        mesh = vtkISRBinFile::Open(meshPath, options);
        ++files;
        bytes += mesh->GetMapping()->GetSize();
        if (!mesh->IsMesh())
        {
          out.push_back(meshPath + ": kind: " + vtkISRBinFormat::KindName(mesh->GetHeader().Kind) +
                        ", where a mesh was expected");
          return;
        }
        mesh->VerifyPayload(out);
        if (!job.Proxy && scene.HasCachedLimits())
        {
          const std::string mismatch =
            LimitsMismatch(scene.GetLimits(job.Variant, job.Element, job.TimeStep), mesh->GetHeader());
          if (!mismatch.empty())
            out.push_back(meshPath + ": " + mismatch);
        }
      }
      catch (const std::exception& e)
      {
        out.push_back(e.what());
        return;
      }
      for (int a = 0; a < static_cast<int>(scene.Attributes.size()); ++a)
      {
        if (!scene.ElementHasAttribute(job.Element, a))
          continue;
        const vtkISRScene::Attribute& attribute = scene.Attributes[a];
        const std::string path = vtkISRScene::AttributePath(meshPath, attribute.Name);
        try
        {
          vtkISRBinFile::OpenOptions options;
          options.Mode = vtkISRMappedFile::Mode::Read;
          options.CheckFinite = false;
          auto values = vtkISRBinFile::Open(path, options);
          ++files;
          bytes += values->GetMapping()->GetSize();
          if (!values->IsAttribute())
          {
            out.push_back(path + ": kind: " + vtkISRBinFormat::KindName(values->GetHeader().Kind) +
                          ", where an attribute was expected");
            continue;
          }
          std::string nameProblem = values->AttributeNameProblem(attribute.Name);
          if (!nameProblem.empty())
            out.push_back(std::move(nameProblem));
          if (values->GetVertexCount() != mesh->GetVertexCount())
            out.push_back(path + ": vertex count: " + std::to_string(values->GetVertexCount()) +
                          " values for a mesh of " + std::to_string(mesh->GetVertexCount()) + " vertices");
          values->VerifyPayload(out);
          const double* range = values->GetHeader().ValueRange;
          if (!job.Proxy && attribute.HasRange && values->GetVertexCount() > 0 &&
              (range[0] < attribute.Range[0] || range[1] > attribute.Range[1]))
            out.push_back(path + ": values outside the scene's series range of \"" + attribute.Name + "\"");
        }
        catch (const std::exception& e)
        {
          out.push_back(e.what());
        }
      }
    });

  for (auto& list : problems)
    report.Problems.insert(report.Problems.end(), list.begin(), list.end());
  report.FilesChecked = files;
  report.BytesChecked = bytes;
  (void)mutex;
  return report;
}

void vtkISRSceneVerify::ReadLimits(vtkISRScene& scene, int threads)
{
  std::vector<std::string> errors;
  ReadLimits(scene, threads, errors);
  if (!errors.empty())
    throw std::runtime_error(errors.front());
}

void vtkISRSceneVerify::ReadLimits(vtkISRScene& scene, int threads, std::vector<std::string>& problems)
{
  const std::size_t elements = scene.Elements.size(), steps = scene.TimeSteps.size();
  const std::size_t count = scene.Variants.size() * elements * steps;
  std::vector<vtkISRScene::Limits> limits(count);
  std::vector<std::string> errors(count);
  ParallelFor(count, threads,
    [&](std::size_t i)
    {
      const int v = static_cast<int>(i / (elements * steps));
      const int e = static_cast<int>((i / steps) % elements);
      const int t = static_cast<int>(i % steps);
      try
      {
        const std::string path = scene.MeshPath(v, e, t);
        const vtkISRBinFormat::Header header = vtkISRBinFile::ReadHeader(path);
        if (header.Kind != vtkISRBinFormat::KindMesh)
          throw std::runtime_error(
            path + ": kind: " + vtkISRBinFormat::KindName(header.Kind) + ", where a mesh was expected");
        std::copy(header.Bounds, header.Bounds + 6, limits[i].Bounds.begin());
        limits[i].Vertices = header.VertexCount;
        limits[i].Triangles = header.TriangleCount;
      }
      catch (const std::exception& ex)
      {
        errors[i] = ex.what();
      }
    });
  for (const auto& error : errors)
  {
    if (!error.empty())
      problems.push_back(error);
  }
  scene.ResetLimits();
  for (std::size_t i = 0; i < count; ++i)
  {
    scene.SetLimits(static_cast<int>(i / (elements * steps)), static_cast<int>((i / steps) % elements),
      static_cast<int>(i % steps), limits[i]);
  }
}
