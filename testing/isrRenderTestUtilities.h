/**
 * @brief   Helpers of the rendering tests: an offscreen window, pixel reads, projections, and
 *          baseline comparison through vtkTesting (threshold stated by each test).
 */
#ifndef isrRenderTestUtilities_h
#define isrRenderTestUtilities_h

#include "vtkISRColorMapping.h"
#include "vtkISRColorMaps.h"
#include "vtkISRDemoScene.h"
#include "vtkISRScene.h"
#include "vtkISRSceneReader.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTesting.h"
#include "vtkTrivialProducer.h"
#include "vtkUnsignedCharArray.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace isrRenderTest
{
struct Scene
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;

  Scene(int width = 400, int height = 300)
  {
    this->Window->SetOffScreenRendering(1);
    this->Window->SetMultiSamples(0);
    this->Window->SetSize(width, height);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->SetBackground(1.0, 1.0, 1.0);
  }

  vtkActor* Add(vtkPolyData* data, double r = 0.8, double g = 0.8, double b = 0.8)
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(data);
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(r, g, b);
    this->Renderer->AddActor(actor);
    return actor;
  }

  /// RGB of the whole window after a render, rows bottom to top.
  std::vector<unsigned char> Pixels()
  {
    this->Window->Render();
    int* size = this->Window->GetSize();
    vtkNew<vtkUnsignedCharArray> data;
    this->Window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, data);
    return std::vector<unsigned char>(data->GetPointer(0), data->GetPointer(0) + 3 * size[0] * size[1]);
  }

  /// Display coordinates of a world point.
  void ToDisplay(double x, double y, double z, int& px, int& py)
  {
    this->Renderer->SetWorldPoint(x, y, z, 1.0);
    this->Renderer->WorldToDisplay();
    const double* d = this->Renderer->GetDisplayPoint();
    px = static_cast<int>(d[0] + 0.5);
    py = static_cast<int>(d[1] + 0.5);
  }
};

/// A plane over [0, width] x [0, 0.25] at height `z` whose value rises and falls three times along
/// x (so the mesh order is not the value order; `phase` shifts the waves) and varies a little
/// along y: triangles only, as the BIN readers deliver.
inline vtkSmartPointer<vtkPolyData> MakeWaves(double z = 0.0, double phase = 0.0, double width = 1.0)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(0, 0, z);
  plane->SetPoint1(width, 0, z);
  plane->SetPoint2(0, 0.25, z);
  plane->SetResolution(96, 8);
  plane->Update();
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->DeepCopy(plane->GetOutput());
  vtkNew<vtkFloatArray> values;
  values->SetName("value");
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    const double* p = data->GetPoint(i);
    values->InsertNextValue(static_cast<float>(0.5 + 0.45 * std::sin(6 * M_PI * p[0] + phase) + 0.2 * p[1]));
  }
  data->GetPointData()->AddArray(values);
  vtkNew<vtkCellArray> triangles;
  auto cells = vtk::TakeSmartPointer(data->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    cells->GetCurrentCell(n, ids);
    const vtkIdType a[3] = { ids[0], ids[1], ids[2] }, b[3] = { ids[0], ids[2], ids[3] };
    triangles->InsertNextCell(3, a);
    triangles->InsertNextCell(3, b);
  }
  data->SetPolys(triangles);
  return data;
}

/// Colour-maps the point array "value" of `actor` (viridis, linear scale over [low, high]).
inline void MapValues(vtkActor* actor, double low, double high)
{
  const vtkISRColorMaps::Registry registry;
  vtkISRColorMapping::Settings settings;
  settings.Attribute = "value";
  settings.ColorMap = *registry.FindColorMap("viridis");
  settings.Scale = *registry.FindScale("linear");
  settings.Range = { { low, high } };
  vtkISRColorMapping::Apply(actor, settings);
}

/// A parallel camera facing the plane of MakeWaves, which then fills a 4:1 window.
inline void LookAtWaves(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(0.5, 0.125, 0);
  camera->SetPosition(0.5, 0.125, 1);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(0.125);
  renderer->ResetCameraClippingRange();
}

/// Per-pixel brightness ratio with/without an effect: the effect's multiplicative factor.
inline double Ratio(
  const std::vector<unsigned char>& with, const std::vector<unsigned char>& without, int width, int x, int y)
{
  const std::size_t i = 3 * (static_cast<std::size_t>(y) * width + x);
  const double a = with[i] + with[i + 1] + with[i + 2];
  const double b = without[i] + without[i + 1] + without[i + 2];
  return b > 0 ? a / b : 1.0;
}

/// Mean of Ratio over a square of half-size `r` around (x, y).
inline double MeanRatio(const std::vector<unsigned char>& with, const std::vector<unsigned char>& without,
  int width, int x, int y, int r = 2)
{
  const int height = static_cast<int>(with.size() / 3 / width);
  if (x - r < 0 || y - r < 0 || x + r >= width || y + r >= height)
    throw std::out_of_range(
      "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the image");
  double sum = 0;
  int n = 0;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx, ++n)
      sum += Ratio(with, without, width, x + dx, y + dy);
  return sum / n;
}

