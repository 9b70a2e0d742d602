// Colormaps and scales on the CPU: known values, the log rule for values <= 0, JSON extension,
// bad JSON, ParaView presets.
#include "isrTestUtilities.h"

#include "vtkISRColorMaps.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace vtkISRColorMaps;
using isrTest::ScratchDirectory;

TEST(ColorMaps, BuiltInsAndTheThesisCoolToWarm)
{
  const Registry registry;
  for (const char* name : { "rainbow", "cool-to-warm", "viridis", "inferno", "grayscale", "purple-green" })
    ASSERT_NE(registry.FindColorMap(name), nullptr) << name;
  const ColorMap& map = *registry.FindColorMap("cool-to-warm");
  // The thesis's listing 5.2: mix(start, mid, 2v) below 0.5, mix(mid, end, 2(v - 0.5)) above.
  for (const double v : { 0.0, 0.1, 0.25, 0.5, 0.6, 0.9, 1.0 })
  {
    const double start[3] = { 59, 76, 192 }, mid[3] = { 220, 221, 221 }, end[3] = { 180, 4, 38 };
    const auto c = Evaluate(map, v);
    for (int k = 0; k < 3; ++k)
    {
      const double expected =
        v < 0.5 ? start[k] + (mid[k] - start[k]) * 2 * v : mid[k] + (end[k] - mid[k]) * 2 * (v - 0.5);
      EXPECT_NEAR(c[k] * 255, expected, 1e-9) << v;
    }
  }
  EXPECT_EQ(Evaluate(*registry.FindColorMap("grayscale"), 0.25)[1], 0.25);
  EXPECT_EQ(Evaluate(*registry.FindColorMap("rainbow"), 0.5), (std::array<double, 3>{ { 0, 1, 0 } }));
  // viridis's first and last entries, and clamping outside [0, 1].
  EXPECT_NEAR(Evaluate(*registry.FindColorMap("viridis"), -3)[0], 0.267004, 1e-12);
  EXPECT_NEAR(Evaluate(*registry.FindColorMap("viridis"), 7)[1], 0.906157, 1e-12);
  EXPECT_TRUE(registry.FindColorMap("purple-green")->Diverging);
}

TEST(ColorMaps, Scales)
{
  const Registry registry;
  const Scale& linear = *registry.FindScale("linear");
  const Scale& log = *registry.FindScale("log");
  const Scale& sqrt = *registry.FindScale("sqrt");
  const Scale& symlog = *registry.FindScale("symlog");
  EXPECT_DOUBLE_EQ(ToPosition(linear, 2.5, 0, 10), 0.25);
  EXPECT_DOUBLE_EQ(ToPosition(linear, -5, 0, 10), 0.0);
  EXPECT_DOUBLE_EQ(ToPosition(log, 10, 1, 1000), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(ToPosition(log, 100, 1, 1000), 2.0 / 3.0);
  // Values <= 0, and ranges reaching <= 0: clamped to the positive floor, never NaN.
  EXPECT_DOUBLE_EQ(ToPosition(log, 0, 1, 1000), 0.0);
  EXPECT_DOUBLE_EQ(ToPosition(log, -7, 1, 1000), 0.0);
  EXPECT_NEAR(ToPosition(log, 1, 0, 1000), 0.5, 1e-12); // floor 1e-3: [1e-3, 1e3] is six decades
  EXPECT_DOUBLE_EQ(ToPosition(log, 5, -10, -1), 0.0);   // no positive part at all
  EXPECT_TRUE(std::isfinite(ToPosition(log, 0, 0, 0)));
  EXPECT_DOUBLE_EQ(ToPosition(sqrt, 25, 0, 100), 0.5);
  EXPECT_DOUBLE_EQ(ToPosition(sqrt, -25, -100, 100), 0.25);
  EXPECT_DOUBLE_EQ(ToPosition(symlog, 0, -10, 10), 0.5);
  EXPECT_GT(ToPosition(symlog, 0.5, -10, 10), 0.5 + 0.5 * 0.05); // expanded near zero
  EXPECT_NEAR(ToPosition(symlog, -3, -10, 10), 1.0 - ToPosition(symlog, 3, -10, 10), 1e-12);
  EXPECT_DOUBLE_EQ(ToPosition(linear, std::nan(""), 0, 1), 0.0);
  // Decades, and where the range starts when that is well below the first.
  EXPECT_EQ(Ticks(log, 0.02, 300), (std::vector<double>{ 0.02, 0.1, 1, 10, 100 }));
  EXPECT_EQ(Ticks(log, 0.1, 300), (std::vector<double>{ 0.1, 1, 10, 100 }));
  EXPECT_EQ(Ticks(log, 0.475, 6.08), (std::vector<double>{ 0.5, 1, 2, 5 })); // one decade: 1-2-5
  EXPECT_NE(GLSLPosition(symlog).find("isrScalePosition"), std::string::npos);
}

TEST(ColorMaps, UserColorMapsAndScalesFromJson)
{
  ScratchDirectory dir;
  std::ofstream(dir / "mine.json") << R"({
    "colormaps": [{"name": "black-red", "points": [[0, 0, 0, 0], [1, 1, 0, 0]]}],
    "scales": [{"name": "square", "type": "power", "exponent": 2}, {"name": "tight", "type": "symlog", "threshold": 0.001}]
  })";
  std::ofstream(dir / "broken.json") << R"({"colormaps": [{"name": "x", "points": [[0, 0, 0, 0]]}]})";
  std::ofstream(dir / "notjson.json") << "{ this is not json";
  std::ofstream(dir / "clash.json")
    << R"({"colormaps": [{"name": "viridis", "points": [[0,0,0,0],[1,1,1,1]]}]})";
  Registry registry;
  std::vector<std::string> errors;
  registry.LoadDirectory(dir.Path, errors);
  ASSERT_NE(registry.FindColorMap("black-red"), nullptr);
  EXPECT_EQ(Evaluate(*registry.FindColorMap("black-red"), 0.5)[0], 0.5);
  ASSERT_NE(registry.FindScale("square"), nullptr);
  EXPECT_DOUBLE_EQ(ToPosition(*registry.FindScale("square"), 5, 0, 10), 0.25);
  EXPECT_NE(registry.FindScale("tight"), nullptr);
  ASSERT_EQ(errors.size(), 3u);
  bool broken = false, notJson = false, clash = false;
  for (const auto& e : errors)
  {
    broken = broken ||
             (e.find(dir / "broken.json") != std::string::npos && e.find("2 to 1024") != std::string::npos);
    notJson = notJson || (e.find(dir / "notjson.json") != std::string::npos &&
                           e.find("invalid JSON") != std::string::npos);
    clash = clash || (e.find(dir / "clash.json") != std::string::npos &&
                       e.find("already defined") != std::string::npos);
  }
  EXPECT_TRUE(broken && notJson && clash);
  // The built-ins are untouched by the failures.
  EXPECT_NEAR(Evaluate(*registry.FindColorMap("viridis"), 0)[0], 0.267004, 1e-12);
  EXPECT_EQ(registry.GetColorMaps().size(), 7u);

  const std::vector<std::pair<std::string, std::string>> bad = {
    { R"({"scales": [{"name": "p", "type": "power"}]})", "needs \"exponent\"" },
    { R"({"scales": [{"name": "p", "type": "cubic"}]})", "unknown type" },
    { R"({"colormaps": [{"name": "d", "points": [[0, 0, 0, 0], [0.5, 2, 0, 0], [1, 1, 1, 1]]}]})", "[0, 1]" },
    { R"({"colormaps": [{"name": "d", "points": [[0.2, 0, 0, 0], [1, 1, 1, 1]]}]})",
      "first point must be at 0" },
    { R"({"colormaps": [{"name": "d", "points": [[0, 0, 0, 0], [0, 1, 1, 1], [1, 1, 1, 1]]}]})", "increase" },
    { std::string(200, '['), "nesting" },
  };
  for (const auto& [text, message] : bad)
  {
    std::ofstream(dir / "bad.json", std::ios::trunc) << text;
    try
    {
      Registry fresh;
      fresh.LoadFile(dir / "bad.json");
      ADD_FAILURE() << "accepted " << text;
    }
    catch (const std::exception& e)
    {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(dir / "bad.json"), std::string::npos) << e.what();
    }
  }
}

