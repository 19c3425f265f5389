// Listener's connection loop: httplib's own, less the way it ends a
// connection. httplib closes a socket whatever the client still has in
// flight, and closing with unread bytes makes the kernel answer with a
// reset, which destroys the answer before many clients (Node's fetch among
// them) have read it. After an answer that leaves a body unread, the loop
// here sends its FIN, then reads and discards what the client still sends
// for a bounded time before it closes.
#include <arpa/inet.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>

#include "server/http_server.hpp"

namespace gridsweep::server {
namespace {

using Clock = std::chrono::steady_clock;

/// Set by an answer that leaves the request's body on the socket
/// (reply_problem with close); the connection's thread reads it when the
/// connection ends.
thread_local bool t_drain_before_close = false;

/// Read and discard at most this much, for at most kDrainTime, so a client
/// that keeps sending cannot keep the thread.
constexpr std::size_t kDrainBytes = std::size_t{64} << 20;
constexpr std::chrono::milliseconds kDrainTime{2000};

int poll_ms(int sock, short events, int timeout_ms) {
  pollfd entry{sock, events, 0};
  int ready = 0;
  do {
    ready = ::poll(&entry, 1, timeout_ms);
  } while (ready < 0 && errno == EINTR);
  return ready;
}

int to_ms(time_t sec, time_t usec) { return static_cast<int>(sec * 1000 + usec / 1000); }

void address_of(const sockaddr_storage& address, std::string& ip, int& port) {
  char host[NI_MAXHOST] = {};
  char service[NI_MAXSERV] = {};
  if (::getnameinfo(reinterpret_cast<const sockaddr*>(&address), sizeof address, host, sizeof host, service,
                    sizeof service, NI_NUMERICHOST | NI_NUMERICSERV) == 0) {
    ip = host;
    port = std::atoi(service);
  }
}

/// A connected socket as an httplib::Stream, with the server's read and
/// write timeouts; small reads (httplib reads request lines a byte at a
/// time) are served from a buffer.
class SocketStream final : public httplib::Stream {
 public:
  SocketStream(int sock, int read_timeout_ms, int write_timeout_ms)
      : sock_(sock), read_timeout_ms_(read_timeout_ms), write_timeout_ms_(write_timeout_ms) {}

  bool is_readable() const override { return poll_ms(sock_, POLLIN, read_timeout_ms_) > 0; }
  bool is_writable() const override { return poll_ms(sock_, POLLOUT, write_timeout_ms_) > 0; }

  ssize_t read(char* ptr, size_t size) override {
    if (buffered_ < filled_) return take(ptr, size);
    if (!is_readable()) return -1;
    if (size >= sizeof buffer_) return receive(ptr, size);
    const ssize_t got = receive(buffer_, sizeof buffer_);
    if (got <= 0) return got;
    buffered_ = 0;
    filled_ = static_cast<std::size_t>(got);
    return take(ptr, size);
  }

  ssize_t write(const char* ptr, size_t size) override {
    if (!is_writable()) return -1;
    ssize_t sent = 0;
    do {
      sent = ::send(sock_, ptr, size, MSG_NOSIGNAL);
    } while (sent < 0 && errno == EINTR);
    return sent;
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage address{};
    socklen_t length = sizeof address;
    if (::getpeername(sock_, reinterpret_cast<sockaddr*>(&address), &length) == 0)
      address_of(address, ip, port);
  }

  void get_local_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage address{};
    socklen_t length = sizeof address;
    if (::getsockname(sock_, reinterpret_cast<sockaddr*>(&address), &length) == 0)
      address_of(address, ip, port);
  }

  socket_t socket() const override { return sock_; }

 private:
  ssize_t take(char* ptr, size_t size) {
    const std::size_t count = std::min(size, filled_ - buffered_);
    std::memcpy(ptr, buffer_ + buffered_, count);
    buffered_ += count;
    return static_cast<ssize_t>(count);
  }

  ssize_t receive(char* ptr, size_t size) const {
    ssize_t got = 0;
    do {
      got = ::recv(sock_, ptr, size, 0);
    } while (got < 0 && errno == EINTR);
    return got;
  }

  int sock_;
  int read_timeout_ms_;
  int write_timeout_ms_;
  char buffer_[4096] = {};
  std::size_t buffered_ = 0;  ///< bytes of buffer_ already handed out
  std::size_t filled_ = 0;    ///< bytes of buffer_ received
};

/// FIN first, so the client reads the whole answer, then what it still
/// sends is read until it closes or a bound is reached.
void drain(int sock) {
  ::shutdown(sock, SHUT_WR);
  const auto until = Clock::now() + kDrainTime;
  std::size_t total = 0;
  char sink[16384];
  while (total < kDrainBytes) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now()).count();
    if (left <= 0 || poll_ms(sock, POLLIN, static_cast<int>(left)) <= 0) return;
    const ssize_t got = ::recv(sock, sink, sizeof sink, 0);
    if (got <= 0) return;
    total += static_cast<std::size_t>(got);
  }
}

}  // namespace

void mark_body_unread() { t_drain_before_close = true; }

bool Listener::wait_for_request(int sock) const {
  // In slices, so that stop() does not wait for an idle client.
  const auto until = Clock::now() + std::chrono::seconds(keep_alive_timeout_sec_);
  while (svr_sock_ != INVALID_SOCKET) {
    const int ready = poll_ms(sock, POLLIN, 50);
    if (ready != 0) return ready > 0;
    if (Clock::now() >= until) return false;
  }
  return false;
}

bool Listener::process_and_close_socket(socket_t sock) {
  t_drain_before_close = false;
  SocketStream stream(sock, to_ms(read_timeout_sec_, read_timeout_usec_),
                      to_ms(write_timeout_sec_, write_timeout_usec_));
  bool ok = false;
  for (std::size_t left = keep_alive_max_count_; left > 0 && wait_for_request(sock); --left) {
    bool connection_closed = false;
    ok = process_request(stream, left == 1, connection_closed, nullptr);
    if (!ok || connection_closed || t_drain_before_close) break;
  }
  if (t_drain_before_close) drain(sock);
  t_drain_before_close = false;
  ::shutdown(sock, SHUT_RDWR);
  ::close(sock);
  return ok;
}

}  // namespace gridsweep::server
