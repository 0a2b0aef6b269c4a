#include "IGTL/Remote/RemoteCommand.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <limits>

namespace emtrust {

bool EqualsIgnoringCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

namespace {

// PLUS splits a command's device name at its first '_': "CMD" before it, the id after.
bool HasCommandPrefix(const std::string& deviceName) {
  const std::size_t separator = deviceName.find('_');
  return EqualsIgnoringCase(std::string_view(deviceName).substr(0, separator), "CMD");
}

bool ParseId(const std::string& digits, std::uint32_t* id) {
  if (digits.empty() || digits.size() > 10 ||
      !std::all_of(digits.begin(), digits.end(),
                   [](unsigned char c) { return std::isdigit(c) != 0; })) {
    return false;
  }
  const unsigned long long value = std::stoull(digits);
  if (value > std::numeric_limits<std::uint32_t>::max()) return false;
  *id = static_cast<std::uint32_t>(value);
  return true;
}

CommandParse Malformed(std::string error) {
  CommandParse parse;
  parse.kind = CommandParse::Kind::kMalformed;
  parse.error = std::move(error);
  return parse;
}

// The `<Command>` element's attributes into `command`; an error text, or empty.
std::string ReadXml(RemoteCommand* command) {
  tinyxml2::XMLDocument document;
  if (document.Parse(command->text.data(), command->text.size()) != tinyxml2::XML_SUCCESS) {
    return std::string("not XML (") + document.ErrorStr() + ")";
  }
  const tinyxml2::XMLElement* root = document.RootElement();
  if (!root || std::string_view(root->Name()) != "Command") {
    return std::string("expected a <Command> element, got <") + (root ? root->Name() : "") + ">";
  }
  for (const tinyxml2::XMLAttribute* a = root->FirstAttribute(); a; a = a->Next()) {
    command->attributes.emplace_back(a->Name(), a->Value());
  }
  return {};
}

CommandParse FromString(const StringMessage& text) {
  RemoteCommand command;
  command.form = RemoteCommand::Form::kString;
  command.deviceName = text.deviceName;
  command.text = text.text;
  const std::size_t separator = text.deviceName.find('_');
  const std::string id =
      separator == std::string::npos ? std::string() : text.deviceName.substr(separator + 1);
  if (!ParseId(id, &command.id)) {
    return Malformed("device name '" + text.deviceName +
                     "': expected CMD_ and a decimal id of 32 bits");
  }
  if (std::string error = ReadXml(&command); !error.empty()) {
    return Malformed(text.deviceName + ": " + error);
  }
  const std::string* name = command.Attribute("Name");
  if (!name || name->empty()) return Malformed(text.deviceName + ": no Name attribute");
  command.name = *name;
  return {CommandParse::Kind::kCommand, std::move(command), {}};
}

CommandParse FromCommand(const CommandMessage& message) {
  RemoteCommand command;
  command.form = RemoteCommand::Form::kCommand;
  command.id = message.commandId;
  command.deviceName = message.deviceName;
  command.text = message.text;
  const std::string where =
      "COMMAND '" + message.deviceName + "' " + std::to_string(message.commandId);
  if (!message.text.empty()) {
    if (std::string error = ReadXml(&command); !error.empty()) {
      return Malformed(where + ": " + error);
    }
  }
  // The name field is what OpenIGTLink 3 servers act on; the XML's Name stands in for it.
  const std::string* xmlName = command.Attribute("Name");
  command.name = !message.commandName.empty() ? message.commandName : xmlName ? *xmlName : "";
  if (command.name.empty()) return Malformed(where + ": no command name");
  return {CommandParse::Kind::kCommand, std::move(command), {}};
}

std::string ReplyXml(const RemoteCommand& command, const CommandReply& reply) {
  tinyxml2::XMLPrinter printer(nullptr, true);
  printer.OpenElement("CommandReply");
  if (command.form == RemoteCommand::Form::kCommand) {
    printer.PushAttribute("Name", command.name.c_str());
  }
  printer.PushAttribute("Status", reply.success ? "SUCCESS" : "FAIL");
  if (!reply.success) printer.PushAttribute("Error", reply.error.c_str());
  const bool stringForm = command.form == RemoteCommand::Form::kString;
  const std::string& message = !reply.success && stringForm ? reply.error : reply.message;
  printer.PushAttribute("Message", message.c_str());
  printer.CloseElement(true);
  return printer.CStr();
}

}  // namespace

const std::string* RemoteCommand::Attribute(std::string_view key) const {
  for (const auto& [name, value] : attributes) {
    if (name == key) return &value;
  }
  return nullptr;
}

bool LooksLikeCommand(const Message& message) {
  if (const auto* command = std::get_if<CommandMessage>(&message)) return !command->reply;
  const auto* text = std::get_if<StringMessage>(&message);
  return text && HasCommandPrefix(text->deviceName);
}

CommandParse ParseRemoteCommand(const Message& message) {
  if (!LooksLikeCommand(message)) return {};
  if (const auto* text = std::get_if<StringMessage>(&message)) return FromString(*text);
  return FromCommand(std::get<CommandMessage>(message));
}

CommandReply CommandReply::Success(std::string message, Metadata parameters) {
  CommandReply reply;
  reply.success = true;
  reply.message = std::move(message);
  reply.parameters = std::move(parameters);
  return reply;
}

CommandReply CommandReply::Failure(std::string error) {
  CommandReply reply;
  reply.message = "Command failed: " + error;
  reply.error = std::move(error);
  return reply;
}

Message ReplyMessage(const RemoteCommand& command, const CommandReply& reply, double timestamp_s) {
  const std::string xml = ReplyXml(command, reply);
  if (command.form == RemoteCommand::Form::kString) {
    return StringMessage{"ACK_" + std::to_string(command.id), timestamp_s, xml};
  }
  CommandMessage answer;
  answer.deviceName = command.deviceName;
  answer.timestamp_s = timestamp_s;
  answer.reply = true;
  answer.commandId = command.id;
  answer.commandName = command.name;
  answer.text = xml;
  answer.metadata = reply.parameters;
  answer.metadata.emplace_back("Message", reply.message);
  answer.metadata.emplace_back("Status", reply.success ? "SUCCESS" : "FAIL");
  if (!reply.success) answer.metadata.emplace_back("Error", reply.error);
  return answer;
}

}  // namespace emtrust
