#include "IGTL/HostPort.h"

#include "Core/Geometry/InputError.h"

namespace emtrust {

void ParseHostPort(const std::string& text, const char* option, IgtlClientOptions* options) {
  const std::size_t colon = text.rfind(':');
  int port = -1;
  if (colon != std::string::npos && colon > 0) {
    try {
      std::size_t used = 0;
      port = std::stoi(text.substr(colon + 1), &used);
      if (used != text.size() - colon - 1) port = -1;
    } catch (const std::exception&) {
      port = -1;
    }
  }
  if (port < 1 || port > 65535) throw InputError(option, "", "HOST:PORT", text);
  options->host = text.substr(0, colon);
  options->port = static_cast<std::uint16_t>(port);
}

}  // namespace emtrust
