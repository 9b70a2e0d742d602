/**
 * @class   vtkISRColorRange
 * @brief   The colour range an attribute is shown with, from the data's range, and what the
 *          legend must say about it.
 *
 * The rule (Resolve):
 * - No known range: [0, 1].
 * - One value (low == high): the range is [value, value + 1], so the value takes the lowest
 *   colour, and the result is Constant: the legend shows that one value, not 0 to 1.
 * - A log scale over data reaching 0 or below: the range starts at the data's smallest positive
 *   value (lower values take the lowest colour), and a Note says so with both numbers. Without
 *   a known positive value the scale's own floor (high * 1e-6) stays, and the Note says that.
 * - A log scale over data with no positive value: unchanged, the Note says all of it takes the
 *   lowest colour.
 * Pure and deterministic; the view supplies the inputs (series, step or manual range).
 */
#ifndef vtkISRColorRange_h
#define vtkISRColorRange_h

#include "vtkISRViewModule.h"

#include <array>
#include <string>

class VTKISRVIEW_EXPORT vtkISRColorRange
{
public:
  struct Input
  {
    bool Known = false;
    std::array<double, 2> Data{ { 0.0, 1.0 } }; ///< the range of the values (or the manual one)
    bool LogScale = false;
    double SmallestPositive = 0.0; ///< of the values; 0: none or not known
    std::string Attribute;         ///< names it in the note
  };

  struct Result
  {
    std::array<double, 2> Range{ { 0.0, 1.0 } };
    bool Constant = false;
    std::string Note; ///< empty unless the range is not what the data's range suggests
  };

  static Result Resolve(const Input& input);
};

#endif
