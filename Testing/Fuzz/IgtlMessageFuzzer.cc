// libFuzzer target for OpenIGTLink message decoding, header v1 and v2 (extended header,
// metadata, COMMAND): the input bytes are a stream as a socket delivers it. MessageFramer cuts it
// (in two chunks, split where the first byte says) and decodes every message; Decode also gets the
// whole input as one message. Errors are values here, so anything thrown, a crash or a sanitizer
// report is a bug. What decodes must encode and decode again to the same kind of message. The text
// of every STRING, and the input itself, go through the EMTrustStatus parser of `emtrust report`;
// every message goes through the remote-control command parser, and a command's reply must
// encode and decode again. A
// second framer receives the stream straight into itself in small chunks, most messages into
// buffers of their own (as IgtlClient does), and must cut and decode exactly what the first one
// does.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "Core/Geometry/InputError.h"
#include "IGTL/MessageCodec.h"
#include "IGTL/MessageFramer.h"
#include "IGTL/Remote/RemoteCommand.h"
#include "Report/TrustStatus.h"

namespace {

void ParseStatus(std::string_view text) {
  std::string error;
  const std::optional<emtrust::TrustStatus> status = emtrust::ParseTrustStatus(text, &error);
  if (!status && error.empty()) __builtin_trap();  // a refusal must say why
}

// A command parsed as a server parses it: a refusal must say why, and its reply must go out.
void ParseCommand(const emtrust::Message& message) {
  const emtrust::CommandParse parse = emtrust::ParseRemoteCommand(message);
  if (parse.kind == emtrust::CommandParse::Kind::kMalformed && parse.error.empty()) {
    __builtin_trap();
  }
  if (parse.kind != emtrust::CommandParse::Kind::kCommand) return;
  const emtrust::Message reply = emtrust::ReplyMessage(
      parse.command, emtrust::CommandReply::Failure("fuzzed: " + parse.command.name), 0.0);
  try {
    if (!emtrust::Decode(emtrust::Encode(reply)).ok()) __builtin_trap();
  } catch (const emtrust::InputError&) {
    // a name or id the encoder's own checks refuse
  }
}

void CheckRoundTrip(const emtrust::Message& message) {
  if (const auto* text = std::get_if<emtrust::StringMessage>(&message)) ParseStatus(text->text);
  ParseCommand(message);
  emtrust::Bytes again;
  try {
    again = emtrust::Encode(message);
  } catch (const emtrust::InputError&) {
    return;  // e.g. a decoded STATUS whose text the encoder's own checks refuse
  }
  const emtrust::DecodeResult back = emtrust::Decode(again);
  if (!back.ok() || back.message().index() != message.index()) __builtin_trap();
  if (emtrust::MetadataOf(back.message()) != emtrust::MetadataOf(message)) __builtin_trap();
}

// What a framer cut: the message's variant index, or 100 + the error's kind.
int Kind(const emtrust::DecodeResult& result) {
  return result.ok() ? int(result.message().index()) : 100 + int(result.error().kind);
}

std::vector<int> ReceivedIntoOwnBuffers(const std::uint8_t* data, std::size_t size,
                                        std::size_t chunk, const emtrust::DecodeLimits& limits) {
  emtrust::MessageFramer framer(limits, 100);
  std::vector<int> cut;
  for (std::size_t at = 0; at < size;) {
    std::size_t room = 0;
    std::uint8_t* into = framer.ReceiveBuffer(&room);
    const std::size_t n = std::min({room, chunk, size - at});
    std::memcpy(into, data + at, n);
    framer.Commit(n);
    at += n;
    while (auto framed = framer.NextFramed()) {
      if (auto* undecoded = std::get_if<emtrust::UndecodedMessage>(&*framed)) {
        cut.push_back(Kind(emtrust::Decode(**undecoded, limits)));
      } else {
        cut.push_back(Kind(std::get<emtrust::DecodeResult>(*framed)));
      }
    }
  }
  return cut;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ParseStatus(std::string_view(reinterpret_cast<const char*>(data), size));
  emtrust::DecodeLimits limits;
  limits.maxBodyBytes = 1 << 16;
  const emtrust::DecodeResult whole = emtrust::Decode(data, size, limits);
  if (whole.ok()) CheckRoundTrip(whole.message());

  emtrust::MessageFramer framer(limits);
  const std::size_t split = size == 0 ? 0 : data[0] % (size + 1);
  std::vector<int> cut;
  framer.Append(data, split);
  while (auto result = framer.Next()) {
    cut.push_back(Kind(*result));
    if (result->ok()) CheckRoundTrip(result->message());
  }
  framer.Append(data + split, size - split);
  while (auto result = framer.Next()) {
    cut.push_back(Kind(*result));
    if (result->ok()) CheckRoundTrip(result->message());
  }
  const std::size_t chunk = size < 2 ? 1 : data[1] % 64 + 1;
  if (ReceivedIntoOwnBuffers(data, size, chunk, limits) != cut) __builtin_trap();
  return 0;
}
