#include "vtkISRColorRange.h"

#include "vtkISRColorMaps.h"

#include <cstdio>

namespace
{
std::string Number(double value)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.4g", value);
  return text;
}
}

vtkISRColorRange::Result vtkISRColorRange::Resolve(const Input& input)
{
  Result result;
  if (!input.Known)
    return result;
  double low = input.Data[0];
  const double high = input.Data[1];
  if (input.LogScale && high <= 0)
    result.Note = input.Attribute + ": no value above 0, so a log scale shows all of it in the lowest colour";
  else if (input.LogScale && low <= 0)
  {
    const std::string lowest =
      input.Attribute + " reaches " + Number(low) + ", which a log scale cannot show: ";
    if (input.SmallestPositive > 0 && input.SmallestPositive < high)
    {
      low = input.SmallestPositive;
      result.Note = lowest + "the colours start at its smallest positive value, " + Number(low) +
                    "; lower values take the lowest colour";
    }
    else
    {
      low = vtkISRColorMaps::LogFloor(low, high);
      result.Note = lowest + "no smaller positive value is known, the colours start at " + Number(low) +
                    " (the maximum / 1e6)";
    }
  }
  if (!(low < high))
  {
    result.Constant = low == high;
    result.Range = { { low, low + 1.0 } };
    return result;
  }
  result.Range = { { low, high } };
  return result;
}
