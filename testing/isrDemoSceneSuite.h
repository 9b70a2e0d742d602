/**
 * @brief   A GoogleTest fixture whose suite shares one demo scene: generated once, before the
 *          suite's first test, into a scratch folder removed after its last.
 *
 * `Steps` time steps, no proxies (each step's meshes are read in full, as the tests compare
 * pictures of them). Scene is the scene file's path, Scratch the folder it is in. The suites run
 * the built programs on it; ExpectRefused checks a run that must fail.
 */
#ifndef isrDemoSceneSuite_h
#define isrDemoSceneSuite_h

#include "isrTestUtilities.h"

#include "vtkISRDemoScene.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace isrTest
{
template<int Steps>
class DemoSceneSuite : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    Scratch = new ScratchDirectory;
    vtkISRDemoScene::Options options;
    options.TimeSteps = Steps;
    options.Proxies = false;
    Scene = vtkISRDemoScene::Generate(Scratch->Path + "/demo", options);
  }
  static void TearDownTestSuite()
  {
    delete Scratch;
    Scratch = nullptr;
  }

  /// A run of `arguments` that must be refused: a non-zero exit that is not a crash, and
  /// `expected` in its output. Returns the arguments joined, to name the case in more checks.
  static std::string ExpectRefused(
    const CommandResult& run, const std::vector<std::string>& arguments, const std::string& expected)
  {
    std::string joined;
    for (const auto& argument : arguments)
      joined += argument + " ";
    EXPECT_NE(run.ExitCode, 0) << joined;
    EXPECT_LT(run.ExitCode, 128) << joined << ": crashed\n" << run.Output;
    EXPECT_NE(run.Output.find(expected), std::string::npos) << joined << "\n" << run.Output;
    return joined;
  }

  static inline ScratchDirectory* Scratch = nullptr;
  static inline std::string Scene;
};
}

#endif
