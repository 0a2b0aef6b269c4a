#pragma once

#include "IGTL/MessageCodec.h"

namespace emtrust::testing {

// An IMAGE message packed by OpenIGTLink's own igtl::ImageMessage (with its CRC), as PLUS packs
// them: the reference for the codec's bytes, and the baseline of its benchmark.
Bytes PackedByTheLibrary(const ImageMessage& image);

// The pixels of an IMAGE message as igtl::ImageMessage unpacks them, CRC checked; empty when
// the library refuses the message.
std::vector<std::uint8_t> PixelsUnpackedByTheLibrary(const Bytes& message);

}  // namespace emtrust::testing
