// The one place that says which api/ function answers which POST route.
#include "api/build_canvas_endpoint.h"
#include "api/pose_from_gesture_endpoint.h"
#include "api/quadrangulate_endpoint.h"
#include "server/endpoint.h"
#include "server/problem.h"

namespace sketchlift::server {
namespace {

/// The answer of an experimental route on a server that does not serve it.
Endpoint experimental_off(std::string route, std::string why) {
  return [route = std::move(route), why = std::move(why)](std::string_view, std::string_view,
                                                          const api::RequestContext&) -> api::Encoded {
    throw NotFound("POST " + route + " is experimental and off on this server: " + why +
                   ". Start the server with --experimental to serve it anyway.");
  };
}

}  // namespace

EndpointTable default_endpoints(bool experimental) {
  EndpointTable table;
  table["/v1/quadrangulate"] = api::quadrangulate_endpoint;
  table["/v1/build-canvas"] = api::build_canvas_endpoint;
  table["/v1/pose-from-gesture"] =
      experimental ? Endpoint(api::pose_from_gesture_endpoint)
                   : experimental_off("/v1/pose-from-gesture",
                                      "on the ground-truth suite its poses are still farther from "
                                      "the drawn pose than the bind pose is (docs/design/gesture.md)");
  return table;
}

}  // namespace sketchlift::server
