#pragma once

#include <functional>
#include <string>
#include <vector>

#include "IGTL/Remote/RemoteCommand.h"

namespace emtrust {

// Which handler answers which command name. Names compare without regard to case, as PlusServer
// compares them ("RequestChannelIds" and "RequestChannelIDs" are one command).
class CommandDispatcher {
 public:
  using Handler = std::function<CommandReply(const RemoteCommand&)>;

  // Replaces a handler of the same name.
  void Add(const std::string& name, Handler handler);
  // The handler's reply; FAIL naming the commands there are for an unknown name, and FAIL with
  // the reason for a handler that throws (a bad attribute, a file that cannot be written).
  CommandReply Dispatch(const RemoteCommand& command) const;
  std::vector<std::string> Names() const;

 private:
  struct Entry {
    std::string name;
    Handler handler;
  };
  const Entry* Find(const std::string& name) const;

  std::vector<Entry> entries_;
};

}  // namespace emtrust
