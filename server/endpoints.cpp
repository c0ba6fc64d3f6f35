// The one place that says which api/ function answers which POST route.
#include "api/build_canvas_endpoint.h"
#include "api/quadrangulate_endpoint.h"
#include "server/endpoint.h"

namespace sketchlift::server {

EndpointTable default_endpoints() {
  EndpointTable table;
  table["/v1/quadrangulate"] = api::quadrangulate_endpoint;
  table["/v1/build-canvas"] = api::build_canvas_endpoint;
  // "/v1/build-canvas" and "/v1/pose-from-gesture" join here when their solvers exist.
  return table;
}

}  // namespace sketchlift::server
