// vtkISRQuantitiesOverTime (ParaView's "ISR Quantities Over Time"): the table of isr stats from a
// pipeline, over every time step of its input, whatever the input's kind, names and pieces.
#include "isrTestUtilities.h"
#include "isrVesselFixture.h"

#include "vtkISRCache.h"
#include "vtkISRDemoScene.h"
#include "vtkISRErrorCollector.h"
#include "vtkISRQuantitiesOverTime.h"
#include "vtkISRQuantitiesTable.h"
#include "vtkISRScene.h"
#include "vtkISRSceneReader.h"
#include "vtkISRVesselQuantities.h"

#include "vtkAppendFilter.h"
#include "vtkCellArray.h"
#include "vtkCompositeDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
using isrTest::ScratchDirectory;

std::string MakeDemo(const ScratchDirectory& dir, int steps)
{
  vtkISRDemoScene::Options options;
  options.TimeSteps = steps;
  options.Threads = 2;
  return vtkISRDemoScene::Generate(dir / "demo", options);
}

/// isr stats' table of a scene (every attribute, every step).
vtkSmartPointer<vtkTable> StatsTable(const std::string& path)
{
  const vtkISRScene scene = vtkISRScene::Load(path);
  vtkISRCache cache;
  std::vector<std::string> errors;
  const auto result = vtkISRVesselQuantities::Compute(cache, scene, {}, errors);
  EXPECT_TRUE(errors.empty());
  std::vector<int> attributes;
  for (int a = 0; a < static_cast<int>(scene.Attributes.size()); ++a)
    attributes.push_back(a);
  return vtkISRQuantitiesTable::Make(scene, result, attributes);
}

void ExpectSameTable(vtkTable* actual, vtkTable* expected)
{
  ASSERT_EQ(actual->GetNumberOfColumns(), expected->GetNumberOfColumns());
  ASSERT_EQ(actual->GetNumberOfRows(), expected->GetNumberOfRows());
  for (vtkIdType c = 0; c < expected->GetNumberOfColumns(); ++c)
  {
    EXPECT_STREQ(actual->GetColumnName(c), expected->GetColumnName(c));
    for (vtkIdType r = 0; r < expected->GetNumberOfRows(); ++r)
    {
      const double a = actual->GetValue(r, c).ToDouble(), e = expected->GetValue(r, c).ToDouble();
      if (std::isnan(e))
        EXPECT_TRUE(std::isnan(a)) << expected->GetColumnName(c) << " row " << r;
      else
        EXPECT_NEAR(a, e, 1e-9 * std::max(1.0, std::fabs(e))) << expected->GetColumnName(c) << " row " << r;
    }
  }
}

vtkTable* UpdatePiece(vtkISRQuantitiesOverTime* filter, int piece, int pieces)
{
  filter->UpdatePiece(piece, pieces, 0);
  return filter->GetOutput();
}

/// The fixture's narrowed tube and stent as another tool would save them: blocks with their own
/// names, the lumen an unstructured grid of quads, its attribute in doubles, no time, no axis.
vtkSmartPointer<vtkMultiBlockDataSet> ForeignVessel(
  const isrVessel::Shape& shape, const isrVessel::Placement& where)
{
  auto toPolyData = [](const vtkISRMeshBuffer& mesh, bool quads)
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    for (std::size_t v = 0; v < mesh.Positions.size(); v += 3)
      points->InsertNextPoint(mesh.Positions[v], mesh.Positions[v + 1], mesh.Positions[v + 2]);
    vtkNew<vtkCellArray> cells;
    // Tube() adds each quad as the triangles (a, b, c) and (a, c, d).
    const std::size_t step = quads ? 6 : 3;
    for (std::size_t t = 0; t + step <= mesh.Indices.size(); t += step)
    {
      const std::uint32_t* i = &mesh.Indices[t];
      if (quads)
        cells->InsertNextCell({ i[0], i[1], i[2], i[5] });
      else
        cells->InsertNextCell({ i[0], i[1], i[2] });
    }
    auto surface = vtkSmartPointer<vtkPolyData>::New();
    surface->SetPoints(points);
    surface->SetPolys(cells);
    return surface;
  };
  const vtkISRMeshBuffer lumenMesh = isrVessel::Tube(
    shape, where, [&](double z) { return shape.Radius(z); }, 0, shape.Length, shape.Along, true);
  auto lumen = toPolyData(lumenMesh, true);
  vtkNew<vtkDoubleArray> along;
  along->SetName("z");
  for (const float value : isrVessel::AlongValues(lumenMesh, where))
    along->InsertNextValue(value);
  lumen->GetPointData()->AddArray(along);
  vtkNew<vtkAppendFilter> grid;
  grid->AddInputData(lumen);
  grid->Update();
  const double z0 = shape.Centre - shape.HalfWidth, z1 = shape.Centre + shape.HalfWidth;
  vtkISRMeshBuffer stent = isrVessel::Tube(
    shape, where, [&](double) { return shape.R0 - 0.5 * shape.StentThickness; }, z0, z1, shape.Along / 4,
    true);
  stent.Append(isrVessel::Tube(
    shape, where, [&](double) { return shape.R0 + 0.5 * shape.StentThickness; }, z0, z1, shape.Along / 4,
    false));
  auto blocks = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  blocks->SetBlock(0, toPolyData(stent, false));
  blocks->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "Stent struts");
  blocks->SetBlock(1, grid->GetOutput());
  blocks->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), "Lumen wall");
  return blocks;
}
}

