#include "server/app.h"

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "api/errors.h"
#include "api/multipart.h"
#include "server/access_policy.h"
#include "server/admission.h"
#include "server/http_server.h"
#include "server/metrics.h"
#include "server/problem.h"
#include "server/request_id.h"

namespace sketchlift::server {
namespace {

using Clock = std::chrono::steady_clock;

constexpr std::string_view kProblemType = "application/problem+json";
constexpr std::string_view kOtherRoute = "other";
/// Connections the kernel queues for accept() on the main port (nginx's default).
constexpr int kListenBacklog = 511;
/// Threads of the probe listener: kubelet's readiness and liveness probes plus a scraper.
constexpr std::size_t kProbeThreads = 4;
/// Read, write and keep-alive timeout of the probe listener, in seconds.
constexpr int kProbeTimeoutSeconds = 2;

/// What the pre-routing step learnt about the request being served on this thread.
/// httplib serves one request at a time per worker thread, from pre-routing to logger,
/// so a thread_local carries it to the handler, the error handler and the logger.
struct RequestState {
  const httplib::Request* request = nullptr;
  std::string id;
  std::string route{kOtherRoute};
  Clock::time_point start{};
  std::size_t bytes_in = 0;  ///< body bytes read by a POST route (httplib leaves req.body empty)
};
thread_local RequestState t_state;

/// Route spec: which methods a path answers (HEAD goes with GET) and whether it is
/// open without a bearer token (the probes and metrics, for orchestrators and scrapers).
struct Route {
  std::string methods;  ///< "GET, HEAD" or "POST"
  bool public_route = false;
};

bool has_body(const httplib::Request& req) {
  return req.get_header_value("Transfer-Encoding").find("chunked") != std::string::npos ||
         req.get_header_value<uint64_t>("Content-Length") > 0;
}

/// The body's length is ambiguous (RFC 9112 6.3): Content-Length given with differing
/// values, or together with Transfer-Encoding. Such a request is refused, never guessed at.
std::optional<std::string> ambiguous_framing(const httplib::Request& req) {
  const std::size_t lengths = req.get_header_value_count("Content-Length");
  for (std::size_t i = 1; i < lengths; ++i)
    if (req.get_header_value("Content-Length", i) != req.get_header_value("Content-Length", 0))
      return "the request has conflicting Content-Length headers";
  if (lengths > 0 && req.has_header("Transfer-Encoding"))
    return "the request has both Content-Length and Transfer-Encoding";
  return std::nullopt;
}

std::string utc_now() {
  const auto now = std::chrono::system_clock::now();
  const auto t = std::chrono::system_clock::to_time_t(now);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()) % 1000;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[40];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  char out[48];
  std::snprintf(out, sizeof out, "%s.%03dZ", buf, static_cast<int>(ms.count()));
  return out;
}

/// The exception that a transport-level status stands for (httplib answers some requests
/// itself: unparseable request line, over-limit chunked body, no handler).
std::exception_ptr transport_error(int status) {
  switch (status) {
    case 400: return std::make_exception_ptr(api::ParseError("", "the HTTP request could not be parsed"));
    case 404: return std::make_exception_ptr(NotFound("no such route"));
    case 413:
      return std::make_exception_ptr(api::TooLarge("", "the request body is over the size limit"));
    case 414:
      return std::make_exception_ptr(api::TooLarge("", "the request URI is too long"));
    default: break;
  }
  return std::make_exception_ptr(std::runtime_error("httplib status " + std::to_string(status)));
}

HttpServer::Options connection_options(const Settings& s) {
  HttpServer::Options o;
  o.workers = s.effective_threads();
  o.max_connections = s.max_connections;
  o.header_timeout = std::chrono::duration<double>(s.header_timeout_seconds);
  o.keep_alive_timeout = std::chrono::duration<double>(s.keep_alive_seconds);
  o.keep_alive_max_requests = s.keep_alive_max_requests;
  o.read_timeout = std::chrono::duration<double>(s.read_timeout_seconds);
  o.write_timeout = std::chrono::duration<double>(s.write_timeout_seconds);
  return o;
}

/// SO_REUSEADDR only: httplib's default also sets SO_REUSEPORT, which lets a second
/// server bind the same port silently and share its traffic.
void reuse_address_only(socket_t sock) {
  int yes = 1;
  setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, reinterpret_cast<const void*>(&yes), sizeof yes);
}

}  // namespace

