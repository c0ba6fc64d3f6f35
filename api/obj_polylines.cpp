#include "api/obj_polylines.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <string>
#include <system_error>

#include "api/errors.h"
#include "api/mesh_json.h"
#include "core/errors.h"

namespace sketchlift::api {
namespace {

std::string line_pointer(std::size_t line) { return "/line/" + std::to_string(line); }

/// Splits a line into whitespace-separated tokens (views into the line).
std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

double read_coordinate(std::string_view token, std::size_t line) {
  double x = 0;
  const char* first = token.data();
  if (!token.empty() && token[0] == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, token.data() + token.size(), x);
  if (ec == std::errc::result_out_of_range)
    throw InvalidInput(line_pointer(line), "line " + std::to_string(line) + ": number \"" +
                                               std::string(token) + "\" is out of range");
  if (ec != std::errc() || ptr != token.data() + token.size())
    throw ParseError(line_pointer(line), "line " + std::to_string(line) + ": \"" +
                                             std::string(token) + "\" is not a number");
  if (!std::isfinite(x))
    throw InvalidInput(line_pointer(line), "line " + std::to_string(line) +
                                               ": coordinate is not finite");
  return x;
}

long long read_index(std::string_view token, std::size_t line) {
  const auto slash = token.find('/');
  const std::string_view head = token.substr(0, slash);
  long long i = 0;
  const auto [ptr, ec] = std::from_chars(head.data(), head.data() + head.size(), i);
  if (ec != std::errc() || ptr != head.data() + head.size() || i == 0)
    throw ParseError(line_pointer(line), "line " + std::to_string(line) + ": \"" +
                                             std::string(token) + "\" is not a vertex index");
  return i;
}

}  // namespace

ObjPolylines read_obj_polylines(std::string_view text, const Limits& limits) {
  ObjPolylines out;
  struct PendingLine {
    std::size_t line;
    std::vector<long long> indices;  // 1-based after resolving negatives
  };
  std::vector<PendingLine> lines;
  std::size_t line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const auto nl = text.find('\n', pos);
    std::string_view line =
        text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    line = line.substr(0, line.find('#'));  // a comment runs to the end of its line
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++line_no;
    const auto t = tokens(line);
    if (t.empty()) continue;
    const std::string_view rec = t[0];
    if (rec == "v") {
      if (t.size() < 4)
        throw ParseError(line_pointer(line_no),
                         "line " + std::to_string(line_no) + ": a v record needs x y z");
      if (out.points.size() >= limits.max_points)
        throw TooLarge(line_pointer(line_no), "more than " + std::to_string(limits.max_points) +
                                                  " points (the limit)");
      out.points.emplace_back(read_coordinate(t[1], line_no), read_coordinate(t[2], line_no),
                              read_coordinate(t[3], line_no));
    } else if (rec == "l") {
      if (t.size() < 3)
        throw ParseError(line_pointer(line_no),
                         "line " + std::to_string(line_no) + ": an l record needs 2 or more indices");
      PendingLine p{line_no, {}};
      for (std::size_t k = 1; k < t.size(); ++k) {
        long long i = read_index(t[k], line_no);
        if (i < 0) i = static_cast<long long>(out.points.size()) + 1 + i;  // relative
        if (i < 1)
          throw ParseError(line_pointer(line_no), "line " + std::to_string(line_no) +
                                                      ": index " + std::string(t[k]) +
                                                      " points before the first vertex");
        p.indices.push_back(i);
      }
      lines.push_back(std::move(p));
    } else if (rec == "f" || rec == "p" || rec == "curv" || rec == "curv2" || rec == "surf") {
      throw InvalidInput(line_pointer(line_no),
                         "line " + std::to_string(line_no) + ": \"" + std::string(rec) +
                             "\" records are not accepted; send the curves as l polylines");
    }
    // Everything else (vn, vt, vp, g, o, s, usemtl, mtllib, cstype, deg, ...) is ignored.
  }

  const long long n = static_cast<long long>(out.points.size());
  std::set<std::pair<int, int>> seen;
  for (const PendingLine& p : lines) {
    for (long long i : p.indices)
      if (i > n)
        throw ParseError(line_pointer(p.line), "line " + std::to_string(p.line) + ": index " +
                                                   std::to_string(i) + " is past the last of " +
                                                   std::to_string(n) + " vertices");
    for (std::size_t k = 0; k + 1 < p.indices.size(); ++k) {
      const int a = static_cast<int>(p.indices[k] - 1), b = static_cast<int>(p.indices[k + 1] - 1);
      if (a == b) continue;
      if (!seen.emplace(std::min(a, b), std::max(a, b)).second) continue;
      out.segments.push_back({a, b});
    }
  }

  // Incidence lists in segment order.
  std::vector<std::vector<int>> incident(out.points.size());
  for (std::size_t s = 0; s < out.segments.size(); ++s) {
    incident[out.segments[s][0]].push_back(static_cast<int>(s));
    incident[out.segments[s][1]].push_back(static_cast<int>(s));
  }
  for (const auto& inc : incident) {
    if (inc.size() >= 3) ++out.junctions;
    if (inc.size() == 1) ++out.open_ends;
  }
  std::vector<char> used(out.segments.size(), 0);
  auto other = [&](int s, int p) {
    return out.segments[s][0] == p ? out.segments[s][1] : out.segments[s][0];
  };
  auto walk = [&](int start, int first_segment) {
    Polyline3 chain{out.points[start]};
    int p = start, s = first_segment;
    while (true) {
      used[s] = 1;
      p = other(s, p);
      chain.push_back(out.points[p]);
      if (p == start || incident[p].size() != 2) break;
      const int next = incident[p][0] == s ? incident[p][1] : incident[p][0];
      if (used[next]) break;
      s = next;
    }
    if (out.chains.size() >= limits.max_curves)
      throw TooLarge("", "the polylines form more than " + std::to_string(limits.max_curves) +
                             " curves (the limit)");
    out.chains.push_back(std::move(chain));
  };
  for (std::size_t p = 0; p < incident.size(); ++p)
    if (incident[p].size() != 2)
      for (int s : incident[p])
        if (!used[s]) walk(static_cast<int>(p), s);
  for (std::size_t p = 0; p < incident.size(); ++p)
    for (int s : incident[p])
      if (!used[s]) walk(static_cast<int>(p), s);
  return out;
}

std::string write_obj_mesh(const PolyMesh& mesh) {
  std::string out = "# sketchlift quad mesh\n";
  out.reserve(mesh.vertices.size() * 32 + mesh.faces.size() * 24);
  for (const Vec3& v : mesh.vertices) {
    out += "v ";
    out += format_number(v.x());
    out += ' ';
    out += format_number(v.y());
    out += ' ';
    out += format_number(v.z());
    out += '\n';
  }
  for (const auto& f : mesh.faces) {
    out += 'f';
    for (int i : f) {
      out += ' ';
      out += std::to_string(i + 1);
    }
    out += '\n';
  }
  return out;
}

}  // namespace sketchlift::api
