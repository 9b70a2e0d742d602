/**
 * @brief   Image differences for the invariance tests, tolerant of one-pixel shifts.
 *
 * The same model moved far from the origin is stored with 32-bit positions, exact to a few
 * ten-thousandths of its diagonal: its edges may land a pixel over. Each pixel of either image is
 * compared with the nearest colour in the 3x3 neighbourhood of the same pixel in the other (as
 * vtkImageDifference searches its neighbours), so an edge a pixel over costs nothing while a
 * shadow, an occlusion or a wall that is wrong over an area still counts in full.
 */
#ifndef isrImageDifference_h
#define isrImageDifference_h

#include <algorithm>
#include <cstdlib>
#include <vector>

namespace isrImageDifference
{
struct Result
{
  double Mean = 1e9;            ///< mean of the per-pixel differences, per channel, 0..255
  double FractionAbove24 = 1.0; ///< pixels whose largest channel difference exceeds 24
};

/// `a` and `b`: RGB rows of `width` x `height` pixels.
inline Result Compare(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b, int width, int height)
{
  Result result;
  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  if (a.size() != 3 * pixels || b.size() != 3 * pixels || pixels == 0)
    return result;
  // The per-pixel difference: the largest channel difference to the best neighbour in `to`, and
  // that neighbour's summed channel difference.
  auto nearest = [&](const std::vector<unsigned char>& from, const std::vector<unsigned char>& to, int x, int y,
                   int& sum)
  {
    int best = 256;
    sum = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
      {
        const int u = x + dx, v = y + dy;
        if (u < 0 || v < 0 || u >= width || v >= height)
          continue;
        const std::size_t i = 3 * (static_cast<std::size_t>(y) * width + x);
        const std::size_t j = 3 * (static_cast<std::size_t>(v) * width + u);
        int largest = 0, total = 0;
        for (int c = 0; c < 3; ++c)
        {
          const int d = std::abs(int(from[i + c]) - int(to[j + c]));
          largest = std::max(largest, d);
          total += d;
        }
        if (largest < best)
        {
          best = largest;
          sum = total;
        }
      }
    return best;
  };
  double total = 0;
  std::size_t above = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
    {
      int sumAB = 0, sumBA = 0;
      const int ab = nearest(a, b, x, y, sumAB), ba = nearest(b, a, x, y, sumBA);
      total += std::max(sumAB, sumBA);
      above += std::max(ab, ba) > 24 ? 1 : 0;
    }
  result.Mean = total / (3.0 * pixels);
  result.FractionAbove24 = static_cast<double>(above) / pixels;
  return result;
}
}

#endif
