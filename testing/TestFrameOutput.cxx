// Movie and image-series outputs of the animation export: names refused before rendering, frames
// read back by decoding, and nothing left under a final name by an output that was not committed.
#include "isrTestUtilities.h"

#include "vtkISRFrameOutput.h"
#include "vtkISRMP4Writer.h"
#include "vtkISRMovieInfo.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <functional>

namespace
{
namespace fs = std::filesystem;
using Output = vtkISRFrameOutput;

/// A frame of one colour with a square at a place that moves with `k`.
vtkSmartPointer<vtkImageData> Frame(int width, int height, int k, int components = 3)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, components);
  auto* pixels = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
    {
      const bool square = x >= 4 * k && x < 4 * k + 16 && y >= 8 && y < 24;
      unsigned char* p = pixels + (static_cast<std::size_t>(y) * width + x) * components;
      p[0] = square ? 250 : 20;
      p[1] = static_cast<unsigned char>(10 * k);
      p[2] = square ? 30 : 200;
      if (components == 4)
        p[3] = 255;
    }
  return image;
}

Output::Settings Movie(const std::string& path, int width = 96, int height = 64)
{
  Output::Settings settings;
  settings.Path = path;
  settings.Width = width;
  settings.Height = height;
  settings.FramesPerSecond = 12;
  return settings;
}

Output::Settings Series(const std::string& pattern)
{
  Output::Settings settings = Movie(pattern);
  settings.Type = Output::Kind::Series;
  return settings;
}

/// Files in `folder` (hidden temporaries included).
std::size_t FilesIn(const std::string& folder)
{
  std::size_t count = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder))
    ++count;
  return count;
}
}

TEST(FrameOutput, EveryMovieFormatDecodesToTheFramesWrittenAtTheirSizeAndRate)
{
  isrTest::ScratchDirectory scratch;
  const std::vector<std::pair<std::string, std::string>> formats = { { "m.mp4", "h264" },
    { "m.avi", "mjpeg" }, { "m.ogv", "theora" } };
  for (const auto& [name, codec] : formats)
  {
    const std::string path = scratch.Path + "/" + name;
    auto output = Output::Open(Movie(path));
    for (int k = 0; k < 17; ++k)
      output->Add(Frame(96, 64, k));
    EXPECT_FALSE(fs::exists(path)) << "a movie appears under its name only when finished";
    output->Commit();
    output.reset();
    const vtkISRMovieInfo info = vtkISRMovieInfo::Read(path);
    EXPECT_EQ(info.Error, "") << name;
    EXPECT_EQ(info.Codec, codec) << name;
    EXPECT_EQ(info.Frames, 17) << name;
    EXPECT_EQ(info.Width, 96) << name;
    EXPECT_EQ(info.Height, 64) << name;
    EXPECT_NEAR(info.FramesPerSecond, 12.0, 0.01) << name;
  }
  EXPECT_EQ(FilesIn(scratch.Path), formats.size()) << "no temporary is left beside the movies";
}

TEST(FrameOutput, AMovieWithOneFrameHasThatFrame)
{
  isrTest::ScratchDirectory scratch;
  const std::string path = scratch.Path + "/one.mp4";
  auto output = Output::Open(Movie(path));
  output->Add(Frame(96, 64, 0));
  output->Commit();
  EXPECT_EQ(vtkISRMovieInfo::Read(path).Frames, 1);
}

TEST(FrameOutput, AnOutputThatIsNotCommittedLeavesNothingBehind)
{
  isrTest::ScratchDirectory scratch;
  for (const char* name : { "cancelled.mp4", "cancelled.avi", "cancelled.ogv", "cancelled_%02d.png" })
  {
    const std::string path = scratch.Path + "/" + name;
    const bool movie = fs::path(path).extension() != ".png";
    auto output = Output::Open(movie ? Movie(path) : Series(path));
    for (int k = 0; k < 3; ++k)
      output->Add(Frame(96, 64, k));
    EXPECT_EQ(FilesIn(scratch.Path), movie ? 1u : 3u) << name;
    output.reset();
    EXPECT_EQ(FilesIn(scratch.Path), 0u) << name;
  }
}

TEST(FrameOutput, ASeriesNumbersItsImagesFromZeroWithThePatternsWidth)
{
  isrTest::ScratchDirectory scratch;
  const std::string pattern = scratch.Path + "/frame_%04d.png";
  auto output = Output::Open(Series(pattern));
  for (int k = 0; k < 3; ++k)
    output->Add(Frame(96, 64, k, 4));
  output->Commit();
  output.reset();
  for (int k = 0; k < 3; ++k)
  {
    const std::string name = scratch.Path + "/frame_000" + std::to_string(k) + ".png";
    ASSERT_TRUE(fs::exists(name)) << name;
    vtkNew<vtkPNGReader> png;
    png->SetFileName(name.c_str());
    png->Update();
    EXPECT_EQ(png->GetOutput()->GetDimensions()[0], 96);
    EXPECT_EQ(png->GetOutput()->GetNumberOfScalarComponents(), 4) << "RGBA frames keep their alpha";
  }
  EXPECT_EQ(FilesIn(scratch.Path), 3u);
  EXPECT_EQ(Output::SeriesName("a_%d_100%%.png", 12), "a_12_100%.png");
  EXPECT_EQ(Output::SeriesName("%06d.jpg", 7), "000007.jpg");
}

