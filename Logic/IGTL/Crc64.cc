#include "IGTL/Crc64.h"

#include <array>

namespace emtrust {
namespace {

// table[0][b]: the CRC register after shifting byte b through it from the top; table[k][b]: the
// same followed by k zero bytes, so that eight bytes can be folded in with eight look-ups.
using Tables = std::array<std::array<std::uint64_t, 256>, 8>;

Tables MakeTables() {
  Tables table{};
  for (std::uint64_t b = 0; b < 256; ++b) {
    std::uint64_t crc = b << 56;
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & (1ull << 63)) != 0 ? (crc << 1) ^ kCrc64Polynomial : crc << 1;
    }
    table[0][b] = crc;
  }
  for (int k = 1; k < 8; ++k) {
    for (int b = 0; b < 256; ++b) {
      const std::uint64_t previous = table[k - 1][b];
      table[k][b] = (previous << 8) ^ table[0][previous >> 56];
    }
  }
  return table;
}

const Tables& CrcTables() {
  static const Tables tables = MakeTables();
  return tables;
}

std::uint64_t BigEndian64(const std::uint8_t* p) {
  std::uint64_t value = 0;
  for (int i = 0; i < 8; ++i) value = (value << 8) | p[i];
  return value;
}

}  // namespace

std::uint64_t Crc64BySlicing(const std::uint8_t* data, std::size_t size, std::uint64_t crc) {
  const Tables& t = CrcTables();
  for (; size >= 8; size -= 8, data += 8) {
    const std::uint64_t x = crc ^ BigEndian64(data);
    crc = t[7][x >> 56] ^ t[6][(x >> 48) & 0xff] ^ t[5][(x >> 40) & 0xff] ^ t[4][(x >> 32) & 0xff] ^
          t[3][(x >> 24) & 0xff] ^ t[2][(x >> 16) & 0xff] ^ t[1][(x >> 8) & 0xff] ^ t[0][x & 0xff];
  }
  for (; size > 0; --size, ++data) crc = (crc << 8) ^ t[0][(crc >> 56) ^ *data];
  return crc;
}

std::uint64_t Crc64(const std::uint8_t* data, std::size_t size, std::uint64_t crc) {
  static const bool folding = Crc64ByFoldingAvailable();
  return folding ? Crc64ByFolding(data, size, crc) : Crc64BySlicing(data, size, crc);
}

}  // namespace emtrust
