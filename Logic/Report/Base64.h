#pragma once

#include <string>
#include <string_view>

namespace emtrust {

// Standard base64 (RFC 4648, with padding), as a data: URI holds an image.
std::string Base64(std::string_view bytes);

}  // namespace emtrust
