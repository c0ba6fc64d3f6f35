// server/app.h — the HTTP application: routes, limits, auth, CORS, admission, metrics,
// access log and graceful drain around an EndpointTable.
#pragma once
#include <memory>

#include "server/endpoint.h"
#include "server/settings.h"

namespace sketchlift::server {

class Metrics;

/// One HTTP server. Usage: `App app(settings, default_endpoints()); app.bind(); app.listen();`
/// and from another thread (a signal watcher, a test) `app.shutdown()`.
class App {
 public:
  App(Settings settings, EndpointTable endpoints);
  ~App();
  App(const App&) = delete;
  App& operator=(const App&) = delete;

  /// Binds settings.host:settings.port (port 0: any free port), and the probe listener
  /// when settings.probe_port >= 0. Returns the bound main port, or -1 when either
  /// binding failed.
  int bind();
  /// The bound probe port, or -1 when there is no probe listener.
  int probe_port() const;
  /// Serves on the bound sockets until shutdown(); blocks. False if it could not serve.
  bool listen();

  /// Starts draining: /readyz answers 503 and new solves are refused with 503 +
  /// Retry-After; running and queued solves go on. Returns immediately.
  void begin_drain();
  /// Graceful stop: begin_drain(), wait up to settings.drain_grace_seconds for the solves
  /// to end, then set the cancel flag (their Deadline::check throws), wait for them, and
  /// stop the listener; listen() returns once the last response is written.
  void shutdown();

  const Metrics& metrics() const;

 private:
  void stop_listener();

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sketchlift::server