struct App::Impl {
  Impl(Settings s, EndpointTable e)
      : settings(std::move(s)),
        endpoints(std::move(e)),
        admission(settings.effective_max_concurrent(), settings.queue_size),
        cors(split_origins(settings.cors_origins)),
        log(std::make_shared<spdlog::logger>("sketchlift",
                                             std::make_shared<spdlog::sinks::stderr_sink_mt>())),
        http(connection_options(settings)) {
    settings.max_request_memory = settings.effective_max_request_memory();  // read the machine once
    log->set_pattern("%v");
    log->set_level(spdlog::level::from_str(settings.log_level));
    routes["/livez"] = {"GET, HEAD", true};
    routes["/readyz"] = {"GET, HEAD", true};
    routes["/metrics"] = {"GET, HEAD", true};
    routes["/openapi.yaml"] = {"GET, HEAD", false};
    for (const auto& [path, endpoint] : endpoints) routes[path] = {"POST", false};
    configure();
    configure_probes();
  }

  void configure();
  void configure_probes();
  void add_probe_routes(httplib::Server& server);
  void add_error_handlers(httplib::Server& server);
  httplib::Server::HandlerResponse pre_routing(const httplib::Request& req, httplib::Response& res);
  void answer_problem(httplib::Response& res, std::exception_ptr error);
  void serve_endpoint(const Endpoint& endpoint, const std::string& body, const httplib::Request& req,
                      httplib::Response& res);
  void log_request(const httplib::Request& req, const httplib::Response& res);
  void set_cors_headers(const httplib::Request& req, httplib::Response& res) const;

  /// The request id of `req`: the one pre-routing chose, or (when httplib answered before
  /// pre-routing ran) a fresh one, stored in the state and the response.
  const std::string& ensure_state(const httplib::Request& req, httplib::Response& res) {
    if (t_state.request != &req) {
      t_state = RequestState{&req, request_id_for(req.get_header_value("X-Request-Id")),
                             std::string(kOtherRoute), Clock::now()};
    }
    res.set_header("X-Request-Id", t_state.id);
    return t_state.id;
  }

  Settings settings;
  EndpointTable endpoints;
  std::map<std::string, Route, std::less<>> routes;
  Admission admission;
  CorsPolicy cors;
  Metrics metrics;
  std::shared_ptr<spdlog::logger> log;
  HttpServer http;             ///< the main port: routes, limits, solves
  httplib::Server probe_http;  ///< GET /livez /readyz /metrics on --probe-port, own threads
  int probe_bound = -1;
  std::thread probe_thread;
  std::atomic<bool> draining{false};
  std::atomic<bool> cancel{false};
  std::atomic<bool> listen_called{false};   ///< listen() has begun
  std::atomic<bool> stop_requested{false};  ///< shutdown() has reached the listener stop
  std::atomic<bool> listen_returned{false};  ///< the main listener's loop has ended
};

