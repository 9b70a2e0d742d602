/**
 * @brief   The time label's text from its template (`--time-format`), e.g. "t = 75.8 days".
 *
 * Placeholders: {time} (the step's physical time, 4 significant digits), {time:.Nf} (N decimals)
 * and {time:.Ng} (N significant digits), N in 0..12; {unit} (the scene's time unit, "" when it has
 * none); {index} (the step's own index, as in its file names); {step} (its position from 0);
 * {count} (the number of steps). Any other text is kept as it is; a brace that opens no known
 * placeholder is an error, so a typo shows at once instead of in every frame of a movie.
 */
#ifndef vtkISRTimeLabel_h
#define vtkISRTimeLabel_h

#include "vtkISRViewModule.h"

#include <string>

namespace vtkISRTimeLabel
{
struct Values
{
  double Time = 0.0;
  std::string Unit;
  long long Index = 0;
  int Step = 0;
  int Count = 0;
};

/// "" when `format` is a valid template, else what is wrong (naming --time-format).
VTKISRVIEW_EXPORT std::string Check(const std::string& format);
/// The label for `values`; a template Check() refuses gives "".
VTKISRVIEW_EXPORT std::string Format(const std::string& format, const Values& values);
}

#endif
