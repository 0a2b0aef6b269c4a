// Crc64ByFolding: the CRC-64 with carry-less multiplication, after the technique of Intel's white
// paper "Fast CRC Computation for Generic Polynomials Using PCLMULQDQ Instruction", here for a
// polynomial taken most significant bit first (no bit reflection).
//
// Read the message as a polynomial M(x) over GF(2), its first bit the highest power. The CRC is
// (crc·x^(8n) + M(x)·x^64) mod P(x), so it depends on M only modulo P, and the start value is
// crc xor-ed into the first eight bytes. A 128-bit register A = H·x^64 + L that stands k bits
// before the end of the message may therefore be moved D bits on:
//   A·x^k = (H·x^(64+D) + L·x^D)·x^(k−D) ≡ (H·(x^(64+D) mod P) + L·(x^D mod P))·x^(k−D),
// two 64×64-bit carry-less products whose sum (degree < 127) is again one register, now standing
// D bits later, where the message's own bits there are xor-ed into it. Four registers 16 bytes
// apart move 64 bytes at a time; at the end they are folded into one, which moves 16 bytes at a
// time. What is left is that register (≡ the message read so far, mod P) and under 16 bytes:
// the CRC of the register's 16 bytes and then of those is taken by table.
#include "IGTL/Crc64.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define EMTRUST_CRC64_FOLDING 1
#include <immintrin.h>
#endif

namespace emtrust {

#ifdef EMTRUST_CRC64_FOLDING

namespace {

// x^k mod P, one power at a time (a few hundred steps, once).
std::uint64_t XPowerModP(int k) {
  std::uint64_t r = 1;
  for (int i = 0; i < k; ++i) r = (r << 1) ^ ((r >> 63) != 0 ? kCrc64Polynomial : 0);
  return r;
}

// The pair (x^(64+D) mod P, x^D mod P) that moves a register D bits on.
struct FoldConstants {
  explicit FoldConstants(int distance_bits)
      : high(XPowerModP(64 + distance_bits)), low(XPowerModP(distance_bits)) {}
  std::uint64_t high;
  std::uint64_t low;
};

const FoldConstants& By64Bytes() {
  static const FoldConstants constants(512);
  return constants;
}

const FoldConstants& By16Bytes() {
  static const FoldConstants constants(128);
  return constants;
}

#define EMTRUST_CLMUL __attribute__((target("pclmul,sse4.1")))

EMTRUST_CLMUL __m128i Constants(const FoldConstants& k) {
  return _mm_set_epi64x(static_cast<long long>(k.high), static_cast<long long>(k.low));
}

// 16 bytes with the first one's top bit as bit 127: the order of the message's powers of x.
EMTRUST_CLMUL __m128i Reversed(__m128i bytes) {
  return _mm_shuffle_epi8(bytes,
                          _mm_set_epi8(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15));
}

EMTRUST_CLMUL __m128i Load(const std::uint8_t* p) {
  return Reversed(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
}

// The register moved on by the distance of `k`, with the message's bits there.
EMTRUST_CLMUL __m128i Fold(__m128i a, __m128i k, __m128i next) {
  const __m128i high = _mm_clmulepi64_si128(a, k, 0x11);
  const __m128i low = _mm_clmulepi64_si128(a, k, 0x00);
  return _mm_xor_si128(_mm_xor_si128(high, low), next);
}

EMTRUST_CLMUL std::uint64_t FoldedCrc(const std::uint8_t* data, std::size_t size,
                                      std::uint64_t crc) {
  const __m128i by64 = Constants(By64Bytes());
  const __m128i by16 = Constants(By16Bytes());
  __m128i r0 = _mm_xor_si128(Load(data), _mm_set_epi64x(static_cast<long long>(crc), 0));
  __m128i r1 = Load(data + 16);
  __m128i r2 = Load(data + 32);
  __m128i r3 = Load(data + 48);
  for (data += 64, size -= 64; size >= 64; data += 64, size -= 64) {
    r0 = Fold(r0, by64, Load(data));
    r1 = Fold(r1, by64, Load(data + 16));
    r2 = Fold(r2, by64, Load(data + 32));
    r3 = Fold(r3, by64, Load(data + 48));
  }
  __m128i a = Fold(Fold(Fold(r0, by16, r1), by16, r2), by16, r3);
  for (; size >= 16; data += 16, size -= 16) a = Fold(a, by16, Load(data));
  alignas(16) std::uint8_t folded[16];
  _mm_store_si128(reinterpret_cast<__m128i*>(folded), Reversed(a));
  return Crc64BySlicing(data, size, Crc64BySlicing(folded, sizeof folded, 0));
}

#undef EMTRUST_CLMUL

}  // namespace

bool Crc64ByFoldingAvailable() {
  __builtin_cpu_init();  // in case this runs before the constructors that would have done it
  return __builtin_cpu_supports("pclmul") && __builtin_cpu_supports("sse4.1");
}

std::uint64_t Crc64ByFolding(const std::uint8_t* data, std::size_t size, std::uint64_t crc) {
  // Under four registers' worth the table is as quick.
  if (size < 64 || !Crc64ByFoldingAvailable()) return Crc64BySlicing(data, size, crc);
  return FoldedCrc(data, size, crc);
}

#else

bool Crc64ByFoldingAvailable() { return false; }

std::uint64_t Crc64ByFolding(const std::uint8_t* data, std::size_t size, std::uint64_t crc) {
  return Crc64BySlicing(data, size, crc);
}

#endif

}  // namespace emtrust
