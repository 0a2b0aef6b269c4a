#include "IGTL/Remote/CommandService.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>

#include "Core/Geometry/InputError.h"
#include "IGTL/MessageCodec.h"

namespace emtrust {

namespace {
constexpr std::size_t kRecentIdsPerClient = 100;  // as PlusServer remembers them
constexpr std::size_t kClientsRemembered = 64;
constexpr std::size_t kMaxWaiting = 256;  // commands; beyond, a flooding client's are dropped

double Now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}
}  // namespace

// Shared with the server's handler, which may still run once the service is gone.
struct CommandService::Inbox {
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<std::pair<IgtlClientId, Message>> waiting;
  bool closed = false;

  void Push(IgtlClientId client, Message message) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (closed || waiting.size() >= kMaxWaiting) return;
      waiting.emplace_back(client, std::move(message));
    }
    changed.notify_one();
  }
};

struct CommandService::RecentIds {
  std::map<IgtlClientId, std::deque<std::uint32_t>> ofClient;
};

CommandService::CommandService(IgtlServer& server, CommandDispatcher dispatcher, Log log)
    : server_(server),
      dispatcher_(std::move(dispatcher)),
      log_(std::move(log)),
      inbox_(std::make_shared<Inbox>()),
      recent_(std::make_unique<RecentIds>()) {
  thread_ = std::thread([this] { Run(); });
  server_.SetReceiveHandler([inbox = inbox_](IgtlClientId client, Message message) {
    if (LooksLikeCommand(message)) inbox->Push(client, std::move(message));
  });
}

CommandService::~CommandService() {
  server_.SetReceiveHandler(nullptr);
  {
    std::lock_guard<std::mutex> lock(inbox_->mutex);
    inbox_->closed = true;
  }
  inbox_->changed.notify_all();
  thread_.join();
}

CommandServiceStats CommandService::stats() const {
  std::lock_guard<std::mutex> lock(statsMutex_);
  return stats_;
}

void CommandService::Run() {
  while (true) {
    std::pair<IgtlClientId, Message> next;
    {
      std::unique_lock<std::mutex> lock(inbox_->mutex);
      inbox_->changed.wait(lock, [&] { return inbox_->closed || !inbox_->waiting.empty(); });
      if (inbox_->closed) return;
      next = std::move(inbox_->waiting.front());
      inbox_->waiting.pop_front();
    }
    Answer(next.first, next.second);
  }
}

bool CommandService::Repeated(IgtlClientId client, std::uint32_t id) {
  auto& ids = recent_->ofClient[client];
  if (std::find(ids.begin(), ids.end(), id) != ids.end()) return true;
  ids.push_back(id);
  if (ids.size() > kRecentIdsPerClient) ids.pop_front();
  // Ids never come back, so the oldest client is the one least likely to ask again.
  if (recent_->ofClient.size() > kClientsRemembered)
    recent_->ofClient.erase(recent_->ofClient.begin());
  return false;
}

void CommandService::Answer(IgtlClientId client, const Message& message) {
  const std::string from = "client " + std::to_string(client);
  const CommandParse parse = ParseRemoteCommand(message);
  if (parse.kind == CommandParse::Kind::kMalformed) {
    {
      std::lock_guard<std::mutex> lock(statsMutex_);
      ++stats_.malformed;
    }
    Note("malformed command from " + from + ", skipped: " + parse.error);
    return;
  }
  if (parse.kind != CommandParse::Kind::kCommand) return;
  const RemoteCommand& command = parse.command;
  if (Repeated(client, command.id)) {
    {
      std::lock_guard<std::mutex> lock(statsMutex_);
      ++stats_.repeated;
    }
    Note(command.name + " " + std::to_string(command.id) + " from " + from +
         ": an id already used, ignored");
    return;
  }
  CommandReply reply = dispatcher_.Dispatch(command);
  std::shared_ptr<const Bytes> answer;
  try {
    answer = std::make_shared<const Bytes>(Encode(ReplyMessage(command, reply, Now_s())));
  } catch (const InputError& error) {
    // A result that does not fit on the wire (a huge list, a name with control characters).
    reply = CommandReply::Failure(std::string("the reply could not be sent: ") + error.what());
    answer = std::make_shared<const Bytes>(Encode(ReplyMessage(command, reply, Now_s())));
  }
  // Counted and said before the answer leaves: a client that has its answer finds it in the
  // stats and the log.
  {
    std::lock_guard<std::mutex> lock(statsMutex_);
    ++stats_.answered;
    if (!reply.success) ++stats_.failed;
  }
  Note(command.name + " " + std::to_string(command.id) + " from " + from + ": " +
       (reply.success ? "SUCCESS " + reply.message : "FAIL " + reply.error));
  if (!server_.SendTo(client, std::move(answer))) {
    Note(command.name + " " + std::to_string(command.id) + " from " + from +
         ": not answered, the client has left");
  }
}

void CommandService::Note(const std::string& line) {
  {
    std::lock_guard<std::mutex> lock(statsMutex_);
    stats_.last = line;
  }
  if (log_) log_(line);
}

}  // namespace emtrust
