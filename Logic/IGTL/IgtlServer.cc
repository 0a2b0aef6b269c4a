#include "IGTL/IgtlServer.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <deque>
#include <stdexcept>
#include <vector>

#include "IGTL/MessageFramer.h"

namespace emtrust {

struct IgtlServer::Client {
  Client(IgtlClientId i, Socket s, const DecodeLimits& limits)
      : id(i), socket(std::move(s)), framer(limits) {}
  std::size_t queued() const { return small.size() + large.size(); }

  IgtlClientId id;
  Socket socket;
  std::deque<std::shared_ptr<const Bytes>> small;  // sent before any of `large`
  std::deque<std::shared_ptr<const Bytes>> large;  // and the small ones that follow one of theirs
  std::shared_ptr<const Bytes> sending;  // never dropped once begun: the stream stays framed
  std::size_t sent = 0;
  MessageFramer framer;
  bool closed = false;
};

namespace {

// Whether two encoded messages name the same device (the header's 20 bytes after version and
// type).
bool SameDevice(const Bytes& a, const Bytes& b) {
  constexpr std::size_t kNameOffset = 2 + 12;
  constexpr std::size_t kNameBytes = 20;
  return a.size() >= kNameOffset + kNameBytes && b.size() >= kNameOffset + kNameBytes &&
         std::memcmp(a.data() + kNameOffset, b.data() + kNameOffset, kNameBytes) == 0;
}

}  // namespace

IgtlServer::IgtlServer(IgtlServerOptions options) : options_(std::move(options)) {}

IgtlServer::~IgtlServer() { Stop(); }

void IgtlServer::Start() {
  if (thread_.joinable()) return;
  listener_ = Socket::Listen(options_.address, options_.port);
  port_ = listener_.LocalPort();
  int pipeFds[2];
  if (::pipe2(pipeFds, O_NONBLOCK | O_CLOEXEC) != 0) {
    throw std::runtime_error("IGTL server: wake pipe: " + std::string(std::strerror(errno)));
  }
  wakeRead_ = Socket(pipeFds[0]);
  wakeWrite_ = Socket(pipeFds[1]);
  stopping_ = false;
  thread_ = std::thread([this] { Run(); });
}

void IgtlServer::Stop() {
  if (!thread_.joinable()) return;
  stopping_ = true;
  Wake();
  thread_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& client : clients_) ::shutdown(client->socket.fd(), SHUT_RDWR);
  stats_.closedClients += clients_.size();
  clients_.clear();
  listener_.Close();
}

void IgtlServer::Wake() {
  const char byte = 1;
  // A full pipe already guarantees a wake-up, so a failed write needs no handling.
  [[maybe_unused]] const auto written = ::write(wakeWrite_.fd(), &byte, 1);
}

std::size_t IgtlServer::Broadcast(const Message& message) {
  return Broadcast(std::make_shared<const Bytes>(Encode(message)));
}

std::size_t IgtlServer::Broadcast(std::shared_ptr<const Bytes> encoded) {
  std::size_t clients = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& client : clients_) {
      Queue(*client, encoded);
      clients += client->closed ? 0 : 1;
    }
  }
  Wake();
  return clients;
}

bool IgtlServer::SendTo(IgtlClientId client, const Message& message) {
  return SendTo(client, std::make_shared<const Bytes>(Encode(message)));
}

bool IgtlServer::SendTo(IgtlClientId client, std::shared_ptr<const Bytes> encoded) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto to = std::find_if(clients_.begin(), clients_.end(),
                                 [client](const auto& c) { return c->id == client; });
    if (to == clients_.end() || (*to)->closed) return false;
    Queue(**to, encoded);
  }
  Wake();
  return true;
}

void IgtlServer::SetReceiveHandler(ReceiveHandler handler) {
  std::atomic_store(&handler_, handler ? std::make_shared<const ReceiveHandler>(std::move(handler))
                                       : std::shared_ptr<const ReceiveHandler>());
}

// Under mutex_. A small message goes ahead of the large ones unless one of its device's is among
// them: then it follows that one.
void IgtlServer::Queue(Client& client, const std::shared_ptr<const Bytes>& encoded) {
  if (client.queued() >= options_.maxQueuedPerClient) {
    (client.large.empty() ? client.small : client.large).pop_front();
    ++stats_.droppedMessages;
  }
  const bool small =
      encoded->size() < options_.smallMessageBytes &&
      std::none_of(client.large.begin(), client.large.end(),
                   [&](const std::shared_ptr<const Bytes>& q) { return SameDevice(*q, *encoded); });
  (small ? client.small : client.large).push_back(encoded);
}

