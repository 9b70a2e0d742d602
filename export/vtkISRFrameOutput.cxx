#include "vtkISRFrameOutput.h"

#include "vtkISRMP4Writer.h"
#include "vtkISRScreenshot.h"

#include "vtkFFMPEGWriter.h"
#include "vtkImageData.h"
#include "vtkOggTheoraWriter.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

namespace
{
std::string LowerExtension(const std::string& path)
{
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

/// The one integer field of a series pattern: its position, length and width; false when the
/// pattern has none, more than one, or another conversion (`%%` is a literal percent sign).
bool FindField(const std::string& pattern, std::size_t& at, std::size_t& length, int& width)
{
  int fields = 0;
  for (std::size_t i = 0; i < pattern.size(); ++i)
  {
    if (pattern[i] != '%')
      continue;
    if (i + 1 < pattern.size() && pattern[i + 1] == '%')
    {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j])) && j - i <= 3)
      ++j;
    if (j >= pattern.size() || pattern[j] != 'd')
      return false;
    at = i;
    length = j + 1 - i;
    width = j > i + 1 ? std::stoi(pattern.substr(i + 1, j - i - 1)) : 0;
    ++fields;
    i = j;
  }
  return fields == 1;
}

std::string Unescaped(const std::string& text)
{
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i)
  {
    out += text[i];
    if (text[i] == '%' && i + 1 < text.size() && text[i + 1] == '%')
      ++i;
  }
  return out;
}

std::string CheckFolder(const std::string& path)
{
  const fs::path folder = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : fs::path(".");
  std::error_code error;
  if (!fs::is_directory(folder, error))
    return path + ": the folder \"" + folder.string() + "\" does not exist";
  if (::access(folder.c_str(), W_OK) != 0)
    return path + ": the folder \"" + folder.string() + "\" cannot be written";
  return "";
}

fs::path Partial(const fs::path& final)
{
  return final.parent_path() / ("." + final.filename().string() + ".partial");
}

class MovieOutput final : public vtkISRFrameOutput
{
public:
  explicit MovieOutput(const Settings& settings)
    : Final(settings.Path)
    , Temporary(Partial(settings.Path))
  {
    const std::string extension = LowerExtension(settings.Path);
    if (extension == ".mp4")
    {
      auto mp4 = vtkSmartPointer<vtkISRMP4Writer>::New();
      mp4->SetRate(settings.FramesPerSecond);
      this->Writer = mp4;
    }
    else if (extension == ".avi")
    {
      auto avi = vtkSmartPointer<vtkFFMPEGWriter>::New();
      avi->SetRate(settings.FramesPerSecond);
      avi->SetQuality(2);
      this->Writer = avi;
    }
    else
    {
      auto ogv = vtkSmartPointer<vtkOggTheoraWriter>::New();
      ogv->SetRate(settings.FramesPerSecond);
      ogv->SetQuality(2);
      this->Writer = ogv;
    }
    this->Writer->SetFileName(this->Temporary.c_str());
  }

  ~MovieOutput() override
  {
    if (this->Started)
      this->Writer->End();
    if (!this->Committed)
    {
      std::error_code ignored;
      fs::remove(this->Temporary, ignored);
    }
  }

  void Add(vtkImageData* frame) override
  {
    this->Writer->SetInputData(frame);
    if (!this->Started)
    {
      this->Writer->Start();
      this->Started = true;
    }
    if (!this->Writer->GetError())
      this->Writer->Write();
    if (this->Writer->GetError() || !fs::exists(this->Temporary))
      throw std::runtime_error(this->Final.string() + ": cannot write the movie (frame " +
                               std::to_string(this->FramesAdded + 1) + ")");
    ++this->FramesAdded;
  }

  void Commit() override
  {
    if (this->Started)
      this->Writer->End();
    this->Started = false;
    std::error_code error;
    if (this->Writer->GetError() || this->FramesAdded == 0)
      throw std::runtime_error(this->Final.string() + ": the movie could not be finished");
    fs::rename(this->Temporary, this->Final, error);
    if (error)
      throw std::runtime_error(
        this->Final.string() + ": cannot rename the finished movie (" + error.message() + ")");
    this->Committed = true;
  }

private:
  fs::path Final;
  fs::path Temporary;
  vtkSmartPointer<vtkGenericMovieWriter> Writer;
  bool Started = false;
  bool Committed = false;
};

