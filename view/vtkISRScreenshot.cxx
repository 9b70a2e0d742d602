#include "vtkISRScreenshot.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkUnsignedCharArray.h"

#include <filesystem>

bool vtkISRScreenshot::WritePNG(vtkRenderWindow* window, const std::string& path)
{
  window->Render();
  const int* size = window->GetSize();
  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels.GetPointer(), 0);
  vtkNew<vtkImageData> image;
  image->SetDimensions(size[0], size[1], 1);
  pixels->SetNumberOfComponents(3);
  image->GetPointData()->SetScalars(pixels);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(path.c_str());
  writer->Write();
  return writer->GetErrorCode() == 0 && std::filesystem::exists(path);
}
