#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "IGTL/Messages.h"

namespace emtrust {

// PLUS's remote control (PlusServerRemoteControl, Slicer's Plus Remote, users' scripts) as a
// PlusServer receives it, in either of its two forms:
//  - header v1 (PLUS 2.9's client): a STRING named "CMD_<id>" whose text is the XML
//    `<Command Name="StartRecording" CaptureDeviceId=".." .../>`, answered by a STRING
//    "ACK_<id>" with `<CommandReply Status="SUCCESS" Message=".." />`;
//  - OpenIGTLink 3: a COMMAND (header v2) with the id, the name and the same XML, answered by an
//    RTS_COMMAND under the command's device name, with the reply's XML and its fields as metadata.
struct RemoteCommand {
  enum class Form { kString, kCommand };
  Form form = Form::kString;
  std::uint32_t id = 0;
  std::string deviceName;  // "CMD_17", or the COMMAND's device name
  std::string name;        // "StartRecording"
  // The `<Command>` element's attributes, in document order, Name included.
  std::vector<std::pair<std::string, std::string>> attributes;
  std::string text;  // as sent

  // The attribute's value (names compared exactly, as PLUS reads them), or nullptr.
  const std::string* Attribute(std::string_view key) const;
};

// Whether two names are one to PLUS, which compares command names, device types and file
// extensions without regard to case (ASCII).
bool EqualsIgnoringCase(std::string_view a, std::string_view b);

// What a received message is to the remote control.
struct CommandParse {
  enum class Kind {
    kNotACommand,  // any other message, an ACK_ or RTS_COMMAND included
    kMalformed,    // meant as a command but unreadable (`error` says why): logged and skipped
    kCommand,
  };
  Kind kind = Kind::kNotACommand;
  RemoteCommand command;
  std::string error;
};

// A STRING whose name is "CMD" before its first '_' (case aside, as PLUS compares it), or a
// COMMAND. Malformed: an id that is not a decimal number of 32 bits, XML that does not parse or
// whose root is not `<Command>`, no command name. Never throws.
CommandParse ParseRemoteCommand(const Message& message);

// Whether `message` might be a command, without parsing it: what a server's thread checks before
// handing a message on.
bool LooksLikeCommand(const Message& message);

// The outcome of one command, as its handler words it.
struct CommandReply {
  bool success = false;
  std::string message;  // what was done; PlusRemote splits RequestDeviceIds' at commas
  std::string error;    // why it failed
  Metadata parameters;  // results as pairs (an RTS_COMMAND's metadata, as PlusServer sends them)

  static CommandReply Success(std::string message, Metadata parameters = {});
  static CommandReply Failure(std::string error);
};

// The answer to `command` in its own form (see RemoteCommand). The STRING's Message of a failure
// is the error, which is all a header-v1 client shows; both forms also give it as Error.
Message ReplyMessage(const RemoteCommand& command, const CommandReply& reply, double timestamp_s);

}  // namespace emtrust
