#pragma once

#include <string>

#include "IGTL/IgtlClient.h"

namespace emtrust {

// Sets `options`' host and port from "HOST:PORT" (the last colon splits them). Throws
// InputError naming `option` when the text is not of that form or the port is not 1–65535.
void ParseHostPort(const std::string& text, const char* option, IgtlClientOptions* options);

}  // namespace emtrust
