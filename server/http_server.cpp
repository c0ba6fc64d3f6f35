#include "server/http_server.h"

#include <fcntl.h>
#include <malloc.h>
#include <netdb.h>
#include <poll.h>
#include <sys/epoll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

namespace sketchlift::server {
namespace {

using Clock = std::chrono::steady_clock;

/// A request line and headers longer than this close the connection unanswered (httplib
/// itself refuses header lines over 8 KiB, but would read an endless one on a worker).
constexpr std::size_t kMaxHeaderBlock = 64 * 1024;
constexpr std::size_t kReadChunk = 64 * 1024;

thread_local bool t_close_after_response = false;
thread_local bool t_release_memory_after_response = false;

/// Fixes glibc's mmap and trim thresholds, which it otherwise raises after each freed large
/// block (up to 32 MiB and 64 MiB). With the raised ones, a solve's arrays live in the worker
/// threads' arenas and end in each arena's top chunk, which malloc_trim(0) does not shrink
/// outside the main arena: measured 68-165 MB at rest after 4 x 400k-quad GLB answers. With
/// these, blocks of 1 MiB and more are mmapped (unmapped on free) and a top over 4 MiB is
/// shrunk on free.
/// Under AddressSanitizer glibc's allocator is not the one in use (its arenas were never set
/// up, and malloc_trim crashes on them), so neither this nor the trim runs there.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kGlibcMalloc = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kGlibcMalloc = false;
#else
constexpr bool kGlibcMalloc = true;
#endif
#else
constexpr bool kGlibcMalloc = true;
#endif

void fix_malloc_thresholds() {
  if (!kGlibcMalloc) return;
  ::mallopt(M_MMAP_THRESHOLD, 1 << 20);
  ::mallopt(M_TRIM_THRESHOLD, 4 << 20);
}

/// The accept loop runs each job at once: our process_and_close_socket only hands the
/// socket to the epoll thread.
class InlineQueue final : public httplib::TaskQueue {
 public:
  void enqueue(std::function<void()> fn) override { fn(); }
  void shutdown() override {}
};

/// Milliseconds left until `deadline` for poll(), at least 0.
int millis_until(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  return static_cast<int>(std::clamp<long long>(left.count(), 0, 60'000));
}

Clock::time_point after(std::chrono::duration<double> d) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(d);
}

bool wait_for(int fd, short events, std::chrono::duration<double> timeout) {
  pollfd p{fd, events, 0};
  return ::poll(&p, 1, millis_until(after(timeout))) > 0;
}

void close_socket(int fd) {
  ::shutdown(fd, SHUT_RDWR);
  ::close(fd);
}

/// One client connection and the bytes received on it that no request has consumed yet.
struct Connection {
  int fd = -1;
  std::string in;
  std::size_t used = 0;             ///< in[0, used) is consumed
  bool fresh = true;                ///< just accepted, not yet admitted
  bool busy = false;                ///< queued for or on a worker
  bool idle = true;                 ///< no byte of the next request yet
  Clock::time_point since;          ///< when it entered its current waiting state
  Clock::time_point deadline;       ///< keep-alive or header deadline while waiting
  std::size_t served = 0;

  void compact() {
    in.erase(0, used);
    used = 0;
  }
  bool has_header_block() const {
    const std::string_view rest(in.data() + used, in.size() - used);
    return rest.find("\n\r\n") != std::string_view::npos || rest.find("\n\n") != std::string_view::npos;
  }
  bool header_too_large() const { return in.size() - used > kMaxHeaderBlock && !has_header_block(); }
};
using ConnectionPtr = std::shared_ptr<Connection>;

/// httplib reads requests through this: the connection's persistent buffer first, then the
/// (non-blocking) socket, each wait bounded by the read or write timeout.
class BufferedStream final : public httplib::Stream {
 public:
  BufferedStream(Connection& c, const HttpServer::Options& o) : c_(c), options_(o) {}

  bool is_readable() const override {
    return c_.used < c_.in.size() || wait_for(c_.fd, POLLIN, options_.read_timeout);
  }
  bool is_writable() const override { return wait_for(c_.fd, POLLOUT, options_.write_timeout); }

  ssize_t read(char* ptr, size_t size) override {
    if (c_.used == c_.in.size() && !fill()) return -1;
    const std::size_t n = std::min(size, c_.in.size() - c_.used);
    std::memcpy(ptr, c_.in.data() + c_.used, n);
    c_.used += n;
    return static_cast<ssize_t>(n);
  }

  ssize_t write(const char* ptr, size_t size) override {
    for (;;) {
      const ssize_t n = ::send(c_.fd, ptr, size, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n >= 0) return n;
      if (errno == EINTR) continue;
      if ((errno != EAGAIN && errno != EWOULDBLOCK) || !is_writable()) return -1;
    }
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    address(::getpeername, ip, port);
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    address(::getsockname, ip, port);
  }
  socket_t socket() const override { return c_.fd; }

 private:
  /// Appends what the socket has (waiting up to the read timeout); false on EOF, error or
  /// timeout.
  bool fill() {
    c_.compact();
    char buf[kReadChunk];
    for (;;) {
      const ssize_t n = ::recv(c_.fd, buf, sizeof buf, MSG_DONTWAIT);
      if (n > 0) {
        c_.in.append(buf, static_cast<std::size_t>(n));
        return true;
      }
      if (n == 0) return false;
      if (errno == EINTR) continue;
      if ((errno != EAGAIN && errno != EWOULDBLOCK) || !wait_for(c_.fd, POLLIN, options_.read_timeout))
        return false;
    }
  }

  template <class Query>
  void address(Query query, std::string& ip, int& port) const {
    sockaddr_storage addr{};
    socklen_t len = sizeof addr;
    if (query(c_.fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) return;
    char host[NI_MAXHOST];
    char serv[NI_MAXSERV];
    if (::getnameinfo(reinterpret_cast<sockaddr*>(&addr), len, host, sizeof host, serv, sizeof serv,
                      NI_NUMERICHOST | NI_NUMERICSERV) == 0) {
      ip = host;
      port = std::atoi(serv);
    }
  }

  Connection& c_;
  const HttpServer::Options& options_;
};

}  // namespace

struct HttpServer::Impl {
  Impl(HttpServer& owner, Options o) : server(owner), options(o) {
    epoll = ::epoll_create1(EPOLL_CLOEXEC);
    wake = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
    epoll_event ev{};
    ev.events = EPOLLIN;
    ev.data.fd = wake;
    ::epoll_ctl(epoll, EPOLL_CTL_ADD, wake, &ev);
    reactor = std::thread([this] { run_reactor(); });
    for (std::size_t i = 0; i < std::max<std::size_t>(1, options.workers); ++i)
      workers.emplace_back([this] { run_worker(); });
  }
  ~Impl() {
    finish();
    ::close(epoll);
    ::close(wake);
  }

  void run_reactor();
  void run_worker();
  void serve(const ConnectionPtr& c);
  void admit(const ConnectionPtr& c);
  // By value: they may erase the map entry that a reference would point into.
  void receive(ConnectionPtr c);
  void wait_for_request(ConnectionPtr c);
  void drop(ConnectionPtr c);
  void expire();
  bool evict_one();
  void finish();

  /// Hands `c` (new or served) to the epoll thread; nullptr only wakes it.
  void post(ConnectionPtr c) {
    {
      std::lock_guard lock(mutex);
      inbox.push_back(std::move(c));
    }
    const std::uint64_t one = 1;
    [[maybe_unused]] const auto n = ::write(wake, &one, sizeof one);
  }

  HttpServer& server;
  const Options options;
  int epoll = -1;
  int wake = -1;
  std::thread reactor;
  std::vector<std::thread> workers;
  std::atomic<bool> stopping{false};
  std::atomic<std::size_t> open{0};

  std::mutex mutex;                       ///< guards inbox, work, finished
  std::condition_variable work_ready;
  std::deque<ConnectionPtr> inbox;        ///< new (fd only) or returning connections
  std::deque<ConnectionPtr> work;         ///< connections with a whole header block
  bool finished = false;

  std::unordered_map<int, ConnectionPtr> waiting;  ///< epoll thread only
};

void HttpServer::Impl::run_reactor() {
  std::vector<epoll_event> events(64);
  while (!stopping) {
    const int n = ::epoll_wait(epoll, events.data(), static_cast<int>(events.size()), 100);
    for (int i = 0; i < n; ++i) {
      if (events[i].data.fd == wake) {
        std::uint64_t count;
        [[maybe_unused]] const auto r = ::read(wake, &count, sizeof count);
        std::deque<ConnectionPtr> arrived;
        {
          std::lock_guard lock(mutex);
          arrived.swap(inbox);
        }
        for (auto& c : arrived) {
          if (!c) continue;
          if (c->fresh) {
            admit(c);
          } else {
            wait_for_request(c);
          }
        }
        continue;
      }
      const auto it = waiting.find(events[i].data.fd);
      if (it != waiting.end()) receive(it->second);
    }
    expire();
  }
  for (auto& [fd, c] : std::unordered_map<int, ConnectionPtr>(waiting)) drop(c);
}

void HttpServer::Impl::admit(const ConnectionPtr& c) {
  if (open >= options.max_connections && !evict_one()) {
    close_socket(c->fd);
    return;
  }
  ::fcntl(c->fd, F_SETFL, ::fcntl(c->fd, F_GETFL) | O_NONBLOCK);
  c->fresh = false;
  ++open;
  wait_for_request(c);
}

/// Idle or half-received: back on the epoll set, with its deadline.
void HttpServer::Impl::wait_for_request(ConnectionPtr c) {
  if (stopping || c->header_too_large()) {
    close_socket(c->fd);
    --open;
    return;
  }
  c->busy = false;
  c->idle = c->used == c->in.size();
  c->since = Clock::now();
  c->deadline = after(c->idle ? options.keep_alive_timeout : options.header_timeout);
  epoll_event ev{};
  ev.events = EPOLLIN | EPOLLRDHUP;
  ev.data.fd = c->fd;
  ::epoll_ctl(epoll, EPOLL_CTL_ADD, c->fd, &ev);
  waiting[c->fd] = c;
}

void HttpServer::Impl::receive(ConnectionPtr c) {
  char buf[kReadChunk];
  for (;;) {
    const ssize_t n = ::recv(c->fd, buf, sizeof buf, MSG_DONTWAIT);
    if (n > 0) {
      if (c->idle) {
        c->idle = false;
        c->since = Clock::now();
        c->deadline = after(options.header_timeout);
      }
      c->in.append(buf, static_cast<std::size_t>(n));
      if (c->has_header_block()) break;
      if (c->header_too_large()) {
        drop(c);
        return;
      }
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
    drop(c);  // closed by the client, or an error
    return;
  }
  ::epoll_ctl(epoll, EPOLL_CTL_DEL, c->fd, nullptr);
  waiting.erase(c->fd);
  c->busy = true;
  {
    std::lock_guard lock(mutex);
    work.push_back(c);
  }
  work_ready.notify_one();
}

void HttpServer::Impl::drop(ConnectionPtr c) {
  ::epoll_ctl(epoll, EPOLL_CTL_DEL, c->fd, nullptr);
  waiting.erase(c->fd);
  close_socket(c->fd);
  --open;
}

void HttpServer::Impl::expire() {
  const auto now = Clock::now();
  std::vector<ConnectionPtr> late;
  for (const auto& [fd, c] : waiting)
    if (c->deadline <= now) late.push_back(c);
  for (const auto& c : late) drop(c);
}

/// Closes the longest-idle keep-alive connection, else the longest half-received one.
bool HttpServer::Impl::evict_one() {
  ConnectionPtr victim;
  for (const auto& [fd, c] : waiting) {
    if (!victim || (c->idle && !victim->idle) ||
        (c->idle == victim->idle && c->since < victim->since))
      victim = c;
  }
  if (!victim) return false;
  drop(victim);
  return true;
}

void HttpServer::Impl::run_worker() {
  for (;;) {
    ConnectionPtr c;
    {
      std::unique_lock lock(mutex);
      work_ready.wait(lock, [&] { return finished || !work.empty(); });
      if (work.empty()) return;
      c = std::move(work.front());
      work.pop_front();
    }
    serve(c);
  }
}

/// Answers the requests in c's buffer one after another (pipelining), then returns the
/// connection to the epoll thread, or closes it.
void HttpServer::Impl::serve(const ConnectionPtr& c) {
  for (;;) {
    const bool last = ++c->served >= options.keep_alive_max_requests || stopping;
    t_close_after_response = false;
    BufferedStream stream(*c, options);
    bool closed = false;
    const bool ok = server.serve_request(stream, last, closed);
    if (t_release_memory_after_response) {
      t_release_memory_after_response = false;
      if (kGlibcMalloc) ::malloc_trim(0);
    }
    if (!ok || closed || last || t_close_after_response) {
      close_socket(c->fd);
      --open;
      return;
    }
    c->compact();
    if (!c->has_header_block()) break;
  }
  post(c);
}

void HttpServer::Impl::finish() {
  if (!reactor.joinable()) return;
  stopping = true;
  post(nullptr);
  reactor.join();
  {
    std::lock_guard lock(mutex);
    finished = true;
  }
  work_ready.notify_all();
  for (auto& w : workers) w.join();
  // Returned by a worker after the epoll thread ended.
  std::lock_guard lock(mutex);
  for (auto& c : inbox)
    if (c) close_socket(c->fd);
  inbox.clear();
}

HttpServer::HttpServer(Options options) : impl_(std::make_unique<Impl>(*this, options)) {
  fix_malloc_thresholds();
  new_task_queue = [] { return new InlineQueue; };
}

HttpServer::~HttpServer() = default;

void HttpServer::finish_connections() { impl_->finish(); }

void HttpServer::close_after_response() { t_close_after_response = true; }

void HttpServer::release_memory_after_response() { t_release_memory_after_response = true; }

void HttpServer::set_listen_backlog(int backlog) {
  if (svr_sock_ != INVALID_SOCKET) ::listen(svr_sock_, backlog);
}

std::size_t HttpServer::open_connections() const { return impl_->open; }

bool HttpServer::process_and_close_socket(socket_t sock) {
  auto c = std::make_shared<Connection>();
  c->fd = sock;
  impl_->post(std::move(c));
  return true;
}

bool HttpServer::serve_request(httplib::Stream& stream, bool close_connection,
                               bool& connection_closed) {
  return process_request(stream, close_connection, connection_closed, nullptr);
}

}  // namespace sketchlift::server
