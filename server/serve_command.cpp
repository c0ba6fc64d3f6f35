// `sketchlift serve [flags]`: run the HTTP server until SIGTERM or SIGINT, then drain.
#include <CLI/CLI.hpp>
#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <iostream>
#include <memory>
#include <thread>

#include "server/app.h"
#include "server/commands.h"
#include "server/endpoint.h"
#include "server/settings.h"

namespace sketchlift::server {
namespace {

/// Serves until a signal, then drains (App::shutdown). Signals are blocked in every
/// thread and taken by one watcher thread with sigwait, so no work runs in a handler.
int serve(const Settings& settings) {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);  // inherited by the HTTP threads

  App app(settings, default_endpoints());
  const int port = app.bind();
  if (port < 0) {
    std::cerr << "sketchlift: cannot listen on " << settings.host << ':' << settings.port << '\n';
    return 1;
  }
  std::cerr << "{\"level\":\"info\",\"message\":\"listening\",\"host\":\"" << settings.host
            << "\",\"port\":" << port << "}\n";

  std::atomic<bool> done{false};
  std::thread watcher([&] {
    int sig = 0;
    sigwait(&signals, &sig);
    if (done) return;  // woken by ourselves after listen() ended on its own
    std::cerr << "{\"level\":\"info\",\"message\":\"draining\",\"signal\":" << sig << "}\n";
    app.shutdown();
  });
  const bool served = app.listen();
  done = true;
  pthread_kill(watcher.native_handle(), SIGTERM);  // no-op for the watcher if already past sigwait
  watcher.join();
  std::cerr << "{\"level\":\"info\",\"message\":\"stopped\"}\n";
  return served ? 0 : 1;
}

}  // namespace

void add_serve_command(CLI::App& app) {
  auto* command = app.add_subcommand("serve", "run the HTTP server");
  auto settings = std::make_shared<Settings>();
  add_settings_options(*command, *settings);
  command->callback([settings] {
    const int code = serve(*settings);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace sketchlift::server