TEST(QuantitiesOverTime, OnTheSceneReaderItGivesIsrStatsTableWithARowForEveryTimeStep)
{
  ScratchDirectory scratch;
  const std::string scene = MakeDemo(scratch, 3);
  const auto expected = StatsTable(scene);
  for (const bool multiBlock : { false, true })
  {
    SCOPED_TRACE(multiBlock ? "multiblock output" : "partitioned collection output");
    vtkNew<vtkISRSceneReader> reader;
    reader->SetFileName(scene.c_str());
    reader->SetMultiBlockOutput(multiBlock);
    vtkNew<vtkISRQuantitiesOverTime> quantities;
    quantities->SetInputConnection(reader->GetOutputPort());
    quantities->Update();
    ExpectSameTable(quantities->GetOutput(), expected);
    // The scene's axis (the demo's z) from the reader, said where it came from.
    vtkFieldData* field = quantities->GetOutput()->GetFieldData();
    EXPECT_EQ(vtkStringArray::SafeDownCast(field->GetAbstractArray("AxisSource"))->GetValue(0), "scene");
    EXPECT_DOUBLE_EQ(field->GetArray("Axis")->GetComponent(0, 2), 1.0);
    // The table is not a time series: a consumer does not ask it for time steps.
    EXPECT_FALSE(quantities->GetOutputInformation(0)->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  }
}

TEST(QuantitiesOverTime, EveryPieceAsksForTheWholeSurfacesAndOnlyPieceZeroHasTheRows)
{
  ScratchDirectory scratch;
  const std::string scene = MakeDemo(scratch, 2);
  const auto expected = StatsTable(scene);
  vtkNew<vtkISRSceneReader> reader;
  reader->SetFileName(scene.c_str());
  vtkNew<vtkISRQuantitiesOverTime> quantities;
  quantities->SetInputConnection(reader->GetOutputPort());
  // Piece 0 of 2 measures whole surfaces (a half of the lumen would be open, with other areas).
  ExpectSameTable(UpdatePiece(quantities, 0, 2), expected);
  vtkTable* other = UpdatePiece(quantities, 1, 2);
  EXPECT_EQ(other->GetNumberOfRows(), 0);
  EXPECT_EQ(other->GetNumberOfColumns(), expected->GetNumberOfColumns());
}

TEST(QuantitiesOverTime, AVesselFromAnotherToolWithItsOwnNamesQuadsAndNoAxisGivesTheKnownAnswers)
{
  const isrVessel::Shape shape;
  isrVessel::Placement where;
  const double n = std::sqrt(3.0);
  where.Axis = { { 1 / n, 1 / n, -1 / n } };
  where.Scale = 1e-3; // millimetres saved in metres
  where.Offset = { { 0.4, -0.25, 0.9 } };
  vtkNew<vtkISRQuantitiesOverTime> quantities;
  quantities->SetInputData(ForeignVessel(shape, where));
  quantities->SetLumenElement("Lumen wall");
  quantities->SetStentElement("Stent struts");
  quantities->Update();
  vtkTable* table = quantities->GetOutput();
  ASSERT_EQ(table->GetNumberOfRows(), 1);
  auto value = [table](const char* column)
  {
    vtkAbstractArray* array = table->GetColumnByName(column);
    EXPECT_NE(array, nullptr) << column;
    return array ? array->GetVariantValue(0).ToDouble() : std::nan("");
  };
  const double s = where.Scale;
  const double volume = shape.LumenVolume() * s * s * s;
  EXPECT_NEAR(value("lumen_volume"), volume, 0.01 * volume);
  const double narrowest = shape.PolygonArea(shape.R0 - shape.Depth) * s * s;
  EXPECT_NEAR(value("minimum_area"), narrowest, 0.01 * narrowest);
  const double reference = shape.PolygonArea(shape.R0) * s * s;
  EXPECT_NEAR(value("reference_area"), reference, 0.01 * reference);
  const double stenosis = 100 * (1 - std::pow((shape.R0 - shape.Depth) / shape.R0, 2));
  EXPECT_NEAR(value("area_stenosis_percent"), stenosis, 0.01 * stenosis);
  const double neointima = shape.NeointimaVolume() * s * s * s;
  EXPECT_NEAR(value("neointima_volume"), neointima, 0.01 * neointima);
  // The double attribute's statistics, under the block's name: z runs evenly over the length.
  EXPECT_NEAR(value("Lumen wall.z.mean"), 0.5 * shape.Length, 0.01 * shape.Length);
  vtkFieldData* field = table->GetFieldData();
  EXPECT_EQ(
    vtkStringArray::SafeDownCast(field->GetAbstractArray("AxisSource"))->GetValue(0), "lumen principal axis");
  const double along = std::fabs(field->GetArray("Axis")->GetComponent(0, 0) * where.Axis[0] +
                                 field->GetArray("Axis")->GetComponent(0, 1) * where.Axis[1] +
                                 field->GetArray("Axis")->GetComponent(0, 2) * where.Axis[2]);
  EXPECT_NEAR(along, 1.0, 1e-6);
}

TEST(QuantitiesOverTime, WithoutALumenBlockEveryRowIsNaNAndOneErrorNamesTheBlocksThereAre)
{
  vtkNew<vtkISRQuantitiesOverTime> quantities;
  quantities->SetInputData(ForeignVessel(isrVessel::Shape(), isrVessel::Placement()));
  vtkISRErrorCollector errors;
  errors.Observe(quantities);
  errors.Observe(quantities->GetExecutive());
  quantities->Update();
  ASSERT_EQ(errors.GetMessages().size(), 1u) << errors.Joined();
  EXPECT_NE(
    errors.Joined().find(
      "no block named \"lumen\" in the input: the quantities are measured on the lumen (the input has: "
      "Stent struts, Lumen wall)"),
    std::string::npos)
    << errors.Joined();
  // One row, every quantity NaN and no statistics (as isr stats has no row for them).
  vtkTable* table = quantities->GetOutput();
  ASSERT_EQ(table->GetNumberOfRows(), 1);
  ASSERT_EQ(
    table->GetNumberOfColumns(), 2 + static_cast<vtkIdType>(vtkISRQuantitiesTable::Quantities().size()));
  for (vtkIdType c = 2; c < table->GetNumberOfColumns(); ++c)
    EXPECT_TRUE(std::isnan(table->GetValue(0, c).ToDouble())) << table->GetColumnName(c);
}

TEST(QuantitiesOverTime, AStepThatCannotBeMeasuredIsARowOfNaNWithAnErrorAndTheFilterCanRunAgain)
{
  vtkNew<vtkISRQuantitiesOverTime> quantities;
  quantities->SetInputData(ForeignVessel(isrVessel::Shape(), isrVessel::Placement()));
  quantities->SetLumenElement("Lumen wall");
  quantities->SetAxis(std::numeric_limits<double>::infinity(), 0, 0); // not a direction
  vtkISRErrorCollector errors;
  errors.Observe(quantities);
  errors.Observe(quantities->GetExecutive());
  quantities->Update();
  EXPECT_NE(errors.Joined().find("time step 0: the axis must be a finite direction"), std::string::npos)
    << errors.Joined();
  ASSERT_EQ(quantities->GetOutput()->GetNumberOfRows(), 1);
  EXPECT_TRUE(std::isnan(quantities->GetOutput()->GetValue(0, 2).ToDouble()));
  // A direction again: measured, from the first step (one row, not two).
  quantities->SetAxis(0, 0, 1);
  quantities->Update();
  ASSERT_EQ(quantities->GetOutput()->GetNumberOfRows(), 1);
  EXPECT_FALSE(std::isnan(quantities->GetOutput()->GetValue(0, 2).ToDouble()));
}
