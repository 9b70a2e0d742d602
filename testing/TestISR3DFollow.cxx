// Following a running ISR3D simulation: `isr convert` into the folder of a run converted before
// adds only the outputs it lacks, made as the first ones were, and gives what converting every
// output at once gives; the files already there are left as they are.
#include "isrISR3DFixture.h"
#include "isrTestUtilities.h"

#include "vtkISRBinFile.h"
#include "vtkISRScene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sys/stat.h>

using isrTest::RunIsr;
using isrTest::ScratchDirectory;
using isrTest::WriteOutput;
using isrTest::WriteYmmsl;
namespace fs = std::filesystem;

namespace
{
/// Every file under `folder` by its relative path.
std::map<std::string, fs::path> FilesUnder(const fs::path& folder)
{
  std::map<std::string, fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.is_regular_file())
      files[fs::relative(entry.path(), folder).string()] = entry.path();
  return files;
}

/// The files under `a` and `b` whose relative paths or bytes differ (empty: the same scenes).
std::vector<std::string> Differences(const fs::path& a, const fs::path& b)
{
  const auto left = FilesUnder(a), right = FilesUnder(b);
  std::vector<std::string> differ;
  for (const auto& [name, path] : left)
  {
    const auto other = right.find(name);
    if (other == right.end())
      differ.push_back(name + " only in " + a.string());
    else if (isrTest::ReadBytes(path.string()) != isrTest::ReadBytes(other->second.string()))
      differ.push_back(name + " differs");
  }
  for (const auto& [name, path] : right)
    if (!left.count(name))
      differ.push_back(name + " only in " + b.string());
  return differ;
}

/// Inode and modification time of every file under `folder`: a file rewritten changes them.
std::map<std::string, std::pair<ino_t, long long>> Stamps(const fs::path& folder)
{
  std::map<std::string, std::pair<ino_t, long long>> stamps;
  for (const auto& [name, path] : FilesUnder(folder))
  {
    struct stat info
    {
    };
    EXPECT_EQ(stat(path.c_str(), &info), 0) << path;
    stamps[name] = { info.st_ino,
      static_cast<long long>(info.st_mtim.tv_sec) * 1000000000LL + info.st_mtim.tv_nsec };
  }
  return stamps;
}

void CopyOutputs(const fs::path& from, const fs::path& to, const std::vector<std::string>& names)
{
  fs::create_directories(to);
  for (const auto& name : names)
    fs::copy_file(from / name, to / name, fs::copy_options::overwrite_existing);
}

std::vector<std::int64_t> Iterations(const fs::path& scenePath)
{
  std::vector<std::int64_t> iterations;
  for (const auto& step : vtkISRScene::Load(scenePath.string()).TimeSteps)
    iterations.push_back(step.Index);
  return iterations;
}
}

TEST(ISR3DFollow, ConvertingARunAgainAddsItsNewOutputsAndEqualsConvertingThemAllAtOnce)
{
  ScratchDirectory folder;
  const fs::path run = folder / "run", growing = folder / "growing";
  ASSERT_EQ(RunIsr({ "demo", "--isr3d", run, "--timesteps", "4" }).ExitCode, 0);
  CopyOutputs(run, growing, { "input_stage4.ymmsl", "vessel_000000.vtp", "vessel_000240.vtp" });
  const fs::path followed = folder / "followed/scene", whole = folder / "whole/scene";
  auto result = RunIsr({ "convert", growing, "-o", followed });
  ASSERT_EQ(result.ExitCode, 0) << result.Output;
  ASSERT_EQ(Iterations(followed / "scene.isr"), (std::vector<std::int64_t>{ 0, 240 }));
  const auto before = Stamps(followed);

  CopyOutputs(run, growing, { "vessel_000480.vtp", "vessel_000720.vtp" });
  result = RunIsr({ "convert", growing, "-o", followed });
  ASSERT_EQ(result.ExitCode, 0) << result.Output;
  EXPECT_NE(result.Output.find("2 new outputs, iterations 480 to 720, beside 2 converted"), std::string::npos)
    << result.Output;
  ASSERT_EQ(RunIsr({ "convert", run, "-o", whole }).ExitCode, 0);
  EXPECT_EQ(Differences(followed, whole), std::vector<std::string>{})
    << "two conversions give what one of every output gives, byte for byte";
  const auto after = Stamps(followed);
  for (const auto& [name, stamp] : before)
    EXPECT_TRUE(name == "scene.isr" || after.at(name) == stamp)
      << name << " was rewritten: a viewer holding it would see it change";
  EXPECT_EQ(RunIsr({ "verify", followed / "scene.isr" }).ExitCode, 0);
}

