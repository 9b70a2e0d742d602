/**
 * @class   vtkISRMP4Writer
 * @brief   Writes a movie as H.264 in an MP4 file (what slides and web pages play).
 *
 * This VTK's vtkFFMPEGWriter always writes an AVI (Motion JPEG in Debian's build) whatever the file
 * is called, so an .mp4 from it would be an AVI misnamed. This writer uses the same FFmpeg
 * libraries directly: H.264 (libx264, or MPEG-4 part 2 when this FFmpeg has no H.264 encoder),
 * 4:2:0 chroma, a key frame every second, the index at the front of the file, and the encoder
 * drained at End() so every frame written is in the file.
 *
 * Contract: the input is unsigned char RGB or RGBA (alpha ignored), the same size for every frame;
 * width and height must be even (4:2:0 chroma halves both). Errors set GetError() and
 * GetErrorCode() and are reported with vtkErrorMacro; after an error Write() does nothing and End()
 * still closes the file.
 */
#ifndef vtkISRMP4Writer_h
#define vtkISRMP4Writer_h

#include "vtkGenericMovieWriter.h"
#include "vtkISRExportModule.h"

#include <memory>

class VTKISREXPORT_EXPORT vtkISRMP4Writer : public vtkGenericMovieWriter
{
public:
  static vtkISRMP4Writer* New();
  vtkTypeMacro(vtkISRMP4Writer, vtkGenericMovieWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Frames per second (default 25).
  vtkSetClampMacro(Rate, int, 1, 240);
  vtkGetMacro(Rate, int);
  /// H.264 constant rate factor: 0 lossless, 18 visually lossless (default), 51 worst.
  vtkSetClampMacro(ConstantRateFactor, int, 0, 51);
  vtkGetMacro(ConstantRateFactor, int);

  void Start() override;
  void Write() override;
  void End() override;

  /// The encoder's name once started ("libx264" or "mpeg4").
  const char* GetEncoderName() const;

protected:
  vtkISRMP4Writer();
  ~vtkISRMP4Writer() override;

private:
  vtkISRMP4Writer(const vtkISRMP4Writer&) = delete;
  void operator=(const vtkISRMP4Writer&) = delete;

  void Fail(unsigned long code, const char* what);

  int Rate = 25;
  int ConstantRateFactor = 18;
  struct Encoder;
  std::unique_ptr<Encoder> Internal;
};

#endif
