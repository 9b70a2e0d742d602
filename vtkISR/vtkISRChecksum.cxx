#include "vtkISRChecksum.h"

#include <array>
#include <cstring>

namespace
{
using Tables = std::array<std::array<std::uint32_t, 256>, 8>;

Tables BuildTables()
{
  constexpr std::uint32_t reflectedPolynomial = 0x82F63B78u;
  Tables tables{};
  for (std::uint32_t i = 0; i < 256; ++i)
  {
    std::uint32_t crc = i;
    for (int bit = 0; bit < 8; ++bit)
    {
      crc = (crc >> 1) ^ ((crc & 1u) ? reflectedPolynomial : 0u);
    }
    tables[0][i] = crc;
  }
  for (std::uint32_t i = 0; i < 256; ++i)
  {
    for (std::size_t t = 1; t < 8; ++t)
    {
      tables[t][i] = (tables[t - 1][i] >> 8) ^ tables[0][tables[t - 1][i] & 0xFFu];
    }
  }
  return tables;
}

const Tables& GetTables()
{
  static const Tables tables = BuildTables();
  return tables;
}
}

std::uint32_t vtkISRChecksum::Crc32c(const void* data, std::size_t size, std::uint32_t previous)
{
  const Tables& t = GetTables();
  const auto* bytes = static_cast<const unsigned char*>(data);
  std::uint32_t crc = ~previous;
  while (size >= 8)
  {
    std::uint32_t low, high;
    std::memcpy(&low, bytes, 4);
    std::memcpy(&high, bytes + 4, 4);
    low ^= crc;
    crc = t[7][low & 0xFF] ^ t[6][(low >> 8) & 0xFF] ^ t[5][(low >> 16) & 0xFF] ^ t[4][low >> 24] ^
          t[3][high & 0xFF] ^ t[2][(high >> 8) & 0xFF] ^ t[1][(high >> 16) & 0xFF] ^ t[0][high >> 24];
    bytes += 8;
    size -= 8;
  }
  while (size--)
  {
    crc = (crc >> 8) ^ t[0][(crc ^ *bytes++) & 0xFF];
  }
  return ~crc;
}
