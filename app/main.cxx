// isr-viewer: the standalone app. With --screenshot, --movie or --frames it renders offscreen and exits.
#include "isrHeadless.h"
#include "isrMainWindow.h"

#include "vtkISRHeapPolicy.h"
#include "vtkISRViewOptions.h"

#include "QVTKOpenGLNativeWidget.h"

#include <QApplication>
#include <QSurfaceFormat>

#include <iostream>

int main(int argc, char* argv[])
{
  vtkISRViewOptions options;
  if (const std::string error = options.Parse(argc, argv); !error.empty())
  {
    std::cerr << "isr-viewer: " << error << "\n";
    return 2;
  }
  if (options.Help)
  {
    std::cout << vtkISRViewOptions::Usage("isr-viewer");
    return 0;
  }
  if (!options.Screenshot.empty() || !options.Movie.empty() || !options.Frames.empty())
    return isrHeadless::Run(options);
  if (!options.Compare.empty())
  {
    std::cerr << "isr-viewer: --compare shows two runs with --screenshot, --movie or --frames only so far "
                 "(the window "
                 "shows one)\n";
    return 2;
  }

  vtkISRHeapPolicy::KeepFreedMemory();
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication application(argc, argv);
  QApplication::setOrganizationName("isr-viewer");
  QApplication::setApplicationName("isr-viewer");
  isrMainWindow window(options);
  if (!window.LastError().isEmpty())
    return 1; // a bad --colormap-file, already reported
  window.show();
  if (!window.OpenScene(options.Scene.empty() ? QString() : QString::fromStdString(options.Scene)))
    return 1;
  return QApplication::exec();
}
