// `sketchlift serve [flags]`: run the HTTP server until SIGTERM or SIGINT, then drain.
#include <CLI/CLI.hpp>
#include <semaphore.h>
#include <signal.h>

#include <atomic>
#include <csignal>
#include <iostream>
#include <memory>
#include <thread>

#include "server/app.h"
#include "server/commands.h"
#include "server/endpoint.h"
#include "server/settings.h"

namespace sketchlift::server {
namespace {

// Signals may land on any thread, also on ones that libraries start before main (BLAS
// pools), so they cannot simply be blocked and sigwait-ed: the handler only posts a
// semaphore (async-signal-safe) and a watcher thread does the work.
sem_t g_signalled;
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_stop_signal(int sig) {
  g_signal = sig;
  sem_post(&g_signalled);
}

/// Serves until SIGTERM or SIGINT, then drains (App::shutdown) and returns 0.
int serve(const Settings& settings) {
  sem_init(&g_signalled, 0, 0);
  App app(settings, default_endpoints(settings.experimental));
  const int port = app.bind();
  if (port < 0) {
    std::cerr << "sketchlift: cannot listen on " << settings.host << ':' << settings.port;
    if (settings.probe_port >= 0) std::cerr << " and probe port " << settings.probe_port;
    std::cerr << '\n';
    return 1;
  }
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGINT, &action, nullptr);
  std::cerr << "{\"level\":\"info\",\"message\":\"listening\",\"host\":\"" << settings.host
            << "\",\"port\":" << port;
  if (app.probe_port() >= 0) std::cerr << ",\"probe_port\":" << app.probe_port();
  std::cerr << ",\"max_request_memory\":" << settings.effective_max_request_memory();
  std::cerr << "}\n";

  std::atomic<bool> done{false};
  std::thread watcher([&] {
    while (sem_wait(&g_signalled) != 0) {
    }
    if (done) return;  // woken by ourselves after listen() ended on its own
    std::cerr << "{\"level\":\"info\",\"message\":\"draining\",\"signal\":" << g_signal << "}\n";
    app.shutdown();
  });
  const bool served = app.listen();
  done = true;
  sem_post(&g_signalled);  // release the watcher if no signal came
  watcher.join();
  signal(SIGTERM, SIG_DFL);
  signal(SIGINT, SIG_DFL);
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
