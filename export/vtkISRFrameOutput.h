/**
 * @class   vtkISRFrameOutput
 * @brief   Where exported frames go: a movie (.mp4, .avi, .ogv) or a numbered image series.
 *
 * The validation contract: Check() refuses, before anything is rendered, a name whose extension
 * this build does not write, a series pattern without exactly one integer field (`%d`, `%04d`),
 * a folder that does not exist or cannot be written, an odd size for a movie (4:2:0 chroma), a frame
 * rate out of [1, 240] and transparency where the format has no alpha (only PNG series keep it).
 *
 * Nothing appears under a final name half-written: a movie is written to a hidden temporary file
 * beside it (`.NAME.partial`) and renamed by Commit(); each image of a series is written under a
 * temporary name and renamed when complete. An output destroyed without Commit() (an export that
 * failed or was cancelled) removes its temporary file and every image it wrote.
 *
 * Movies: .mp4 by vtkISRMP4Writer (H.264), .avi by vtkFFMPEGWriter, .ogv by vtkOggTheoraWriter.
 * Series frame k (from 0, as FFmpeg's image2 reader counts) goes to the pattern's name for k.
 */
#ifndef vtkISRFrameOutput_h
#define vtkISRFrameOutput_h

#include "vtkISRExportModule.h"

#include <memory>
#include <string>

class vtkImageData;

class VTKISREXPORT_EXPORT vtkISRFrameOutput
{
public:
  enum class Kind
  {
    Movie,
    Series
  };
  struct Settings
  {
    Kind Type = Kind::Movie;
    std::string Path; ///< the movie, or the series' pattern
    int FramesPerSecond = 25;
    int Width = 0;
    int Height = 0;
    bool Transparent = false;
  };

  /// Whether `path`'s extension is a movie's (.mp4, .avi, .ogv, any case).
  static bool IsMovieName(const std::string& path);
  /// "" when `settings` can be written, else the message that says why not (naming the file).
  static std::string Check(const Settings& settings);
  /// The name of series frame `frame` for a pattern Check() accepted.
  static std::string SeriesName(const std::string& pattern, int frame);
  /// Opens an output Check() accepted; throws std::runtime_error naming the file.
  static std::unique_ptr<vtkISRFrameOutput> Open(const Settings& settings);

  virtual ~vtkISRFrameOutput() = default;
  /// Appends a frame of the settings' size (RGB, or RGBA when transparent); throws
  /// std::runtime_error naming the file it could not write.
  virtual void Add(vtkImageData* frame) = 0;
  /// Finishes the output under its final name(s); throws std::runtime_error when it cannot.
  virtual void Commit() = 0;
  /// The frames added so far.
  int GetFramesAdded() const { return this->FramesAdded; }

protected:
  vtkISRFrameOutput() = default;
  int FramesAdded = 0;
};

#endif
