/**
 * @class   vtkISRFrameTimes
 * @brief   Frame-time statistics over a sliding window: current, percentiles, maximum.
 *
 * Smoothness is a distribution, not an average: the thesis judges its caches by the fraction of
 * frames below a frame time (Molenaar 2016, figure 3.4), and a single 300 ms frame while scrubbing
 * is what a user notices. The window keeps the last Capacity frames so the overlay follows what
 * the user does now; percentiles use the nearest-rank definition (p50 of 1..100 is 50).
 */
#ifndef vtkISRFrameTimes_h
#define vtkISRFrameTimes_h

#include "vtkISRViewModule.h"

#include <cstddef>
#include <string>
#include <vector>

class VTKISRVIEW_EXPORT vtkISRFrameTimes
{
public:
  explicit vtkISRFrameTimes(std::size_t capacity = 240);

  void Add(double milliseconds);
  void Clear();

  std::size_t GetCount() const { return this->Samples.size(); }
  /// The most recent frame (0 when there is none).
  double GetLast() const;
  /// Nearest-rank percentile, `p` in [0, 100] (0 when there is no frame).
  double GetPercentile(double p) const;
  double GetMaximum() const;
  /// "12.3 ms  p50 11.0  p99 30.2": the overlay's text.
  std::string Summary() const;
  /// A time with one decimal ("12.3").
  static std::string Format(double milliseconds);

private:
  std::size_t Capacity;
  std::size_t Next = 0;
  double Last = 0.0;
  std::vector<double> Samples;
};

#endif
