#include "vtkISRScreenshot.h"

#include "vtkImageData.h"
#include "vtkImageExtractComponents.h"
#include "vtkImageWriter.h"
#include "vtkJPEGWriter.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

vtkISRScreenshot::Format vtkISRScreenshot::FormatOf(const std::string& path)
{
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".png")
    return Format::PNG;
  if (extension == ".jpg" || extension == ".jpeg")
    return Format::JPEG;
  return Format::Unknown;
}

std::string vtkISRScreenshot::CheckName(const std::string& path)
{
  if (FormatOf(path) != Format::Unknown)
    return "";
  const std::string extension = std::filesystem::path(path).extension().string();
  return path + ": " +
         (extension.empty() ? "no extension" : "unknown image extension \"" + extension + "\"") +
         " (.png, .jpg or .jpeg)";
}

vtkSmartPointer<vtkImageData> vtkISRScreenshot::Capture(vtkRenderWindow* window, bool alpha)
{
  const int* size = window->GetSize();
  vtkNew<vtkUnsignedCharArray> pixels;
  if (alpha)
    window->GetRGBACharPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels.GetPointer(), 0);
  else
    window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels.GetPointer(), 0);
  pixels->SetNumberOfComponents(alpha ? 4 : 3);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(size[0], size[1], 1);
  image->GetPointData()->SetScalars(pixels);
  return image;
}

bool vtkISRScreenshot::WriteImage(vtkImageData* image, const std::string& path)
{
  const Format format = FormatOf(path);
  if (format == Format::Unknown)
    return false;
  vtkSmartPointer<vtkImageWriter> writer;
  vtkSmartPointer<vtkImageData> input = image;
  if (format == Format::JPEG)
  {
    vtkNew<vtkJPEGWriter> jpeg;
    jpeg->SetQuality(95);
    writer = jpeg.GetPointer();
    if (image->GetNumberOfScalarComponents() == 4)
    {
      vtkNew<vtkImageExtractComponents> rgb;
      rgb->SetInputData(image);
      rgb->SetComponents(0, 1, 2);
      rgb->Update();
      input = rgb->GetOutput();
    }
  }
  else
    writer = vtkSmartPointer<vtkPNGWriter>::New();
  writer->SetInputData(input);
  writer->SetFileName(path.c_str());
  writer->Write();
  return writer->GetErrorCode() == 0 && std::filesystem::exists(path);
}

bool vtkISRScreenshot::Write(vtkRenderWindow* window, const std::string& path)
{
  if (FormatOf(path) == Format::Unknown)
    return false;
  window->Render();
  return WriteImage(Capture(window, false), path);
}