TEST(ISR3DFollow, ConvertingAgainWithNoNewOutputWritesNothing)
{
  ScratchDirectory folder;
  const fs::path run = folder / "run", out = folder / "scene";
  ASSERT_EQ(RunIsr({ "demo", "--isr3d", run, "--timesteps", "2" }).ExitCode, 0);
  ASSERT_EQ(RunIsr({ "convert", run, "-o", out }).ExitCode, 0);
  const auto before = Stamps(out);
  const auto again = RunIsr({ "convert", run, "-o", out });
  EXPECT_EQ(again.ExitCode, 0) << again.Output;
  EXPECT_NE(again.Output.find("no new outputs (2 converted, iterations 0 to 240)"), std::string::npos)
    << again.Output;
  EXPECT_EQ(Stamps(out), before) << "a viewer following the scene file must not reload for nothing";
  for (const auto& entry : fs::directory_iterator(out))
    EXPECT_NE(entry.path().filename().string()[0], '.') << "a staging folder was left: " << entry.path();
}

TEST(ISR3DFollow, AnAgentTypeThatAppearsOrVanishesHasEmptyMeshesWhereItIsAbsent)
{
  ScratchDirectory folder;
  const fs::path run = folder / "run", growing = folder / "growing";
  fs::create_directories(run);
  WriteYmmsl(run.string(), 1.0);
  // An endothelium at the first output only, a stent (a type before it) from the second on.
  WriteOutput((run / "v_000000.vtp").string(), { { 0, 0, 0, 0.015, 4, 0.0 }, { 0.1, 0, 0, 0.015, 8, 3.0 } });
  WriteOutput((run / "v_000001.vtp").string(), { { 0, 0, 0, 0.015, 4, 0.0 }, { 0.1, 0, 0, 0.015, 6, 0.0 } });
  CopyOutputs(run, growing, { "input_stage4.ymmsl", "v_000000.vtp" });
  const fs::path followed = folder / "a/scene", whole = folder / "b/scene";
  ASSERT_EQ(RunIsr({ "convert", growing, "-o", followed }).ExitCode, 0);
  CopyOutputs(run, growing, { "v_000001.vtp" });
  const auto result = RunIsr({ "convert", growing, "-o", followed });
  ASSERT_EQ(result.ExitCode, 0) << result.Output;
  ASSERT_EQ(RunIsr({ "convert", run, "-o", whole }).ExitCode, 0);
  EXPECT_EQ(Differences(followed, whole), std::vector<std::string>{});
  const vtkISRScene scene = vtkISRScene::Load((followed / "scene.isr").string());
  const int stent = scene.FindElement("stent"), endothelium = scene.FindElement("endothelium");
  ASSERT_GE(stent, 0);
  ASSERT_GE(endothelium, 0);
  EXPECT_LT(stent, endothelium) << "elements stay in ISR3D's type order";
  for (int v = 0; v < 2; ++v)
  {
    EXPECT_EQ(vtkISRBinFile::Open(scene.MeshPath(v, stent, 0))->GetVertexCount(), 0u);
    EXPECT_GT(vtkISRBinFile::Open(scene.MeshPath(v, stent, 1))->GetVertexCount(), 0u);
    EXPECT_GT(vtkISRBinFile::Open(scene.MeshPath(v, endothelium, 0))->GetVertexCount(), 0u);
    EXPECT_EQ(vtkISRBinFile::Open(scene.MeshPath(v, endothelium, 1))->GetVertexCount(), 0u);
  }
  EXPECT_TRUE(scene.ElementHasAttribute(endothelium, scene.FindAttribute("wssMax")));
  EXPECT_EQ(RunIsr({ "verify", followed / "scene.isr" }).ExitCode, 0);
}

TEST(ISR3DFollow, AnOutputLeftOutIsAddedInItsPlaceOnceItCanBeRead)
{
  ScratchDirectory folder;
  const fs::path run = folder / "run";
  fs::create_directories(run);
  WriteYmmsl(run.string(), 1.0);
  for (const char* name : { "v_000000.vtp", "v_000002.vtp" })
    WriteOutput((run / name).string(), { { 0, 0, 0, 0.015, 4, 1.0 } });
  // The output a running simulation is writing.
  std::ofstream((run / "v_000001.vtp").string()) << "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOf";
  const fs::path followed = folder / "a/scene", whole = folder / "b/scene";
  auto result = RunIsr({ "convert", run, "-o", followed });
  EXPECT_EQ(result.ExitCode, 1);
  EXPECT_NE(result.Output.find("(iteration 1): left out"), std::string::npos) << result.Output;
  EXPECT_EQ(Iterations(followed / "scene.isr"), (std::vector<std::int64_t>{ 0, 2 }));

  WriteOutput((run / "v_000001.vtp").string(), { { 0, 0, 0, 0.015, 4, 7.0 } });
  result = RunIsr({ "convert", run, "-o", followed });
  ASSERT_EQ(result.ExitCode, 0) << result.Output;
  EXPECT_EQ(Iterations(followed / "scene.isr"), (std::vector<std::int64_t>{ 0, 1, 2 }));
  ASSERT_EQ(RunIsr({ "convert", run, "-o", whole }).ExitCode, 0);
  EXPECT_EQ(Differences(followed, whole), std::vector<std::string>{});
  const vtkISRScene scene = vtkISRScene::Load((followed / "scene.isr").string());
  const auto& wss = scene.Attributes[scene.FindAttribute("wssMax")];
  EXPECT_EQ(wss.Range[1], 7.0) << "the added output's values widen the attribute's range";
}

