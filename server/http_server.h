// server/http_server.h — httplib's request handling on our own connection handling: idle
// and half-received connections wait on one epoll thread, not on a worker.
#pragma once
// Eigen must precede httplib.h: httplib leaks a `_res` macro that breaks Eigen headers.
#include <Eigen/Core>
#include <httplib.h>
#undef _res

#include <chrono>
#include <cstddef>
#include <memory>

namespace sketchlift::server {

/// An httplib::Server whose connections are held by one epoll thread while they are idle or
/// still sending their request headers, and handed to one of `workers` threads only once a
/// whole header block has arrived. So slow clients cost a file descriptor, not a worker.
/// httplib 0.11.4 would hold a worker for each connection's whole life and lose pipelined
/// requests; here each connection keeps one read buffer across its requests, so requests
/// sent back to back in one write are answered in order.
///  - Header deadline: the request line and headers must arrive within `header_timeout` of
///    the request's first byte; a keep-alive connection may idle `keep_alive_timeout` before
///    it. Past either the connection is closed.
///  - At most `max_connections` open; a new one past that evicts the longest-idle
///    keep-alive connection, else the one that has been sending its headers longest, else
///    (all are being served) it is closed at once.
///  - Bodies are read by the worker, each read waiting at most `read_timeout`.
/// The handlers, routes and settings are httplib's, set as usual. Use listen_after_bind()
/// and stop() as usual; after listen_after_bind() returns, call finish_connections().
class HttpServer : public httplib::Server {
 public:
  struct Options {
    std::size_t workers = 8;
    std::size_t max_connections = 512;
    std::chrono::duration<double> header_timeout{5.0};
    std::chrono::duration<double> keep_alive_timeout{5.0};
    std::size_t keep_alive_max_requests = 100;
    std::chrono::duration<double> read_timeout{10.0};
    std::chrono::duration<double> write_timeout{10.0};
  };

  explicit HttpServer(Options options);
  ~HttpServer() override;

  /// Closes the connections that wait for a request, lets the workers finish the ones
  /// being served (each closes after its current response) and joins every thread.
  void finish_connections();

  /// Call from a handler or the logger (on the worker thread): close this connection after
  /// the response being written. httplib sends "Connection: close" but keeps reading.
  static void close_after_response();

  /// Call from a handler (on the worker thread): once the response is written and freed,
  /// hand the heap's free pages back to the OS (glibc malloc_trim), so that a large solve's
  /// working set does not stay resident after it ended.
  static void release_memory_after_response();

  /// After bind: lets `backlog` connections wait for accept() (httplib listens with 5, so
  /// a burst of connects overflows the queue and each dropped SYN waits >= 1 s to retry).
  void set_listen_backlog(int backlog);

  /// Open connections (waiting, queued and being served).
  std::size_t open_connections() const;

 private:
  struct Impl;
  bool process_and_close_socket(socket_t sock) override;
  /// httplib's own parsing, routing and response writing for one request on `stream`.
  bool serve_request(httplib::Stream& stream, bool close_connection, bool& connection_closed);

  std::unique_ptr<Impl> impl_;
};

}  // namespace sketchlift::server
