// server/endpoint.h — what a POST route runs: an api/ endpoint function.
#pragma once
#include <functional>
#include <map>
#include <string>
#include <string_view>

#include "api/request_context.h"

namespace sketchlift::server {

/// Same signature as the api/*_endpoint functions, so the server and the CLI call one thing.
using Endpoint = std::function<api::Encoded(std::string_view body, std::string_view content_type,
                                            const api::RequestContext& context)>;

/// POST routes by path ("/v1/quadrangulate"). Tests inject fakes; production uses
/// default_endpoints().
using EndpointTable = std::map<std::string, Endpoint, std::less<>>;

/// The real table (server/endpoints.cpp): every /v1 route the API offers today. Experimental
/// routes (pose-from-gesture) answer 404 problem+json saying why, unless `experimental`.
EndpointTable default_endpoints(bool experimental = false);

}  // namespace sketchlift::server