void App::Impl::configure() {
  http.set_payload_max_length(settings.body_limit);
  http.set_socket_options(reuse_address_only);
  const auto micros = [](double seconds) {
    return std::chrono::microseconds(static_cast<long long>(seconds * 1e6));
  };
  http.set_read_timeout(micros(settings.read_timeout_seconds));
  http.set_write_timeout(micros(settings.write_timeout_seconds));
  http.set_keep_alive_timeout(settings.keep_alive_seconds);
  http.set_keep_alive_max_count(settings.keep_alive_max_requests);

  http.set_pre_routing_handler(
      [this](const httplib::Request& req, httplib::Response& res) { return pre_routing(req, res); });

  add_probe_routes(http);
  http.Get("/openapi.yaml", [this](const httplib::Request&, httplib::Response& res) {
    std::ifstream file(settings.effective_openapi_path(), std::ios::binary);
    if (!file) {
      answer_problem(res, std::make_exception_ptr(NotFound("the OpenAPI document is not installed")));
      return;
    }
    std::ostringstream text;
    text << file.rdbuf();
    res.set_content(text.str(), "application/yaml");
  });
  for (const auto& [path, endpoint] : endpoints) {
    // Read the body ourselves: httplib 0.11.4 enforces its payload limit only when a
    // Content-Length is given (checked in pre_routing too), not for chunked bodies.
    http.Post(path, [this, &endpoint = endpoint](const httplib::Request& req, httplib::Response& res,
                                                  const httplib::ContentReader& read) {
      // Past the limit the rest is read and dropped (up to as much again, at least 1 MiB)
      // so that the client, still sending, gets to read the 413.
      std::string body;
      bool over = false;
      std::size_t dropped = 0;
      const std::size_t max_dropped = std::max<std::size_t>(settings.body_limit, 1u << 20);
      auto append = [&](const char* data, std::size_t length) {
        if (!over && body.size() + length <= settings.body_limit) {
          body.append(data, length);
          return true;
        }
        over = true;
        dropped += length;
        return dropped <= max_dropped;
      };
      if (req.is_multipart_form_data()) {
        // httplib only hands multipart bodies over part by part: write them back in
        // multipart framing so the endpoint sees the body as it was sent.
        const std::string boundary = api::multipart_boundary(req.get_header_value("Content-Type"));
        bool any = false;
        read(
            [&](const httplib::MultipartFormData& part) {
              std::string head = std::string(any ? "\r\n" : "") + "--" + boundary +
                                 "\r\nContent-Disposition: form-data; name=\"" + part.name + "\"";
              if (!part.filename.empty()) head += "; filename=\"" + part.filename + "\"";
              head += "\r\n";
              if (!part.content_type.empty()) head += "Content-Type: " + part.content_type + "\r\n";
              head += "\r\n";
              any = true;
              return append(head.data(), head.size());
            },
            append);
        if (any) {
          const std::string tail = "\r\n--" + boundary + "--\r\n";
          append(tail.data(), tail.size());
        }
      } else {
        read(append);
      }
      t_state.bytes_in = body.size();
      if (over) {
        res.set_header("Connection", "close");
        answer_problem(res, std::make_exception_ptr(api::TooLarge(
                                "", "the request body is over the limit of " +
                                        std::to_string(settings.body_limit) + " bytes")));
        return;
      }
      serve_endpoint(endpoint, body, req, res);
    });
  }

  add_error_handlers(http);
  http.set_logger(
      [this](const httplib::Request& req, const httplib::Response& res) { log_request(req, res); });
}

void App::Impl::add_probe_routes(httplib::Server& server) {
  server.Get("/livez", [](const httplib::Request&, httplib::Response& res) {
    res.set_content("{\"status\":\"alive\"}", "application/json");
  });
  server.Get("/readyz", [this](const httplib::Request&, httplib::Response& res) {
    if (draining) {
      answer_problem(res, std::make_exception_ptr(Overloaded("the server is shutting down")));
      return;
    }
    res.set_content("{\"status\":\"ready\"}", "application/json");
  });
  server.Get("/metrics", [this](const httplib::Request&, httplib::Response& res) {
    res.set_content(metrics.render(admission.running(), admission.waiting(), http.open_connections()),
                    "text/plain; version=0.0.4; charset=utf-8");
  });
}

