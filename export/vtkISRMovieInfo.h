/**
 * @brief   What a movie file holds, read back by decoding it: container, codec, size, frames.
 *
 * The exporter's tests and `isr bench export` check movies with it: the frame count is the number
 * of frames the decoder returns (not the container's claim), so a movie whose last frames were
 * never flushed, or whose stream does not decode, is caught. FFmpeg's libraries, as used by this
 * VTK's vtkFFMPEGVideoSource, do the reading.
 */
#ifndef vtkISRMovieInfo_h
#define vtkISRMovieInfo_h

#include "vtkISRExportModule.h"

#include <string>

struct VTKISREXPORT_EXPORT vtkISRMovieInfo
{
  std::string Container; ///< FFmpeg's name of the format, e.g. "mov,mp4,m4a,3gp,3g2,mj2", "avi", "ogg"
  std::string Codec;     ///< e.g. "h264", "mjpeg", "theora"
  int Width = 0;
  int Height = 0;
  int Frames = 0;               ///< frames decoded
  double FramesPerSecond = 0.0; ///< the stream's average rate
  std::string Error;            ///< empty when the file was read to its end

  /// Decodes every frame of the first video stream of `path`.
  static vtkISRMovieInfo Read(const std::string& path);
};

#endif
