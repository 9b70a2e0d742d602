# vtkObject classes, wrapped for Python (cmake/isrPython.cmake), and plain C++.
set(classes
  vtkISRMP4Writer)
set(plain_classes
  vtkISRAnimationExport
  vtkISRFrameOutput
  vtkISRMovieInfo)

vtk_module_add_module(ISR::Export
  CLASSES ${classes}
  NOWRAP_CLASSES ${plain_classes})

# The MP4 writer and the movie reader use FFmpeg's libraries, the ones VTK::IOFFMPEG links.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ISR_FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)
vtk_module_link(ISR::Export PRIVATE PkgConfig::ISR_FFMPEG)
