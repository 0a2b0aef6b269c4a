#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "IGTL/MessageCodec.h"
#include "IGTL/Socket.h"

namespace emtrust {

struct IgtlServerOptions {
  std::string address = "127.0.0.1";      // loopback unless asked: tracking data is not for the LAN
  std::uint16_t port = kDefaultIgtlPort;  // 0: the system picks a free port (see port())
  // Messages queued per client; beyond it the oldest unsent large one is dropped, or, with none,
  // the oldest small one.
  std::size_t maxQueuedPerClient = 256;
  // Messages under this size (header and body: TRANSFORM, STRING, STATUS) go to a client before
  // the larger ones queued for it (images), so that a status is not sent behind megabytes of
  // video; a device's messages still go in order, and a message being sent is finished first.
  // 0: one queue, first in first out (as PlusServer sends).
  std::size_t smallMessageBytes = 64 * 1024;
  std::size_t maxClients = 64;
  DecodeLimits limits;  // for what clients send us
};

struct IgtlServerStats {
  std::size_t connectedClients = 0;
  std::uint64_t acceptedClients = 0;
  std::uint64_t closedClients = 0;
  std::uint64_t droppedMessages = 0;   // oldest-first drops from full client queues
  std::uint64_t pendingMessages = 0;   // queued or partly sent, over all clients
  std::uint64_t receivedMessages = 0;  // valid messages clients sent (to the receive handler)
  std::uint64_t rejectedInputs = 0;    // decode errors in what clients sent
  std::string lastRejectedInput;       // the latest of them, as Describe() words it
};

// Which connection a message came from, for an answer to it alone; never reused by a server.
using IgtlClientId = std::uint64_t;
// What a client sent: every decoded message, in the order that client sent them.
using ReceiveHandler = std::function<void(IgtlClientId client, Message message)>;

// A PlusServer-style OpenIGTLink server: every broadcast message goes to every connected client,
// and what clients send (header v1 or v2) goes to a receive handler, which may answer one client
// alone (SendTo), as PlusServer answers a remote-control command.
// One thread polls the listening socket and all clients with non-blocking sends, so a client
// that stalls only fills its own bounded queue, one that vanishes mid-message or sends garbage
// is closed alone, and nothing ever waits on one client. Broadcast only queues: it never waits
// for a send.
class IgtlServer {
 public:
  explicit IgtlServer(IgtlServerOptions options = {});
  ~IgtlServer();
  IgtlServer(const IgtlServer&) = delete;
  IgtlServer& operator=(const IgtlServer&) = delete;

  // Binds and starts serving; throws std::runtime_error when the address cannot be bound.
  void Start();
  // Closes every connection and joins the thread; idempotent.
  void Stop();
  // The port actually listened on (after Start()).
  std::uint16_t port() const { return port_; }

  // Encodes once and queues for every client; throws InputError for an unencodable message.
  // Returns how many clients it was queued for (0: nobody was connected to get it).
  std::size_t Broadcast(const Message& message);
  std::size_t Broadcast(std::shared_ptr<const Bytes> encoded);
  // Queues for one client only, behind what is already queued for it; false when it is gone.
  // Throws InputError for an unencodable message.
  bool SendTo(IgtlClientId client, const Message& message);
  bool SendTo(IgtlClientId client, std::shared_ptr<const Bytes> encoded);

  // Called on the server's thread for every valid message a client sends, so it must be quick and
  // never wait (every client's sending waits for it): hand the message on to a thread of your
  // own. Null: received messages are only counted. May be set or replaced at any time; a call
  // under way when it is replaced still finishes.
  void SetReceiveHandler(ReceiveHandler handler);

  IgtlServerStats stats() const;
  // Polls stats() until `done` holds or `timeout` passes; returns whether it held.
  template <class Predicate>
  bool WaitFor(Predicate done, std::chrono::milliseconds timeout) const;

 private:
  struct Client;
  void Run();
  void Accept();
  void Serve(Client& client, short events);
  void Queue(Client& client, const std::shared_ptr<const Bytes>& encoded);
  bool TakeNext(Client& client);
  void Flush(Client& client);
  void Receive(Client& client);
  void Wake();

  IgtlServerOptions options_;
  Socket listener_;
  Socket wakeRead_;
  Socket wakeWrite_;
  std::uint16_t port_ = 0;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
  std::shared_ptr<const ReceiveHandler> handler_;  // atomic_load/store
  IgtlClientId nextClientId_ = 1;
  // Guards the clients' queues, what they are sending (for stats()) and the list itself, which
  // only the poll thread changes: it reads the list without the lock and sends without it.
  mutable std::mutex mutex_;
  std::list<std::unique_ptr<Client>> clients_;
  IgtlServerStats stats_;
};

template <class Predicate>
bool IgtlServer::WaitFor(Predicate done, std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done(stats())) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

}  // namespace emtrust