TEST(ColorMaps, ParaViewPresetsMatchTheMaps)
{
  const Registry registry;
  const vtkISRJson presets = registry.ToParaViewPresets();
  ASSERT_EQ(presets.Size(), registry.GetColorMaps().size());
  const vtkISRJson& warm = presets[1];
  EXPECT_EQ(warm.Find("Name")->AsString(), "ISR cool-to-warm");
  EXPECT_EQ(warm.Find("ColorSpace")->AsString(), "RGB");
  const vtkISRJson& points = *warm.Find("RGBPoints");
  ASSERT_EQ(points.Size(), 12u);
  EXPECT_EQ(points[4].AsNumber(), 0.5);
  EXPECT_NEAR(points[5].AsNumber() * 255, 220, 1e-9);
  // The JSON round-trips (what ParaView's preset importer reads).
  vtkISRJson back;
  std::string error;
  ASSERT_TRUE(vtkISRJson::Parse(presets.Dump(), back, error)) << error;
}

TEST(ColorMaps, TicksAreRoundNumbersPrintedWithTheDigitsThatTellThemApart)
{
  const Registry registry;
  const Scale& linear = *registry.FindScale("linear");
  // A diverging range a little off centre: the middle tick is exactly 0, not -0.000254.
  const auto diverging = Ticks(linear, -0.5003, 0.4998);
  EXPECT_EQ(diverging, (std::vector<double>{ -0.4, -0.2, 0.0, 0.2, 0.4 }));
  EXPECT_EQ(TickFormat(diverging), "%.1g");
  EXPECT_EQ(Ticks(linear, 0.4753, 6.075), (std::vector<double>{ 1, 2, 3, 4, 5, 6 }));
  EXPECT_EQ(TickFormat({ 1000, 2000, 5000 }), "%.4g"); // 5000, not 5e+03
  EXPECT_EQ(TickFormat({ 1.23, 1.24, 1.25 }), "%.3g");
  EXPECT_EQ(TickFormat({ 0.0001793, 0.001, 0.01, 0.1 }), "%.4g");
  for (const double scale : { 1e-4, 1.0, 1e4 }) // the same ticks at any unit
  {
    const auto scaled = Ticks(linear, -0.5003 * scale, 0.4998 * scale);
    ASSERT_EQ(scaled.size(), diverging.size()) << scale;
    for (std::size_t i = 0; i < scaled.size(); ++i)
      EXPECT_NEAR(scaled[i], diverging[i] * scale, 1e-9 * scale) << scale;
  }
  // One value: that value alone; nothing for nonsense.
  EXPECT_EQ(Ticks(linear, 0.0, 0.0), (std::vector<double>{ 0.0 }));
  EXPECT_TRUE(Ticks(linear, 1.0, 0.0).empty());
  EXPECT_TRUE(Ticks(linear, std::nan(""), 1.0).empty());
}
