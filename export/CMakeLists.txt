set(classes
  vtkISRAnimationExport
  vtkISRFrameOutput
  vtkISRMovieInfo
  vtkISRMP4Writer)

vtk_module_add_module(ISR::Export
  CLASSES ${classes})

# The MP4 writer and the movie reader use FFmpeg's libraries, the ones VTK::IOFFMPEG links.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ISR_FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)
vtk_module_link(ISR::Export PRIVATE PkgConfig::ISR_FFMPEG)
