/**
 * @class   isrDifferenceScene
 * @brief   `isr compare --scene OUT`: run A at the common times with what changed from A to B as
 *          an attribute of the compared element, for isr-viewer and ParaView to draw with a
 *          diverging colormap.
 *
 * The scene: A's elements, attributes, units and axis, one variant (A's), a time step a common
 * time (its index its position, its time the common time); each step's meshes and A's attribute
 * files are those of A's nearest step, hard-linked (copied across file systems). The compared
 * element gets one more attribute: `distance_from_b` (B's surface's signed distance, in the length
 * unit) or `NAME_difference` (B's NAME minus A's, in NAME's unit), and the series range [-m, m], m the
 * largest magnitude over every step, so that the default diverging colormap (cool-to-warm) is white where
 * nothing changed. Written into a staging folder (vtkISRStagingFolder) in OUT, which must be new or empty,
 * and committed scene file last; a comparison with a step that could not be compared is not committed
 * (nothing is left in OUT).
 */
#ifndef isrDifferenceScene_h
#define isrDifferenceScene_h

#include "vtkISRScene.h"
#include "vtkISRStepPairing.h"

#include <memory>
#include <string>
#include <vector>

class vtkISRStagingFolder;

class isrDifferenceScene
{
public:
  /// `attribute` -1: the geometry's difference.
  isrDifferenceScene(const vtkISRScene& a, int variant, int element, int attribute);
  ~isrDifferenceScene();

  /// Starts the scene in `folder` for these common times; throws when the folder holds files or A
  /// has an attribute of the difference's name.
  void Begin(const std::string& folder, const std::vector<vtkISRStepPairing::StepPair>& pairs);
  /// The common time `k`: A's step `stepA`'s files, and the differences on the compared element
  /// (one a vertex of A's mesh, finite: BIN attributes are).
  void AddStep(int k, int stepA, const std::vector<float>& differences);
  /// Writes the scene file and moves everything into the folder.
  void Commit();

  /// The name of the difference attribute for A's `attribute` (-1: the geometry).
  static std::string AttributeName(const vtkISRScene& a, int attribute);

private:
  void WriteStep(int k, int stepA, const std::vector<float>& differences);
  void Link(const std::string& from, const std::string& relative);

  const vtkISRScene& A;
  int Variant, Element, Attribute;
  vtkISRScene Out;
  std::unique_ptr<vtkISRStagingFolder> Staging;
  double Largest = 0.0;
};

#endif
