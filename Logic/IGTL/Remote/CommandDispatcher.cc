#include "IGTL/Remote/CommandDispatcher.h"

#include <algorithm>
#include <exception>

namespace emtrust {

const CommandDispatcher::Entry* CommandDispatcher::Find(const std::string& name) const {
  const auto it = std::find_if(entries_.begin(), entries_.end(),
                               [&](const Entry& e) { return EqualsIgnoringCase(e.name, name); });
  return it == entries_.end() ? nullptr : &*it;
}

void CommandDispatcher::Add(const std::string& name, Handler handler) {
  const auto existing = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) {
    return EqualsIgnoringCase(e.name, name);
  });
  if (existing != entries_.end()) {
    existing->handler = std::move(handler);
  } else {
    entries_.push_back({name, std::move(handler)});
  }
}

std::vector<std::string> CommandDispatcher::Names() const {
  std::vector<std::string> names;
  for (const Entry& entry : entries_) names.push_back(entry.name);
  return names;
}

CommandReply CommandDispatcher::Dispatch(const RemoteCommand& command) const {
  const Entry* entry = Find(command.name);
  if (!entry) {
    std::string known;
    for (const Entry& e : entries_) known += (known.empty() ? "" : ", ") + e.name;
    return CommandReply::Failure("unknown command '" + command.name + "' (this server answers " +
                                 (known.empty() ? std::string("none") : known) + ")");
  }
  try {
    return entry->handler(command);
  } catch (const std::exception& error) {
    // An InputError names its source, for a handler's own checks the command: said once.
    const std::string what = error.what();
    const std::string prefix = command.name + ": ";
    return CommandReply::Failure(what.rfind(prefix, 0) == 0 ? what : prefix + what);
  }
}

}  // namespace emtrust
