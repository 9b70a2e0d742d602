/**
 * @class   vtkISRRandom
 * @brief   SplitMix64 (Steele, Lea & Flood, "Fast splittable pseudorandom number generators",
 *          2014): tiny, seedable, and the same sequence on every platform.
 *
 * The demo scene and the SSAO kernel must be reproducible from a seed across compilers; the
 * standard library's distributions are implementation-defined, so they are not used.
 */
#ifndef vtkISRRandom_h
#define vtkISRRandom_h

#include <cstdint>

struct vtkISRRandom
{
  std::uint64_t State;

  std::uint64_t Next()
  {
    std::uint64_t z = (this->State += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

  /// Uniform in [low, high), from the top 53 bits.
  double Uniform(double low, double high)
  {
    return low + (high - low) * static_cast<double>(this->Next() >> 11) * (1.0 / 9007199254740992.0);
  }
};

#endif