IgtlServerStats IgtlServer::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  IgtlServerStats stats = stats_;
  stats.connectedClients = clients_.size();
  stats.pendingMessages = 0;
  for (const auto& client : clients_) {
    stats.pendingMessages += client->queued() + (client->sending ? 1 : 0);
  }
  return stats;
}

void IgtlServer::Run() {
  std::vector<pollfd> fds;
  while (!stopping_) {
    fds.assign({{listener_.fd(), POLLIN, 0}, {wakeRead_.fd(), POLLIN, 0}});
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& client : clients_) {
        const bool hasData = client->sending || client->queued() > 0;
        fds.push_back(
            {client->socket.fd(), static_cast<short>(POLLIN | (hasData ? POLLOUT : 0)), 0});
      }
    }
    // Bounded, so that a missed wake-up costs at most this long.
    if (::poll(fds.data(), fds.size(), 100) < 0 && errno != EINTR) break;
    char drain[64];
    while (::read(wakeRead_.fd(), drain, sizeof drain) > 0) {
    }
    if (fds[0].revents & POLLIN) Accept();
    std::size_t index = 2;
    for (auto& client : clients_) {
      // Clients accepted during this round have no poll entry yet; try to flush them anyway.
      const short events = index < fds.size() ? fds[index++].revents : short{POLLOUT};
      Serve(*client, static_cast<short>(events | POLLOUT));
    }
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = clients_.begin(); it != clients_.end();) {
      if ((*it)->closed) {
        ++stats_.closedClients;
        it = clients_.erase(it);
      } else {
        ++it;
      }
    }
  }
}

void IgtlServer::Accept() {
  while (true) {
    const int fd = ::accept4(listener_.fd(), nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0) return;
    Socket socket(fd);
    std::lock_guard<std::mutex> lock(mutex_);
    if (clients_.size() >= options_.maxClients) continue;  // closes it: too many peers
    MakeNonBlocking(fd);
    clients_.push_back(
        std::make_unique<Client>(nextClientId_++, std::move(socket), options_.limits));
    ++stats_.acceptedClients;
  }
}

void IgtlServer::Serve(Client& client, short events) {
  if (events & POLLIN) Receive(client);
  if (!client.closed && (events & POLLOUT)) Flush(client);
  if (events & (POLLERR | POLLNVAL)) client.closed = true;
}

bool IgtlServer::TakeNext(Client& client) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& from = client.small.empty() ? client.large : client.small;
  if (from.empty()) return false;
  client.sending = std::move(from.front());
  from.pop_front();
  client.sent = 0;
  return true;
}

// Sends without holding mutex_ (a send copies up to a socket buffer's worth of a frame), so that
// Broadcast never waits for one; only this thread touches what is being sent.
void IgtlServer::Flush(Client& client) {
  while (!client.closed) {
    if (!client.sending && !TakeNext(client)) return;
    const Bytes& bytes = *client.sending;
    const ssize_t n = ::send(client.socket.fd(), bytes.data() + client.sent,
                             bytes.size() - client.sent, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) return;  // its buffer is full: later
      if (errno != EINTR) client.closed = true;
      continue;
    }
    client.sent += static_cast<std::size_t>(n);
    if (client.sent == bytes.size()) {
      std::lock_guard<std::mutex> lock(mutex_);
      client.sending.reset();
    }
  }
}

void IgtlServer::Receive(Client& client) {
  std::uint8_t buffer[16384];
  const ssize_t n = ::recv(client.socket.fd(), buffer, sizeof buffer, MSG_DONTWAIT);
  if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
    client.closed = true;  // gone, possibly mid-message: only this client is affected
    return;
  }
  if (n < 0) return;
  client.framer.Append(buffer, static_cast<std::size_t>(n));
  std::vector<Message> received;  // clients send rarely (commands): no pool needed
  std::uint64_t rejected = 0;
  std::string lastRejection;
  while (auto result = client.framer.Next()) {
    if (!result->ok()) {
      ++rejected;
      lastRejection = result->error().Describe();
      continue;
    }
    received.push_back(std::move(result->message()));
  }
  // Counted before the handler sees them: whoever the handler tells finds them in the stats.
  if (!received.empty() || rejected > 0) {
    std::lock_guard<std::mutex> lock(mutex_);
    stats_.receivedMessages += received.size();
    stats_.rejectedInputs += rejected;
    if (rejected > 0) stats_.lastRejectedInput = std::move(lastRejection);
  }
  if (const auto handler = std::atomic_load(&handler_)) {
    for (Message& message : received) (*handler)(client.id, std::move(message));
  }
  if (client.framer.Broken()) client.closed = true;  // garbage: framing is lost for good
}

}  // namespace emtrust
