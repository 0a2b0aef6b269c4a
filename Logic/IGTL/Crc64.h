#pragma once

#include <cstddef>
#include <cstdint>

namespace emtrust {

// P(x) without its x^64 term.
inline constexpr std::uint64_t kCrc64Polynomial = 0x42F0E1EBA9EA3693ull;

// The CRC-64 of OpenIGTLink message bodies (ECMA-182 polynomial 0x42F0E1EBA9EA3693, most
// significant bit first, no reflection, no final xor), equal to the library's crc64(data, size,
// crc) — which takes one table step per byte. An 820×616 B-scan and a 1080p frame are checked on
// receipt and summed on sending; at 25–30 frames per second the library's loop took a third of
// the bridge's time. This one folds 64 bytes per step with carry-less multiplication where the
// processor has it (Crc64ByFolding), and takes eight bytes per table step where it has not.
std::uint64_t Crc64(const std::uint8_t* data, std::size_t size, std::uint64_t crc = 0);

// The two ways Crc64 computes it, for its tests and benchmark.
// Slicing by eight: eight table look-ups per eight bytes, on any processor.
std::uint64_t Crc64BySlicing(const std::uint8_t* data, std::size_t size, std::uint64_t crc = 0);
// Whether this processor has what Crc64ByFolding needs (x86-64 with PCLMULQDQ and SSE4.1).
bool Crc64ByFoldingAvailable();
// Carry-less multiplication folding (PCLMULQDQ); where Crc64ByFoldingAvailable() is false it
// computes by slicing.
std::uint64_t Crc64ByFolding(const std::uint8_t* data, std::size_t size, std::uint64_t crc = 0);

}  // namespace emtrust
