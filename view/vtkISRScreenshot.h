/**
 * @brief   The frame a render window shows, written as a PNG.
 *
 * The pixels are read back after the window's own render: vtkWindowToImageFilter would render
 * again, and its render bypasses the renderer's custom passes (SSAO, shadow cube).
 */
#ifndef vtkISRScreenshot_h
#define vtkISRScreenshot_h

#include "vtkISRViewModule.h"

#include <string>

class vtkRenderWindow;

namespace vtkISRScreenshot
{
/// Renders `window` and writes its frame to `path`; false when the file cannot be written.
VTKISRVIEW_EXPORT bool WritePNG(vtkRenderWindow* window, const std::string& path);
}

#endif