void App::Impl::add_error_handlers(httplib::Server& server) {
  // httplib calls the error handler for every status >= 400, also for the problems we
  // wrote ourselves; only fill in the ones httplib produced with an empty body.
  server.set_error_handler(httplib::Server::HandlerWithResponse(
      [this](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
    ensure_state(req, res);
    set_cors_headers(req, res);
    const int status = res.status;
    answer_problem(res, transport_error(status));
    if (status >= 400 && status != res.status && res.status == 500) res.status = status;
    return httplib::Server::HandlerResponse::Handled;
  }));
  server.set_exception_handler(
      [this](const httplib::Request& req, httplib::Response& res, std::exception_ptr error) {
        ensure_state(req, res);
        answer_problem(res, error);
      });
}

// The probe listener has its own few threads, short timeouts and only the probe routes, so
// no number of slow or busy connections on the main port delays an orchestrator's probe.
// Its requests are neither logged nor counted in /metrics (probes every few seconds would
// drown the access log); it is meant for the cluster network, not for clients.
void App::Impl::configure_probes() {
  if (settings.probe_port < 0) return;
  probe_http.new_task_queue = [] { return new httplib::ThreadPool(kProbeThreads); };
  probe_http.set_socket_options(reuse_address_only);
  probe_http.set_read_timeout(kProbeTimeoutSeconds);
  probe_http.set_write_timeout(kProbeTimeoutSeconds);
  probe_http.set_keep_alive_timeout(kProbeTimeoutSeconds);
  probe_http.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    t_state = RequestState{&req, request_id_for(req.get_header_value("X-Request-Id")),
                           req.path, Clock::now()};
    res.set_header("X-Request-Id", t_state.id);
    if (req.path != "/livez" && req.path != "/readyz" && req.path != "/metrics") {
      answer_problem(res, std::make_exception_ptr(NotFound(
                              "the probe port serves only /livez, /readyz and /metrics")));
      return httplib::Server::HandlerResponse::Handled;
    }
    if (req.method != "GET" && req.method != "HEAD") {
      res.set_header("Allow", "GET, HEAD");
      res.set_header("Connection", "close");
      answer_problem(res, std::make_exception_ptr(MethodNotAllowed(
                              req.method + " is not allowed on " + req.path + "; use GET, HEAD")));
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  add_probe_routes(probe_http);
  add_error_handlers(probe_http);
}

void App::Impl::set_cors_headers(const httplib::Request& req, httplib::Response& res) const {
  if (!cors.enabled() || !req.has_header("Origin")) return;
  const auto allowed = cors.allow_origin(req.get_header_value("Origin"));
  if (allowed.empty()) return;
  res.set_header("Access-Control-Allow-Origin", allowed);
  if (allowed != "*") res.set_header("Vary", "Origin");
  res.set_header("Access-Control-Expose-Headers", "X-Request-Id, Retry-After");
}

httplib::Server::HandlerResponse App::Impl::pre_routing(const httplib::Request& req,
                                                        httplib::Response& res) {
  using HR = httplib::Server::HandlerResponse;
  t_state = RequestState{&req, request_id_for(req.get_header_value("X-Request-Id")),
                         std::string(kOtherRoute), Clock::now()};
  res.set_header("X-Request-Id", t_state.id);
  set_cors_headers(req, res);

  const auto route = routes.find(req.path);
  // Answering before the body is read leaves it on the socket: close the connection.
  const auto reject = [&](std::exception_ptr error) {
    if (has_body(req)) res.set_header("Connection", "close");
    answer_problem(res, error);
    return HR::Handled;
  };
  if (route == routes.end()) return reject(std::make_exception_ptr(NotFound("no route " + req.path)));
  t_state.route = route->first;

  if (req.method == "OPTIONS") {  // CORS preflight or a plain capability probe; no auth
    res.status = 204;
    res.set_header("Allow", route->second.methods + ", OPTIONS");
    if (res.has_header("Access-Control-Allow-Origin")) {
      res.set_header("Access-Control-Allow-Methods", route->second.methods + ", OPTIONS");
      res.set_header("Access-Control-Allow-Headers",
                     "Authorization, Content-Type, Accept, X-Request-Id");
      res.set_header("Access-Control-Max-Age", "600");
    }
    return HR::Handled;
  }
  const bool method_ok = route->second.methods == "POST"
                             ? req.method == "POST"
                             : (req.method == "GET" || req.method == "HEAD");
  if (!method_ok) {
    res.set_header("Allow", route->second.methods + ", OPTIONS");
    return reject(std::make_exception_ptr(
        MethodNotAllowed(req.method + " is not allowed on " + route->first + "; use " +
                         route->second.methods)));
  }
  if (!route->second.public_route &&
      !bearer_authorized(settings.api_key, req.get_header_value("Authorization"))) {
    res.set_header("WWW-Authenticate", "Bearer realm=\"sketchlift\"");
    return reject(std::make_exception_ptr(
        Unauthorized("this server requires an 'Authorization: Bearer <api key>' header")));
  }
  if (const auto why = ambiguous_framing(req)) {
    res.set_header("Connection", "close");  // where the body ends is unknown: never read on
    answer_problem(res, std::make_exception_ptr(api::ParseError("", *why)));
    return HR::Handled;
  }
  if (req.get_header_value<uint64_t>("Content-Length") > settings.body_limit) {
    return reject(std::make_exception_ptr(api::TooLarge(
        "", "the request body has " + req.get_header_value("Content-Length") +
                " bytes; the limit is " + std::to_string(settings.body_limit))));
  }
  return HR::Unhandled;
}

void App::Impl::answer_problem(httplib::Response& res, std::exception_ptr error) {
  const Problem problem = problem_from_exception(error);
  const std::string& id = t_state.id;
  if (problem.internal) {
    nlohmann::ordered_json line{{"time", utc_now()},
                                {"level", "error"},
                                {"request_id", id},
                                {"message", describe_exception(error)}};
    log->error(line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  }
  res.status = problem.status;
  if (problem.retry_after) res.set_header("Retry-After", std::to_string(settings.retry_after_seconds));
  res.set_content(problem_json(problem, id), std::string(kProblemType));
}

void App::Impl::serve_endpoint(const Endpoint& endpoint, const std::string& body,
                               const httplib::Request& req, httplib::Response& res) {
  try {
    if (draining) throw Overloaded("the server is shutting down; retry on another instance");
    api::RequestContext context;
    std::optional<std::string_view> format;
    const std::string format_param = req.get_param_value("format");
    if (req.has_param("format")) format = format_param;
    context.format = api::negotiate_format(format, req.get_header_value("Accept"));
    if (req.has_param("diagnostics")) {
      if (req.get_param_value("diagnostics") != "svg")
        throw InvalidInput("/diagnostics", "diagnostics must be \"svg\"");
      context.diagnostics_svg = true;
    }
    context.default_max_seconds = settings.default_deadline_seconds;
    context.max_seconds_cap = settings.max_deadline_seconds;
    context.cancel = &cancel;
    context.limits.max_request_memory = settings.max_request_memory;
    context.on_stage = [this](std::string_view stage, double seconds) {
      metrics.add_stage_seconds(stage, seconds);
    };
    // A queued request waits at most one default deadline for a slot.
    const auto wait = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(settings.default_deadline_seconds));
    auto slot = admission.enter(wait);
    if (!slot) {
      throw Overloaded(draining ? "the server is shutting down; retry on another instance"
                                : "every solver slot is busy and the wait queue is full; retry later");
    }
    // Whatever the outcome, the solve's working set is freed before the next request.
    HttpServer::release_memory_after_response();
    api::Encoded out = endpoint(body, req.get_header_value("Content-Type"), context);
    res.status = 200;
    res.set_content(std::move(out.body), out.content_type);
  } catch (...) {
    answer_problem(res, std::current_exception());
  }
}

void App::Impl::log_request(const httplib::Request& req, const httplib::Response& res) {
  const bool known = t_state.request == &req;
  const double seconds =
      known ? std::chrono::duration<double>(Clock::now() - t_state.start).count() : 0.0;
  const std::string route = known ? t_state.route : std::string(kOtherRoute);
  metrics.record_request(route, res.status, seconds);
  if (res.get_header_value("Connection") == "close") HttpServer::close_after_response();
  if (log->should_log(spdlog::level::info)) {
    nlohmann::ordered_json line{{"time", utc_now()},
                                {"level", "info"},
                                {"request_id", res.get_header_value("X-Request-Id")},
                                {"method", req.method},
                                {"route", route},
                                {"path", req.path},
                                {"status", res.status},
                                {"ms", std::round(seconds * 1e4) / 10},
                                {"bytes_in", known ? std::max(t_state.bytes_in, req.body.size()) : req.body.size()},
                                {"bytes_out", res.body.size()},
                                {"remote_addr", req.remote_addr}};
    log->info(line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  }
  t_state = RequestState{};
}

App::App(Settings settings, EndpointTable endpoints)
    : impl_(std::make_unique<Impl>(std::move(settings), std::move(endpoints))) {}

App::~App() = default;

namespace {

/// Binds `server` to host:port (0: any free port); the bound port or -1.
int bind_server(httplib::Server& server, const std::string& host, int port) {
  if (port == 0) return server.bind_to_any_port(host);
  return server.bind_to_port(host, port) ? port : -1;
}

}  // namespace

int App::bind() {
  const Settings& s = impl_->settings;
  const int port = bind_server(impl_->http, s.host, s.port);
  if (port < 0) return -1;
  impl_->http.set_listen_backlog(kListenBacklog);
  if (s.probe_port >= 0) {
    impl_->probe_bound = bind_server(impl_->probe_http, s.host, s.probe_port);
    if (impl_->probe_bound < 0) return -1;
  }
  return port;
}

int App::probe_port() const { return impl_->probe_bound; }

bool App::listen() {
  impl_->listen_called = true;
  httplib::Server& probes = impl_->probe_http;
  if (impl_->probe_bound >= 0) {
    impl_->probe_thread = std::thread([&probes] { probes.listen_after_bind(); });
    // stop() is a no-op before listening has begun: wait for it, so that it cannot miss.
    for (int i = 0; i < 5000 && !probes.is_running(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  // A shutdown() that came first has nothing to stop yet: do not start serving.
  const bool served = impl_->stop_requested ? true : impl_->http.listen_after_bind();
  impl_->listen_returned = true;
  impl_->http.finish_connections();
  if (impl_->probe_thread.joinable()) {
    probes.stop();
    impl_->probe_thread.join();
  }
  return served;
}

void App::begin_drain() {
  impl_->draining = true;
  impl_->admission.close();
}

void App::shutdown() {
  begin_drain();
  const auto grace = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(impl_->settings.drain_grace_seconds));
  if (!impl_->admission.wait_idle(grace)) {
    impl_->log->warn(nlohmann::json{{"time", utc_now()},
                                    {"level", "warn"},
                                    {"message", "drain grace over; cancelling running solves"}}
                         .dump());
    impl_->cancel = true;
    impl_->admission.wait_idle(std::chrono::seconds(60));
  }
  stop_listener();
}

// httplib's stop() does nothing before the accept loop runs, so a shutdown() that lands between
// listen()'s start and the loop's would be lost and listen() would block for ever. Either
// listen() sees stop_requested and never starts the loop, or this sees listen_called and
// waits for the loop to run, then stops it once (a second stop() of a stopped loop asserts).
void App::stop_listener() {
  if (impl_->stop_requested.exchange(true) || !impl_->listen_called) return;
  while (!impl_->listen_returned) {
    if (impl_->http.is_running()) {
      impl_->http.stop();
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

const Metrics& App::metrics() const { return impl_->metrics; }

}  // namespace sketchlift::server