TEST(ISR3DFollow, TheFirstConversionsOptionsAreKeptAndAnotherValueIsRefused)
{
  ScratchDirectory folder;
  const fs::path run = folder / "run", growing = folder / "growing";
  fs::create_directories(run);
  WriteYmmsl(run.string(), 1.0);
  for (const char* name : { "v_000000.vtp", "v_000001.vtp" })
    WriteOutput((run / name).string(), { { 0, 0, 0, 0.015, 4, 1.0 }, { 0.02, 0, 0, 0.015, 4, 2.0 } });
  CopyOutputs(run, growing, { "input_stage4.ymmsl", "v_000000.vtp" });
  const fs::path followed = folder / "a/scene", whole = folder / "b/scene";
  const std::vector<std::string> options{ "--agent-scale", "2", "--proxy-fraction", "0", "--dt", "0.5",
    "--no-lumen" };
  auto command = [&](const fs::path& input, const fs::path& out, std::vector<std::string> extra)
  {
    std::vector<std::string> arguments{ "convert", input.string(), "-o", out.string() };
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    return RunIsr(arguments);
  };
  ASSERT_EQ(command(growing, followed, options).ExitCode, 0);
  CopyOutputs(run, growing, { "v_000001.vtp" });
  const std::vector<std::pair<std::vector<std::string>, std::string>> refused{
    { { "--agent-scale", "1.5" }, "the run was converted with --agent-scale 2," },
    { { "--dt", "1" }, "the run was converted with --dt 0.5," },
    { { "--proxy-fraction", "0.2" }, "the run was converted with --proxy-fraction 0," },
    { { "--nan", "0" }, "the run was converted without --nan" },
    { { "--time", "0,1" }, "option --time: cannot add outputs to a converted run" },
  };
  for (const auto& [extra, message] : refused)
  {
    const auto result = command(growing, followed, extra);
    EXPECT_NE(result.ExitCode, 0) << extra[0];
    EXPECT_NE(result.Output.find(message), std::string::npos) << result.Output;
  }
  EXPECT_EQ(Iterations(followed / "scene.isr"), (std::vector<std::int64_t>{ 0 }))
    << "a refusal writes nothing";
  // Without options, or with the recorded values, outputs are added as the first were made.
  const auto added = command(growing, followed, { "--agent-scale", "2" });
  ASSERT_EQ(added.ExitCode, 0) << added.Output;
  ASSERT_EQ(command(run, whole, options).ExitCode, 0);
  EXPECT_EQ(Differences(followed, whole), std::vector<std::string>{});
  const vtkISRScene scene = vtkISRScene::Load((followed / "scene.isr").string());
  EXPECT_FALSE(scene.HasProxies());
  EXPECT_EQ(scene.TimeSteps[1].Time, 0.5);
  EXPECT_LT(scene.FindElement("lumen"), 0) << "--no-lumen was recorded";
  EXPECT_GE(scene.FindElement("media"), 0);
}

TEST(ISR3DFollow, AFolderOfAnotherSceneOrAnotherRunIsRefusedNamingWhatItHolds)
{
  ScratchDirectory folder;
  const fs::path run = folder / "run", other = folder / "other";
  for (const auto& [path, name] : { std::pair{ run, "v_000000.vtp" }, std::pair{ other, "w_000000.vtp" } })
  {
    fs::create_directories(path);
    WriteYmmsl(path.string(), 1.0);
    WriteOutput((path / name).string(), { { 0, 0, 0, 0.015, 4, 1.0 } });
  }
  ASSERT_EQ(RunIsr({ "convert", run, "-o", folder / "a" }).ExitCode, 0);
  auto result = RunIsr({ "convert", other, "-o", folder / "a" });
  EXPECT_NE(result.ExitCode, 0);
  EXPECT_NE(result.Output.find("holds ISR3D run \"v\", not \"w\""), std::string::npos) << result.Output;

  const fs::path mesh = folder / "mesh.stl";
  std::ofstream(mesh) << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 "
                         "0\nendloop\nendfacet\nendsolid t\n";
  ASSERT_EQ(RunIsr({ "convert", mesh, "-o", folder / "b" }).ExitCode, 0);
  result = RunIsr({ "convert", run, "-o", folder / "b" });
  EXPECT_NE(result.ExitCode, 0);
  EXPECT_NE(result.Output.find("scene.isr: not a converted ISR3D run (no isr3d-run.json beside it)"),
    std::string::npos)
    << result.Output;

  std::ofstream(folder / "a/isr3d-run.json") << "{\"format\": \"isr3d-run\", \"version\": 1}";
  WriteOutput((run / "v_000001.vtp").string(), { { 0, 0, 0, 0.015, 4, 1.0 } });
  result = RunIsr({ "convert", run, "-o", folder / "a" });
  EXPECT_NE(result.ExitCode, 0);
  EXPECT_NE(
    result.Output.find("isr3d-run.json: \"base_name\" is missing or of the wrong type"), std::string::npos)
    << result.Output;
}