class SeriesOutput final : public vtkISRFrameOutput
{
public:
  explicit SeriesOutput(const Settings& settings)
    : Pattern(settings.Path)
  {
  }

  ~SeriesOutput() override
  {
    if (this->Committed)
      return;
    std::error_code ignored;
    for (const fs::path& written : this->Written)
      fs::remove(written, ignored);
  }

  void Add(vtkImageData* frame) override
  {
    const fs::path final = SeriesName(this->Pattern, this->FramesAdded);
    const fs::path temporary = Partial(final).string() + final.extension().string();
    std::error_code error;
    if (!vtkISRScreenshot::WriteImage(frame, temporary.string()))
    {
      fs::remove(temporary, error);
      throw std::runtime_error(final.string() + ": cannot write the image");
    }
    fs::rename(temporary, final, error);
    if (error)
    {
      fs::remove(temporary, error);
      throw std::runtime_error(final.string() + ": cannot rename the written image");
    }
    this->Written.push_back(final);
    ++this->FramesAdded;
  }

  void Commit() override
  {
    if (this->FramesAdded == 0)
      throw std::runtime_error(this->Pattern + ": no frame was written");
    this->Committed = true;
  }

private:
  std::string Pattern;
  std::vector<fs::path> Written;
  bool Committed = false;
};
}

bool vtkISRFrameOutput::IsMovieName(const std::string& path)
{
  const std::string extension = LowerExtension(path);
  return extension == ".mp4" || extension == ".avi" || extension == ".ogv";
}

std::string vtkISRFrameOutput::SeriesName(const std::string& pattern, int frame)
{
  std::size_t at = 0, length = 0;
  int width = 0;
  if (!FindField(pattern, at, length, width))
    return "";
  std::string number = std::to_string(frame);
  if (static_cast<int>(number.size()) < width)
    number.insert(0, static_cast<std::size_t>(width) - number.size(), '0');
  return Unescaped(pattern.substr(0, at)) + number + Unescaped(pattern.substr(at + length));
}

std::string vtkISRFrameOutput::Check(const Settings& settings)
{
  const std::string& path = settings.Path;
  if (path.empty())
    return "no output file name";
  if (settings.FramesPerSecond < 1 || settings.FramesPerSecond > 240)
    return path + ": the frame rate " + std::to_string(settings.FramesPerSecond) + " is not in [1, 240]";
  const std::string extension = LowerExtension(path);
  if (settings.Type == Kind::Movie)
  {
    if (!IsMovieName(path))
      return path + ": " +
             (extension.empty() ? "no extension" : "unknown movie extension \"" + extension + "\"") +
             " (.mp4, .avi or .ogv)";
    if (settings.Transparent)
      return path + ": a movie has no transparency (--transparent needs a PNG series, --frames OUT_%04d.png)";
    if (settings.Width % 2 || settings.Height % 2)
      return path + ": a movie needs an even width and height (the size is " +
             std::to_string(settings.Width) + "x" + std::to_string(settings.Height) + ")";
    return CheckFolder(path);
  }
  std::size_t at = 0, length = 0;
  int width = 0;
  if (!FindField(path, at, length, width))
    return path + ": a frame pattern needs exactly one frame number field, e.g. OUT_%04d.png (%% for a "
                  "percent sign)";
  if (const std::string error = vtkISRScreenshot::CheckName(path); !error.empty())
    return error;
  if (settings.Transparent && vtkISRScreenshot::FormatOf(path) != vtkISRScreenshot::Format::PNG)
    return path + ": JPEG has no transparency (--transparent needs .png)";
  return CheckFolder(SeriesName(path, 0));
}

std::unique_ptr<vtkISRFrameOutput> vtkISRFrameOutput::Open(const Settings& settings)
{
  if (const std::string error = Check(settings); !error.empty())
    throw std::runtime_error(error);
  if (settings.Type == Kind::Movie)
    return std::make_unique<MovieOutput>(settings);
  return std::make_unique<SeriesOutput>(settings);
}
