/**
 * @class   vtkISRQuantitiesOverTime
 * @brief   The vessel's quantities at every time step of its input, as a table with a row a step
 *          (ParaView's "ISR Quantities Over Time"; the columns of vtkISRQuantitiesTable, which
 *          `isr stats --csv` writes).
 *
 * Input: a composite data set whose top-level blocks are the elements, named
 * (vtkCompositeDataSet::NAME()): the ISR scene reader's output of either kind, or any series of
 * multiblock surfaces. A block's leaves are appended into one surface (other data sets: their
 * outer surface), polygons split into triangles. The blocks named LumenElement (required),
 * StentElement and NeointimaElement (optional) are measured by vtkISRVesselQuantities::Measure;
 * every one-component point array of every block but its normals gets the area-weighted
 * statistics (columns ELEMENT.ARRAY.mean, ...).
 *
 * Time: the filter asks its input for each of the input's TIME_STEPS in turn (one pipeline
 * execution a step, CONTINUE_EXECUTING), so a reader that prefetches ahead in the playing
 * direction reads ahead; without time steps, one row of the data as it is. The table has no time
 * steps of its own. Column `index`: the input's field array `ISRTimeStepIndex` (the scene's step
 * index, the reader's) when present, else the step's position in the series.
 *
 * Axis: Axis when it is not zero, else the input's field array `ISRAxis` (the scene's axis, from
 * the reader), else the lumen's principal axis at the first step with a lumen, kept for every
 * step so that positions along it compare over time. The table's field data holds it (`Axis`) and
 * where it came from (`AxisSource`).
 *
 * Pieces: the quantities need whole surfaces (an element split among pieces is open along the
 * seams, so neither closed nor cut into closed sections): the input is asked for all of the data
 * (piece 0 of 1) and the rows are in piece 0 of the output only; other pieces have the same
 * columns and no rows, so that gathering the pieces (ParaView) gives each step once.
 *
 * A step without a lumen block, or with a lumen of fewer than two points, is a row of NaN (an
 * error names the missing block and lists those present), as in `isr stats`; so is a step that
 * cannot be measured (an error says why). An aborted update outputs no table (a warning says so).
 */
#ifndef vtkISRQuantitiesOverTime_h
#define vtkISRQuantitiesOverTime_h

#include "vtkISRFiltersModule.h"
#include "vtkTableAlgorithm.h"

#include <memory>

class VTKISRFILTERS_EXPORT vtkISRQuantitiesOverTime : public vtkTableAlgorithm
{
public:
  static vtkISRQuantitiesOverTime* New();
  vtkTypeMacro(vtkISRQuantitiesOverTime, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The names of the element blocks measured as lumen, stent and neointima.
  vtkSetStringMacro(LumenElement);
  vtkGetStringMacro(LumenElement);
  vtkSetStringMacro(StentElement);
  vtkGetStringMacro(StentElement);
  vtkSetStringMacro(NeointimaElement);
  vtkGetStringMacro(NeointimaElement);
  ///@}

  /// The vessel's axis; (0, 0, 0), the default: the input's `ISRAxis`, else the lumen's
  /// principal axis.
  vtkSetVector3Macro(Axis, double);
  vtkGetVector3Macro(Axis, double);

  /// Cross-sections along the lumen (vtkISRVesselQuantities::Query's default).
  vtkSetClampMacro(Sections, int, 1, 100000);
  vtkGetMacro(Sections, int);

protected:
  vtkISRQuantitiesOverTime();
  ~vtkISRQuantitiesOverTime() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* LumenElement = nullptr;
  char* StentElement = nullptr;
  char* NeointimaElement = nullptr;
  double Axis[3] = { 0.0, 0.0, 0.0 };
  int Sections;

private:
  vtkISRQuantitiesOverTime(const vtkISRQuantitiesOverTime&) = delete;
  void operator=(const vtkISRQuantitiesOverTime&) = delete;

  /// The input's current step, one more row (rules in the header's description).
  void MeasureStep(vtkDataObject* input);

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
