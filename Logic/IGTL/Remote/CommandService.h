#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "IGTL/IgtlServer.h"
#include "IGTL/Remote/CommandDispatcher.h"

namespace emtrust {

struct CommandServiceStats {
  std::uint64_t answered = 0;   // replies sent, SUCCESS or FAIL
  std::uint64_t failed = 0;     // of them FAIL
  std::uint64_t malformed = 0;  // logged and skipped, unanswered
  std::uint64_t repeated = 0;   // an id the client used among its last 100: ignored, as PlusServer
  std::string last;             // the latest command and its outcome, as logged
};

// Answers the remote-control commands that an IgtlServer's clients send (RemoteCommand), each to
// the client that asked, as PlusServer does. The server's thread only hands the messages that look
// like commands to a thread of this service, which parses, dispatches and replies: a handler may
// take its time (StopRecording closes files) without holding up any client's stream. Commands are
// answered one at a time, in the order they arrived.
class CommandService {
 public:
  // One line per command and its outcome, and per malformed one; called on the service's thread.
  using Log = std::function<void(const std::string& line)>;

  // Installs itself as `server`'s receive handler. `server` must outlive the service.
  CommandService(IgtlServer& server, CommandDispatcher dispatcher, Log log = nullptr);
  // Uninstalls itself and finishes the command under way; unanswered ones are dropped.
  ~CommandService();
  CommandService(const CommandService&) = delete;
  CommandService& operator=(const CommandService&) = delete;

  CommandServiceStats stats() const;

 private:
  struct Inbox;
  void Run();
  void Answer(IgtlClientId client, const Message& message);
  bool Repeated(IgtlClientId client, std::uint32_t id);
  void Note(const std::string& line);

  IgtlServer& server_;
  const CommandDispatcher dispatcher_;
  const Log log_;
  std::shared_ptr<Inbox> inbox_;
  mutable std::mutex statsMutex_;
  CommandServiceStats stats_;
  struct RecentIds;
  std::unique_ptr<RecentIds> recent_;  // only the service's thread touches it
  std::thread thread_;
};

}  // namespace emtrust
