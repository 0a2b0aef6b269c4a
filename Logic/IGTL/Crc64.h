#pragma once

#include <cstddef>
#include <cstdint>

namespace emtrust {

// The CRC-64 of OpenIGTLink message bodies (ECMA-182 polynomial 0x42F0E1EBA9EA3693, most
// significant bit first, no reflection, no final xor), equal to the library's crc64(data, size,
// crc) — which takes one table step per byte. This one takes eight bytes per step (slicing by
// eight): an 820×616 B-scan and a 1080p frame are checked on receipt and summed on sending, and
// at 25–30 frames per second the library's loop took a third of the bridge's time.
std::uint64_t Crc64(const std::uint8_t* data, std::size_t size, std::uint64_t crc = 0);

}  // namespace emtrust
