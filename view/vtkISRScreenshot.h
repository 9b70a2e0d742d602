/**
 * @brief   The frame a render window shows, written as a PNG or a JPEG.
 *
 * The pixels are read back after the window's own render: vtkWindowToImageFilter would render
 * again, and its render bypasses the renderer's custom passes (SSAO, shadow cube). The format is
 * the file name's extension (case-insensitive): .png, .jpg or .jpeg; any other is refused before
 * anything is rendered or written, so a name never gets bytes of another format.
 */
#ifndef vtkISRScreenshot_h
#define vtkISRScreenshot_h

#include "vtkISRViewModule.h"

#include "vtkImageData.h" // Capture returns one
#include "vtkSmartPointer.h"

#include <string>

class vtkRenderWindow;

namespace vtkISRScreenshot
{
enum class Format
{
  Unknown,
  PNG,
  JPEG
};
/// The format `path` asks for by its extension.
VTKISRVIEW_EXPORT Format FormatOf(const std::string& path);
/// "" when `path` names a format Write() knows, else the message that says why not.
VTKISRVIEW_EXPORT std::string CheckName(const std::string& path);
/// The frame `window` shows now (no render): RGB, or RGBA with `alpha` (the window needs alpha
/// bit planes for the background's alpha to be 0).
VTKISRVIEW_EXPORT vtkSmartPointer<vtkImageData> Capture(vtkRenderWindow* window, bool alpha);
/// Writes `image` to `path` in the format of its extension; false when the extension is unknown
/// or the file cannot be written. JPEG drops an alpha channel.
VTKISRVIEW_EXPORT bool WriteImage(vtkImageData* image, const std::string& path);
/// Renders `window` and writes its frame to `path` in the format of its extension (JPEG at
/// quality 95); false when the extension is unknown or the file cannot be written.
VTKISRVIEW_EXPORT bool Write(vtkRenderWindow* window, const std::string& path);
}

#endif