/**
 * Compares the window with testing/baselines/NAME.png (alternates NAME_1.png ...). A missing
 * baseline fails and leaves the image in Testing/Temporary/NAME.png to be looked at and copied.
 */
inline int CompareWithBaseline(vtkRenderWindow* window, const std::string& name, double threshold)
{
  vtkNew<vtkTesting> testing;
  const std::string temporary = std::string(ISR_BINARY_DIR) + "/Testing/Temporary";
  std::filesystem::create_directories(temporary);
  testing->AddArgument("-V");
  testing->AddArgument((std::string(ISR_BASELINE_DIR) + "/" + name + ".png").c_str());
  testing->AddArgument("-T");
  testing->AddArgument(temporary.c_str());
  // The frame as rendered (back buffer after Render): vtkTesting's own window capture goes
  // through vtkWindowToImageFilter, which re-renders without the renderer's custom passes.
  window->Render();
  int* size = window->GetSize();
  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels);
  vtkNew<vtkImageData> image;
  image->SetDimensions(size[0], size[1], 1);
  pixels->SetNumberOfComponents(3);
  image->GetPointData()->SetScalars(pixels);
  vtkNew<vtkTrivialProducer> producer;
  producer->SetOutput(image);
  std::ostringstream report;
  const int result = testing->RegressionTest(producer, threshold, report);
  // vtkTesting's report carries the measured error: keep it in the test log.
  const std::string text = report.str();
  const std::size_t at = text.find("ImageError");
  std::cerr << name << ": " << (at == std::string::npos ? text.substr(0, 300) : text.substr(at, 60)) << "\n";
  return result;
}

/// Pixel statistics of the current frame against a baseline PNG of the same size.
struct Difference
{
  double MeanAbsolute = 1e9;    ///< mean |difference| per channel, 0..255
  double FractionAbove24 = 1.0; ///< pixels whose largest channel difference exceeds 24
};

/**
 * A stricter check than vtkTesting's (whose vtkImageDifference ignores per-pixel differences
 * below a large colour threshold, so a subtle effect such as ambient occlusion can vanish without
 * the test noticing): the frame against testing/baselines/NAME.png, pixel by pixel.
 */
inline Difference CompareStrict(vtkRenderWindow* window, const std::string& name)
{
  Difference result;
  vtkNew<vtkPNGReader> reader;
  const std::string path = std::string(ISR_BASELINE_DIR) + "/" + name + ".png";
  if (!std::filesystem::exists(path))
    return result;
  reader->SetFileName(path.c_str());
  reader->Update();
  window->Render();
  int* size = window->GetSize();
  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels);
  vtkImageData* baseline = reader->GetOutput();
  int* dims = baseline->GetDimensions();
  if (dims[0] != size[0] || dims[1] != size[1])
    return result;
  vtkDataArray* expected = baseline->GetPointData()->GetScalars();
  const int components = expected->GetNumberOfComponents();
  double sum = 0;
  std::size_t above = 0;
  const std::size_t n = static_cast<std::size_t>(size[0]) * size[1];
  for (std::size_t i = 0; i < n; ++i)
  {
    double largest = 0;
    for (int c = 0; c < 3; ++c)
    {
      const double d =
        std::abs(expected->GetComponent(static_cast<vtkIdType>(i), c) - pixels->GetValue(3 * i + c));
      sum += d;
      largest = std::max(largest, d);
    }
    above += largest > 24 ? 1 : 0;
  }
  (void)components;
  result.MeanAbsolute = sum / (3.0 * n);
  result.FractionAbove24 = static_cast<double>(above) / n;
  return result;
}

/**
 * Generates a small demo scene (two time steps, no proxies) into `directory`, reads the clipped
 * variant's last step with `reader` and adds one actor per element in the scene's own colours.
 */
inline void AddClippedDemo(Scene& scene, vtkISRSceneReader* reader, const std::string& directory)
{
  vtkISRDemoScene::Options options;
  options.TimeSteps = 2;
  options.Proxies = false;
  const std::string path = vtkISRDemoScene::Generate(directory, options);
  reader->SetFileName(path.c_str());
  reader->SetVariant("clipped");
  reader->UpdateInformation();
  reader->GetOutputInformation(0)->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), 1e30);
  reader->Update();
  auto* output = reader->GetOutput();
  for (unsigned int i = 0; i < output->GetNumberOfPartitionedDataSets(); ++i)
  {
    const auto& color = reader->GetScene()->Elements[i].Color;
    scene.Add(vtkPolyData::SafeDownCast(output->GetPartitionedDataSet(i)->GetPartition(0)), color[0],
      color[1], color[2]);
  }
}

inline unsigned int GLErrors()
{
  unsigned int count = 0;
  while (glGetError() != GL_NO_ERROR && count < 100)
    ++count;
  return count;
}
}

#endif