TEST(FrameOutput, NamesAndSettingsItCannotWriteAreRefusedBeforeAnyFrame)
{
  isrTest::ScratchDirectory scratch;
  const std::string d = scratch.Path;
  auto transparent = [](Output::Settings s)
  {
    s.Transparent = true;
    return s;
  };
  auto rate = [](Output::Settings s, int fps)
  {
    s.FramesPerSecond = fps;
    return s;
  };
  const std::vector<std::pair<Output::Settings, std::string>> cases = {
    { Movie(d + "/m.mkv"), d + "/m.mkv: unknown movie extension \".mkv\" (.mp4, .avi or .ogv)" },
    { Movie(d + "/m"), d + "/m: no extension" },
    { Movie(d + "/no/such/folder/m.mp4"), "the folder \"" + d + "/no/such/folder\" does not exist" },
    { Movie(d + "/m.mp4", 97, 64), d + "/m.mp4: a movie needs an even width and height (the size is 97x64)" },
    { transparent(Movie(d + "/m.mp4")), "a movie has no transparency" },
    { rate(Movie(d + "/m.mp4"), 0), "the frame rate 0 is not in [1, 240]" },
    { Series(d + "/f.png"), "needs exactly one frame number field" },
    { Series(d + "/f_%d_%d.png"), "needs exactly one frame number field" },
    { Series(d + "/f_%s.png"), "needs exactly one frame number field" },
    { Series(d + "/f_%04d.bmp"), "unknown image extension \".bmp\"" },
    { transparent(Series(d + "/f_%04d.jpg")), "JPEG has no transparency" },
    { Series(d + "/none/f_%04d.png"), "the folder \"" + d + "/none\" does not exist" },
    { Movie(""), "no output file name" },
  };
  for (const auto& [settings, expected] : cases)
  {
    const std::string error = Output::Check(settings);
    EXPECT_NE(error.find(expected), std::string::npos) << settings.Path << ": " << error;
    EXPECT_THROW(Output::Open(settings), std::runtime_error) << settings.Path;
  }
  EXPECT_EQ(FilesIn(d), 0u);
  EXPECT_EQ(Output::Check(transparent(Series(d + "/f_%04d.png"))), "");
}

TEST(FrameOutput, AFrameOfAnotherSizeFailsNamingTheMovieAndLeavesNoFile)
{
  isrTest::ScratchDirectory scratch;
  const std::string path = scratch.Path + "/sizes.mp4";
  {
    auto output = Output::Open(Movie(path));
    output->Add(Frame(96, 64, 0));
    try
    {
      output->Add(Frame(64, 64, 1));
      FAIL() << "no error";
    }
    catch (const std::runtime_error& error)
    {
      EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
    }
  }
  EXPECT_EQ(FilesIn(scratch.Path), 0u);
}

TEST(MP4Writer, RefusesAnOddSizeAndAMissingInputWithAnError)
{
  isrTest::ScratchDirectory scratch;
  vtkNew<vtkISRMP4Writer> writer;
  writer->SetFileName((scratch.Path + "/odd.mp4").c_str());
  EXPECT_NE(isrTest::VtkError(writer, [&] { writer->Start(); }).find("no input image"), std::string::npos);
  EXPECT_NE(writer->GetError(), 0);
  writer->End();
  writer->SetInputData(Frame(95, 64, 0));
  EXPECT_NE(isrTest::VtkError(writer, [&] { writer->Start(); }).find("width and height must be even"),
    std::string::npos);
  EXPECT_NE(writer->GetError(), 0);
  writer->End();
  EXPECT_FALSE(fs::exists(scratch.Path + "/odd.mp4"));
}

TEST(MovieInfo, AFileThatIsNotAMovieIsAnErrorNamingIt)
{
  isrTest::ScratchDirectory scratch;
  const std::string path = scratch.Path + "/not-a-movie.mp4";
  std::FILE* file = std::fopen(path.c_str(), "w");
  std::fputs("hello", file);
  std::fclose(file);
  const vtkISRMovieInfo info = vtkISRMovieInfo::Read(path);
  EXPECT_NE(info.Error.find(path), std::string::npos) << info.Error;
  EXPECT_EQ(info.Frames, 0);
}
