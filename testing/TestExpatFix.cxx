// isrExpatFix (tools/isrExpatReparseFix.cxx): VTK 9.2's XML readers fail on raw appended data
// when Expat defers reparsing (the CVE-2023-52425 fix). These tests read a large raw-appended
// file in processes with and without the fix, so that the day Debian's Expat or VTK no longer
// needs it, a test says so.
#include "isrTestUtilities.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkXMLPolyDataWriter.h"

#include <gtest/gtest.h>

#include <dlfcn.h>

using isrTest::RunProgram;
using isrTest::ScratchDirectory;

namespace
{
/// A sphere of about 10^5 points written as raw (not base64) appended data: far above the few KB
/// at which deferral breaks VTK's reader.
std::string WriteLargeRawAppendedFile(const std::string& folder, vtkIdType* points)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(400);
  sphere->SetPhiResolution(250);
  sphere->Update();
  *points = sphere->GetOutput()->GetNumberOfPoints();
  const std::string path = folder + "/large-raw-appended.vtp";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(sphere->GetOutputPort());
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetFileName(path.c_str());
  EXPECT_EQ(writer->Write(), 1);
  return path;
}

/// Whether the Expat this process loads has reparse deferral (the function that turns it off
/// exists from the fix on).
bool ExpatDefersReparsing()
{
  void* expat = dlopen("libexpat.so.1", RTLD_NOW | RTLD_NOLOAD);
  if (!expat)
    expat = dlopen("libexpat.so.1", RTLD_NOW);
  const bool defers = expat && dlsym(expat, "XML_SetReparseDeferralEnabled");
  if (expat)
    dlclose(expat);
  return defers;
}
}

TEST(ExpatFix, WithTheFixALargeRawAppendedFileReads)
{
  ScratchDirectory folder;
  vtkIdType points = 0;
  const std::string path = WriteLargeRawAppendedFile(folder.Path, &points);
  const auto result = RunProgram(ISR_READ_VTK_XML_WITH_EXPAT_FIX, { path });
  ASSERT_EQ(result.ExitCode, 0) << result.Output;
  EXPECT_EQ(std::stoll(result.Output), points);
}

TEST(ExpatFix, WithoutTheFixTheFileReadsExactlyWhenExpatDoesNotDeferReparsing)
{
  ScratchDirectory folder;
  vtkIdType points = 0;
  const std::string path = WriteLargeRawAppendedFile(folder.Path, &points);
  const auto result = RunProgram(ISR_READ_VTK_XML, { path });
  // Failing here means the claim in isrExpatReparseFix.cxx no longer holds: with deferral the
  // file reads anyway (VTK fixed its reader: the fix can go), or without deferral it does not.
  EXPECT_EQ(result.ExitCode == 0, !ExpatDefersReparsing()) << result.Output;
  if (result.ExitCode == 0)
  {
    EXPECT_EQ(std::stoll(result.Output), points);
  }
}

TEST(ExpatFix, IsrConvertReadsALargeRawAppendedFile)
{
  ScratchDirectory folder;
  vtkIdType points = 0;
  const std::string path = WriteLargeRawAppendedFile(folder.Path, &points);
  const auto result = isrTest::RunIsr({ "convert", path, "-o", folder.Path + "/scene" });
  EXPECT_EQ(result.ExitCode, 0) << result.Output;
}
