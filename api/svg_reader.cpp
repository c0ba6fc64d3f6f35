// api/svg_reader.cpp — SVG -> Drawing. pugixml holds the tree; the path, points, transform,
// length and viewBox grammars are ours (docs/design/svg.md says why).
#include "api/svg_reader.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "api/errors.h"
#include "core/errors.h"

namespace sketchlift::api {
namespace {

constexpr double kPi = std::numbers::pi;

// ---------------------------------------------------------------------------------------------
// Affine maps: x' = a x + c y + e, y' = b x + d y + f (the SVG matrix(a b c d e f)).
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
  Vec2 operator()(const Vec2& p) const {
    return {a * p.x() + c * p.y() + e, b * p.x() + d * p.y() + f};
  }
  Vec2 linear(const Vec2& v) const { return {a * v.x() + c * v.y(), b * v.x() + d * v.y()}; }
  /// this ∘ o: apply o first.
  Affine operator*(const Affine& o) const {
    return {a * o.a + c * o.b, b * o.a + d * o.b, a * o.c + c * o.d,
            b * o.c + d * o.d, a * o.e + c * o.f + e, b * o.e + d * o.f + f};
  }
  static Affine translate(double tx, double ty) { return {1, 0, 0, 1, tx, ty}; }
  static Affine scale(double sx, double sy) { return {sx, 0, 0, sy, 0, 0}; }
  static Affine rotate(double deg) {
    const double r = deg * kPi / 180.0;
    return {std::cos(r), std::sin(r), -std::sin(r), std::cos(r), 0, 0};
  }
};

// ---------------------------------------------------------------------------------------------
// Grammar failures inside one attribute value; converted to ParseError/InvalidInput with the
// element and attribute by `with_attribute` below (the only place that catches them).
struct GrammarError {
  bool syntax;  // true: ParseError, false: InvalidInput (value out of range)
  std::size_t pos;
  std::string message;
};

bool is_ws(char ch) { return ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r' || ch == '\f'; }
bool is_digit(char ch) { return ch >= '0' && ch <= '9'; }

/// Tokenizer for the SVG number lists of path data, points, transforms and viewBox.
class Scanner {
 public:
  explicit Scanner(std::string_view s) : s_(s) {}

  std::size_t pos() const { return i_; }
  bool end() { ws(); return i_ >= s_.size(); }
  char peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
  void advance() { ++i_; }
  bool pending_comma() const { return comma_; }
  void ws() { while (i_ < s_.size() && is_ws(s_[i_])) ++i_; }

  [[noreturn]] void fail(const std::string& msg) const { throw GrammarError{true, i_, msg}; }

  /// Whether a number starts at the next non-space character.
  bool number_ahead() {
    ws();
    std::size_t j = i_;
    if (j < s_.size() && (s_[j] == '+' || s_[j] == '-')) ++j;
    if (j < s_.size() && is_digit(s_[j])) return true;
    return j + 1 < s_.size() && s_[j] == '.' && is_digit(s_[j + 1]);
  }

  /// One number (SVG/CSS syntax: sign, digits, '.', exponent), then an optional comma-wsp.
  double number() {
    ws();
    const std::size_t start = i_;
    if (!number_ahead()) fail(i_ < s_.size() ? "expected a number" : "expected a number, got the end");
    std::size_t j = i_;
    bool negative = false;
    if (s_[j] == '+' || s_[j] == '-') negative = s_[j++] == '-';
    const std::size_t mantissa = j;
    int int_digits = 0, leading_frac_zeros = 0;
    bool nonzero_int = false, seen_nonzero = false;
    while (j < s_.size() && is_digit(s_[j])) {
      if (s_[j] != '0') nonzero_int = true;
      if (nonzero_int) ++int_digits;
      ++j;
    }
    if (j < s_.size() && s_[j] == '.') {
      ++j;
      while (j < s_.size() && is_digit(s_[j])) {
        if (!nonzero_int && !seen_nonzero) {
          if (s_[j] == '0') ++leading_frac_zeros; else seen_nonzero = true;
        }
        ++j;
      }
    }
    long exponent = 0;
    if (j < s_.size() && (s_[j] == 'e' || s_[j] == 'E')) {
      std::size_t k = j + 1;
      bool eneg = false;
      if (k < s_.size() && (s_[k] == '+' || s_[k] == '-')) eneg = s_[k++] == '-';
      if (k < s_.size() && is_digit(s_[k])) {
        while (k < s_.size() && is_digit(s_[k])) {
          if (exponent < 100000) exponent = exponent * 10 + (s_[k] - '0');
          ++k;
        }
        if (eneg) exponent = -exponent;
        j = k;
      }
    }
    double value = 0;
    const auto [ptr, ec] = std::from_chars(s_.data() + mantissa, s_.data() + j, value);
    if (ec == std::errc::result_out_of_range) {
      // Decimal magnitude decides between underflow (-> 0) and overflow (refused).
      const long magnitude = (nonzero_int ? int_digits : -leading_frac_zeros) + exponent;
      if (magnitude > 0) throw GrammarError{false, start, "number out of range"};
      value = 0;
    } else if (ec != std::errc() || ptr != s_.data() + j) {
      throw GrammarError{true, start, "malformed number"};
    }
    i_ = j;
    comma_ = false;
    ws();
    if (i_ < s_.size() && s_[i_] == ',') {
      comma_ = true;
      ++i_;
      ws();
    }
    return negative ? -value : value;
  }

  /// An arc flag: exactly one character '0' or '1', then an optional comma-wsp.
  bool flag() {
    ws();
    if (i_ >= s_.size() || (s_[i_] != '0' && s_[i_] != '1')) fail("expected an arc flag (0 or 1)");
    const bool v = s_[i_++] == '1';
    comma_ = false;
    ws();
    if (i_ < s_.size() && s_[i_] == ',') {
      comma_ = true;
      ++i_;
      ws();
    }
    return v;
  }

  /// The run of ASCII letters that comes next (possibly empty).
  std::string_view identifier() {
    ws();
    const std::size_t start = i_;
    while (i_ < s_.size() && std::isalpha(static_cast<unsigned char>(s_[i_]))) ++i_;
    return s_.substr(start, i_ - start);
  }

  std::string_view rest() const { return s_.substr(std::min(i_, s_.size())); }

 private:
  std::string_view s_;
  std::size_t i_ = 0;
  bool comma_ = false;
};

// ---------------------------------------------------------------------------------------------
// Per-document state.

struct Viewport {
  double width = 300, height = 150;  // user units, for percentages
};

enum class Paint { unset, none, painted };

struct Style {
  Paint fill = Paint::unset;
  Paint stroke = Paint::unset;
  bool visible = true;
};

std::string_view local_name(const pugi::xml_node& n) {
  std::string_view name = n.name();
  const auto colon = name.rfind(':');
  return colon == std::string_view::npos ? name : name.substr(colon + 1);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_ws(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_ws(s.back())) s.remove_suffix(1);
  return s;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

/// A presentation property: the inline `style` declaration wins over the attribute.
std::optional<std::string_view> property(const pugi::xml_node& n, std::string_view name) {
  std::string_view style = n.attribute("style").value();
  std::optional<std::string_view> found;
  while (!style.empty()) {
    const auto semi = style.find(';');
    std::string_view decl = style.substr(0, semi);
    style = semi == std::string_view::npos ? std::string_view{} : style.substr(semi + 1);
    const auto colon = decl.find(':');
    if (colon == std::string_view::npos) continue;
    if (!iequals(trim(decl.substr(0, colon)), name)) continue;
    std::string_view value = trim(decl.substr(colon + 1));
    if (const auto bang = value.find('!'); bang != std::string_view::npos) value = trim(value.substr(0, bang));
    found = value;  // the last declaration wins
  }
  if (found) return found;
  const pugi::xml_attribute attr = n.attribute(std::string(name).c_str());
  if (attr) return trim(attr.value());
  return std::nullopt;
}

Paint paint_of(std::string_view v, Paint inherited) {
  if (v.empty() || iequals(v, "inherit")) return inherited;
  return iequals(v, "none") ? Paint::none : Paint::painted;
}

class Reader {
 public:
  Reader(std::string_view doc, const SvgReadOptions& options, const Limits& limits)
      : doc_(doc), opt_(options), lim_(limits) {}

  Drawing run();

 private:
  // --- errors -------------------------------------------------------------------------------
  std::size_t line_of(const pugi::xml_node& n) const {
    const auto off = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, n.offset_debug()));
    return 1 + static_cast<std::size_t>(
                   std::count(doc_.begin(), doc_.begin() + std::min(off, doc_.size()), '\n'));
  }
  std::string describe(const pugi::xml_node& n) const {
    std::string s = "<" + std::string(n.name()) + ">";
    if (const char* id = n.attribute("id").value(); *id) s += " id=\"" + std::string(id) + "\"";
    return s + " (line " + std::to_string(line_of(n)) + ")";
  }
  [[noreturn]] void parse_error(const std::string& msg) const { throw ParseError(opt_.pointer, msg); }
  [[noreturn]] void invalid(const pugi::xml_node& n, const std::string& msg) const {
    throw InvalidInput(opt_.pointer, describe(n) + ": " + msg);
  }
  [[noreturn]] void too_large(const std::string& msg) const { throw TooLarge(opt_.pointer, msg); }

  /// Runs `fn` on an attribute value, turning grammar failures into located errors.
  template <class Fn>
  auto with_attribute(const pugi::xml_node& n, const char* attr, std::string_view value, Fn&& fn) {
    try {
      return fn(value);
    } catch (const GrammarError& g) {
      const std::string msg = describe(n) + ", attribute \"" + attr + "\" at character " +
                              std::to_string(g.pos) + ": " + g.message;
      if (g.syntax) throw ParseError(opt_.pointer, msg);
      throw InvalidInput(opt_.pointer, msg);
    }
  }

  // --- attribute values ---------------------------------------------------------------------
  enum class Axis { x, y, other };

  /// A <length> or <percentage> attribute in user units; `fallback` when absent.
  double length(const pugi::xml_node& n, const char* attr, Axis axis, double fallback,
                const Viewport& vp, bool* percent = nullptr) {
    const pugi::xml_attribute a = n.attribute(attr);
    if (!a || trim(a.value()).empty()) return fallback;
    return with_attribute(n, attr, trim(a.value()), [&](std::string_view v) {
      Scanner sc(v);
      const double x = sc.number();
      const std::size_t unit_at = sc.pos();
      std::string_view unit = trim(sc.rest());
      if (sc.pending_comma()) throw GrammarError{true, unit_at, "unexpected ','"};
      double k = 1;
      if (unit.empty() || iequals(unit, "px")) k = 1;
      else if (iequals(unit, "pt")) k = 96.0 / 72.0;
      else if (iequals(unit, "pc")) k = 16;
      else if (iequals(unit, "mm")) k = 96.0 / 25.4;
      else if (iequals(unit, "cm")) k = 96.0 / 2.54;
      else if (iequals(unit, "in")) k = 96;
      else if (iequals(unit, "em")) k = 16;  // font-size is not tracked: the CSS default 16px
      else if (iequals(unit, "ex")) k = 8;
      else if (unit == "%") {
        if (percent) *percent = true;
        const double ref = axis == Axis::x   ? vp.width
                           : axis == Axis::y ? vp.height
                                             : std::sqrt((vp.width * vp.width + vp.height * vp.height) / 2);
        k = ref / 100.0;
      } else {
        throw GrammarError{true, unit_at, "unknown unit \"" + std::string(unit) + "\""};
      }
      const double r = x * k;
      if (!std::isfinite(r)) throw GrammarError{false, 0, "length out of range"};
      return r;
    });
  }

  /// A non-negative length; negative values are refused (SVG: an error).
  double size_length(const pugi::xml_node& n, const char* attr, Axis axis, double fallback,
                     const Viewport& vp, bool* percent = nullptr) {
    const double v = length(n, attr, axis, fallback, vp, percent);
    if (v < 0) invalid(n, std::string("attribute \"") + attr + "\" must not be negative");
    return v;
  }

  Affine transform_of(const pugi::xml_node& n) {
    const pugi::xml_attribute a = n.attribute("transform");
    if (!a) return {};
    return with_attribute(n, "transform", a.value(), [&](std::string_view v) {
      Scanner sc(v);
      Affine m;
      while (true) {
        sc.ws();
        if (sc.peek() == ',') sc.advance();
        if (sc.end()) break;
        const std::size_t at = sc.pos();
        const std::string_view name = sc.identifier();
        if (name.empty()) sc.fail("expected a transform name");
        sc.ws();
        if (sc.peek() != '(') sc.fail("expected '(' after \"" + std::string(name) + "\"");
        sc.advance();
        double args[6];
        int count = 0;
        while (sc.number_ahead()) {
          if (count == 6) sc.fail("too many arguments");
          args[count++] = sc.number();
        }
        sc.ws();
        if (sc.peek() != ')' || sc.pending_comma()) sc.fail("expected ')'");
        sc.advance();
        auto want = [&](std::initializer_list<int> ok) {
          if (std::find(ok.begin(), ok.end(), count) == ok.end())
            throw GrammarError{true, at, "wrong number of arguments to " + std::string(name)};
        };
        Affine t;
        if (name == "matrix") {
          want({6});
          t = {args[0], args[1], args[2], args[3], args[4], args[5]};
        } else if (name == "translate") {
          want({1, 2});
          t = Affine::translate(args[0], count == 2 ? args[1] : 0);
        } else if (name == "scale") {
          want({1, 2});
          t = Affine::scale(args[0], count == 2 ? args[1] : args[0]);
        } else if (name == "rotate") {
          want({1, 3});
          t = Affine::rotate(args[0]);
          if (count == 3)
            t = Affine::translate(args[1], args[2]) * t * Affine::translate(-args[1], -args[2]);
        } else if (name == "skewX") {
          want({1});
          t.c = std::tan(args[0] * kPi / 180.0);
        } else if (name == "skewY") {
          want({1});
          t.b = std::tan(args[0] * kPi / 180.0);
        } else {
          throw GrammarError{true, at, "unknown transform \"" + std::string(name) + "\""};
        }
        m = m * t;
      }
      for (double x : {m.a, m.b, m.c, m.d, m.e, m.f})
        if (!std::isfinite(x)) throw GrammarError{false, 0, "transform out of range"};
      return m;
    });
  }

  struct ViewBox {
    double x, y, w, h;
  };
  /// viewBox: nullopt when absent; w or h == 0 disables rendering (reported via `disabled`).
  std::optional<ViewBox> view_box(const pugi::xml_node& n, bool& disabled) {
    disabled = false;
    const pugi::xml_attribute a = n.attribute("viewBox");
    if (!a || trim(a.value()).empty()) return std::nullopt;
    const ViewBox vb = with_attribute(n, "viewBox", a.value(), [&](std::string_view v) {
      Scanner sc(v);
      ViewBox b{sc.number(), sc.number(), sc.number(), sc.number()};
      if (!sc.end() || sc.pending_comma()) sc.fail("expected exactly 4 numbers");
      return b;
    });
    if (vb.w < 0 || vb.h < 0) invalid(n, "viewBox width and height must not be negative");
    disabled = vb.w == 0 || vb.h == 0;
    return vb;
  }

  /// The viewBox -> viewport map of SVG 1.1 section 7.8 (preserveAspectRatio).
  Affine view_box_map(const pugi::xml_node& n, const ViewBox& vb, double x, double y, double w,
                      double h) {
    std::string_view par = trim(n.attribute("preserveAspectRatio").value());
    if (par.substr(0, 5) == "defer") par = trim(par.substr(5));
    std::string_view align = par.substr(0, par.find_first_of(" \t\n\r"));
    std::string_view meet_slice = trim(par.substr(align.size()));
    if (align.empty()) align = "xMidYMid";
    const bool slice = meet_slice == "slice";
    if (!(meet_slice.empty() || meet_slice == "meet" || slice))
      parse_error(describe(n) + ": bad preserveAspectRatio \"" + std::string(par) + "\"");
    double sx = w / vb.w, sy = h / vb.h;
    double tx = x - vb.x * sx, ty = y - vb.y * sy;
    if (align != "none") {
      if (align.size() != 8 || align[0] != 'x' || align[4] != 'Y')
        parse_error(describe(n) + ": bad preserveAspectRatio \"" + std::string(par) + "\"");
      const std::string_view ax = align.substr(1, 3), ay = align.substr(5, 3);
      auto frac = [&](std::string_view s) {
        if (s == "Min") return 0.0;
        if (s == "Mid") return 0.5;
        if (s == "Max") return 1.0;
        parse_error(describe(n) + ": bad preserveAspectRatio \"" + std::string(par) + "\"");
      };
      const double s = slice ? std::max(sx, sy) : std::min(sx, sy);
      sx = sy = s;
      tx = x - vb.x * s + frac(ax) * (w - vb.w * s);
      ty = y - vb.y * s + frac(ay) * (h - vb.h * s);
    }
    return {sx, 0, 0, sy, tx, ty};
  }

  // --- stroke output ------------------------------------------------------------------------
  void push(const Vec2& q) {
    if (!std::isfinite(q.x()) || !std::isfinite(q.y()))
      invalid(element_, "a coordinate is not finite after transforms (overflow)");
    if (!cur_.empty() && cur_.back() == q) return;
    cur_.push_back(q);
    if (++points_ > lim_.max_points)
      too_large("the drawing has more than " + std::to_string(lim_.max_points) + " points");
  }
  void finish(bool closed) {
    if (closed && cur_.size() > 2 && cur_.back() == cur_.front()) {
      cur_.pop_back();
      --points_;
    }
    if (cur_.size() >= 2) {
      out_.strokes.push_back(std::move(cur_));
      out_.closed.push_back(closed);
      if (out_.strokes.size() > lim_.max_strokes)
        too_large("the drawing has more than " + std::to_string(lim_.max_strokes) + " strokes");
    } else {
      points_ -= cur_.size();
    }
    cur_.clear();
  }

  std::size_t segments(double raw) const {
    const auto cap = static_cast<double>(std::max<std::size_t>(1, opt_.max_segments_per_curve));
    if (!(raw < cap)) return static_cast<std::size_t>(cap);  // also NaN
    return std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(raw)));
  }

  // Curves are flattened in the drawing frame (affine maps keep Béziers Béziers), with the
  // uniform parameter step that bounds the chord error by h^2/8 max|B''| <= tolerance.
  void cubic(const Affine& m, Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3) {
    const Vec2 q0 = m(p0), q1 = m(p1), q2 = m(p2), q3 = m(p3);
    const double bound = std::max((q0 - 2 * q1 + q2).norm(), (q1 - 2 * q2 + q3).norm());
    const std::size_t n = segments(std::sqrt(3.0 * bound / (4.0 * opt_.flatten_tolerance)));
    for (std::size_t i = 1; i <= n; ++i) {
      const double t = static_cast<double>(i) / static_cast<double>(n), s = 1 - t;
      push(i == n ? q3 : Vec2(s * s * s * q0 + 3 * s * s * t * q1 + 3 * s * t * t * q2 + t * t * t * q3));
    }
  }
  void quad(const Affine& m, Vec2 p0, Vec2 p1, Vec2 p2) {
    const Vec2 q0 = m(p0), q1 = m(p1), q2 = m(p2);
    const double bound = (q0 - 2 * q1 + q2).norm();
    const std::size_t n = segments(std::sqrt(bound / (4.0 * opt_.flatten_tolerance)));
    for (std::size_t i = 1; i <= n; ++i) {
      const double t = static_cast<double>(i) / static_cast<double>(n), s = 1 - t;
      push(i == n ? q2 : Vec2(s * s * q0 + 2 * s * t * q1 + t * t * q2));
    }
  }
  /// Elliptical arc by centre: c + R(phi) (rx cos θ, ry sin θ), θ from theta0 over dtheta,
  /// mapped by m. Points after the start. |p''(θ)| <= σmax(L R diag(rx, ry)) bounds the step.
  /// `end` (user space) is the exact last point, so closed shapes close without round-off.
  void arc_center(const Affine& m, Vec2 c, double rx, double ry, double phi, double theta0,
                  double dtheta, const Vec2& end) {
    const double cp = std::cos(phi), sp = std::sin(phi);
    // A = L * R * diag(rx, ry), columns: image of the ellipse's axes.
    const Vec2 ax = m.linear(Vec2(cp * rx, sp * rx)), ay = m.linear(Vec2(-sp * ry, cp * ry));
    const double ssq = ax.squaredNorm() + ay.squaredNorm();
    const double det = ax.x() * ay.y() - ax.y() * ay.x();
    const double sigma = std::sqrt(std::max(0.0, (ssq + std::sqrt(std::max(0.0, ssq * ssq - 4 * det * det))) / 2));
    const std::size_t n = segments(std::abs(dtheta) * std::sqrt(sigma / (8.0 * opt_.flatten_tolerance)));
    const Vec2 mc = m(c);
    for (std::size_t i = 1; i <= n; ++i) {
      if (i == n) {
        push(m(end));
        break;
      }
      const double th = theta0 + dtheta * static_cast<double>(i) / static_cast<double>(n);
      push(mc + std::cos(th) * ax + std::sin(th) * ay);
    }
  }
  /// SVG endpoint arc (implementation notes F.6.5 and F.6.6) from p0 to p1.
  void arc(const Affine& m, Vec2 p0, double rx, double ry, double angle, bool large, bool sweep, Vec2 p1) {
    if (p0 == p1) return;
    rx = std::abs(rx);
    ry = std::abs(ry);
    if (rx == 0 || ry == 0) {
      push(m(p1));
      return;
    }
    const double phi = std::fmod(angle, 360.0) * kPi / 180.0;
    const double cp = std::cos(phi), sp = std::sin(phi);
    const double dx2 = (p0.x() - p1.x()) / 2, dy2 = (p0.y() - p1.y()) / 2;
    const double x1 = cp * dx2 + sp * dy2, y1 = -sp * dx2 + cp * dy2;
    const double lambda = (x1 / rx) * (x1 / rx) + (y1 / ry) * (y1 / ry);
    double coef = 0;
    if (lambda > 1) {
      rx *= std::sqrt(lambda);
      ry *= std::sqrt(lambda);
    } else {
      // (rx²ry² − rx²y1² − ry²x1²) / (rx²y1² + ry²x1²) = (1 − Λ) / Λ, free of overflow.
      coef = std::sqrt(std::max(0.0, (1 - lambda) / lambda));
      if (large == sweep) coef = -coef;
    }
    const double cxp = coef * rx * y1 / ry, cyp = -coef * ry * x1 / rx;
    const Vec2 c(cp * cxp - sp * cyp + (p0.x() + p1.x()) / 2, sp * cxp + cp * cyp + (p0.y() + p1.y()) / 2);
    const Vec2 u((x1 - cxp) / rx, (y1 - cyp) / ry), v((-x1 - cxp) / rx, (-y1 - cyp) / ry);
    const double theta0 = std::atan2(u.y(), u.x());
    double dtheta = std::atan2(u.x() * v.y() - u.y() * v.x(), u.x() * v.x() + u.y() * v.y());
    if (!sweep && dtheta > 0) dtheta -= 2 * kPi;
    if (sweep && dtheta < 0) dtheta += 2 * kPi;
    arc_center(m, c, rx, ry, phi, theta0, dtheta, p1);
  }

  // --- geometry elements --------------------------------------------------------------------
  void path(const pugi::xml_node& n, const Affine& m) {
    with_attribute(n, "d", n.attribute("d").value(), [&](std::string_view d) {
      Scanner sc(d);
      Vec2 cp(0, 0), start(0, 0), last_c2(0, 0), last_q(0, 0);
      char prev = 0;
      bool open = false;
      auto begin = [&] {
        if (!open) {
          cur_.clear();
          push(m(cp));
          open = true;
        }
      };
      auto pt = [&](bool rel) {
        const double x = sc.number();
        const double y = sc.number();
        return rel ? Vec2(cp + Vec2(x, y)) : Vec2(x, y);
      };
      bool first = true;
      while (!sc.end()) {
        if (sc.pending_comma()) sc.fail("unexpected ',' before a command");
        const char cmd = sc.peek();
        if (!std::isalpha(static_cast<unsigned char>(cmd))) sc.fail("expected a path command");
        if (first && cmd != 'M' && cmd != 'm') sc.fail("path data must begin with M or m");
        first = false;
        sc.advance();
        const char upper = static_cast<char>(std::toupper(static_cast<unsigned char>(cmd)));
        const bool rel = cmd != upper;
        if (upper == 'Z') {
          if (open) finish(true);
          open = false;
          cp = start;
          prev = 'Z';
          continue;
        }
        if (std::string_view("MLHVCSQTA").find(upper) == std::string_view::npos)
          throw GrammarError{true, sc.pos() - 1, std::string("unknown path command '") + cmd + "'"};
        char op = upper;
        do {
          switch (op) {
            case 'M': {
              const Vec2 p = pt(rel);
              if (open) finish(false);
              open = false;
              cp = start = p;
              begin();
              op = 'L';  // further pairs are implicit lineto (relative when m)
              prev = 'M';
              continue;
            }
            case 'L': { const Vec2 p = pt(rel); begin(); push(m(p)); cp = p; break; }
            case 'H':
            case 'V': {
              const int axis = op == 'H' ? 0 : 1;
              const double v = sc.number();
              begin();
              cp[axis] = rel ? cp[axis] + v : v;
              push(m(cp));
              break;
            }
            case 'C':
            case 'S': {
              // S reflects the previous cubic's second control point (or starts at cp).
              const Vec2 c1 = op == 'C'                         ? pt(rel)
                              : (prev == 'C' || prev == 'S') ? Vec2(2 * cp - last_c2)
                                                                : cp;
              const Vec2 c2 = pt(rel), p = pt(rel);
              begin();
              cubic(m, cp, c1, c2, p);
              last_c2 = c2;
              cp = p;
              break;
            }
            case 'Q':
            case 'T': {
              // T reflects the previous quadratic's control point (or starts at cp).
              const Vec2 c = op == 'Q'                         ? pt(rel)
                             : (prev == 'Q' || prev == 'T') ? Vec2(2 * cp - last_q)
                                                               : cp;
              const Vec2 p = pt(rel);
              begin();
              quad(m, cp, c, p);
              last_q = c;
              cp = p;
              break;
            }
            case 'A': {
              const double rx = sc.number(), ry = sc.number(), angle = sc.number();
              const bool large = sc.flag(), sweep = sc.flag();
              const Vec2 p = pt(rel);
              begin();
              arc(m, cp, rx, ry, angle, large, sweep, p);
              cp = p;
              break;
            }
          }
          prev = op;
        } while (sc.number_ahead());
      }
      if (sc.pending_comma()) sc.fail("trailing ','");
      if (open) finish(false);
      return 0;
    });
  }

  void points_shape(const pugi::xml_node& n, const Affine& m, bool closed) {
    with_attribute(n, "points", n.attribute("points").value(), [&](std::string_view v) {
      Scanner sc(v);
      cur_.clear();
      while (!sc.end()) {
        const double x = sc.number();
        if (!sc.number_ahead()) sc.fail("odd number of coordinates");
        push(m(Vec2(x, sc.number())));
      }
      if (sc.pending_comma()) sc.fail("trailing ','");
      finish(closed);
      return 0;
    });
  }

  void rect(const pugi::xml_node& n, const Affine& m, const Viewport& vp) {
    const double x = length(n, "x", Axis::x, 0, vp), y = length(n, "y", Axis::y, 0, vp);
    const double w = size_length(n, "width", Axis::x, 0, vp), h = size_length(n, "height", Axis::y, 0, vp);
    const bool has_rx = n.attribute("rx") && !iequals(trim(n.attribute("rx").value()), "auto");
    const bool has_ry = n.attribute("ry") && !iequals(trim(n.attribute("ry").value()), "auto");
    double rx = has_rx ? size_length(n, "rx", Axis::x, 0, vp) : 0;
    double ry = has_ry ? size_length(n, "ry", Axis::y, 0, vp) : 0;
    if (has_rx && !has_ry) ry = rx;
    if (has_ry && !has_rx) rx = ry;
    if (w == 0 || h == 0) return;  // SVG: disables rendering
    rx = std::min(rx, w / 2);
    ry = std::min(ry, h / 2);
    cur_.clear();
    if (rx == 0 || ry == 0) {
      for (const Vec2& p : {Vec2(x, y), Vec2(x + w, y), Vec2(x + w, y + h), Vec2(x, y + h)}) push(m(p));
    } else {
      push(m(Vec2(x + rx, y)));
      push(m(Vec2(x + w - rx, y)));
      arc_center(m, Vec2(x + w - rx, y + ry), rx, ry, 0, -kPi / 2, kPi / 2, Vec2(x + w, y + ry));
      push(m(Vec2(x + w, y + h - ry)));
      arc_center(m, Vec2(x + w - rx, y + h - ry), rx, ry, 0, 0, kPi / 2, Vec2(x + w - rx, y + h));
      push(m(Vec2(x + rx, y + h)));
      arc_center(m, Vec2(x + rx, y + h - ry), rx, ry, 0, kPi / 2, kPi / 2, Vec2(x, y + h - ry));
      push(m(Vec2(x, y + ry)));
      arc_center(m, Vec2(x + rx, y + ry), rx, ry, 0, kPi, kPi / 2, Vec2(x + rx, y));
    }
    finish(true);
  }

  void ellipse(const pugi::xml_node& n, const Affine& m, const Viewport& vp, bool circle) {
    const double cx = length(n, "cx", Axis::x, 0, vp), cy = length(n, "cy", Axis::y, 0, vp);
    double rx, ry;
    if (circle) {
      rx = ry = size_length(n, "r", Axis::other, 0, vp);
    } else {
      const bool has_rx = n.attribute("rx") && !iequals(trim(n.attribute("rx").value()), "auto");
      const bool has_ry = n.attribute("ry") && !iequals(trim(n.attribute("ry").value()), "auto");
      rx = has_rx ? size_length(n, "rx", Axis::x, 0, vp) : 0;
      ry = has_ry ? size_length(n, "ry", Axis::y, 0, vp) : 0;
      if (has_rx && !has_ry) ry = rx;
      if (has_ry && !has_rx) rx = ry;
    }
    if (rx == 0 || ry == 0) return;
    cur_.clear();
    push(m(Vec2(cx + rx, cy)));
    arc_center(m, Vec2(cx, cy), rx, ry, 0, 0, 2 * kPi, Vec2(cx + rx, cy));
    finish(true);
  }

  void line(const pugi::xml_node& n, const Affine& m, const Viewport& vp) {
    cur_.clear();
    push(m(Vec2(length(n, "x1", Axis::x, 0, vp), length(n, "y1", Axis::y, 0, vp))));
    push(m(Vec2(length(n, "x2", Axis::x, 0, vp), length(n, "y2", Axis::y, 0, vp))));
    finish(false);
  }

  // --- the tree -----------------------------------------------------------------------------
  void render(const pugi::xml_node& n, const Affine& parent, const Style& inherited,
              const Viewport& vp, std::size_t depth, const pugi::xml_node* use_site = nullptr);
  void render_children(const pugi::xml_node& n, const Affine& m, const Style& s, const Viewport& vp,
                       std::size_t depth) {
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling())
      if (c.type() == pugi::node_element) render(c, m, s, vp, depth + 1);
  }
  /// Establishes the viewport of an <svg> (or a used <symbol>): returns false when disabled.
  bool viewport(const pugi::xml_node& n, const pugi::xml_node* size_from, Affine& m, Viewport& vp,
                bool outermost);

  std::string_view doc_;
  const SvgReadOptions& opt_;
  const Limits& lim_;
  Drawing out_;
  Polyline2 cur_;
  std::size_t points_ = 0;
  std::size_t instances_ = 0;
  pugi::xml_node element_;
  std::unordered_map<std::string_view, pugi::xml_node> ids_;
  std::vector<pugi::xml_node> use_stack_;
};

bool Reader::viewport(const pugi::xml_node& n, const pugi::xml_node* size_from, Affine& m,
                      Viewport& vp, bool outermost) {
  bool disabled = false;
  const std::optional<ViewBox> vb = view_box(n, disabled);
  const pugi::xml_node& sized = size_from ? *size_from : n;
  double w, h, x = 0, y = 0;
  if (outermost) {
    // Absent or percentage sizes have no parent to refer to: they take the viewBox size
    // (scaled by the percentage), else the CSS default object size 300 x 150.
    bool wp = false, hp = false;
    const Viewport unit{100, 100};
    const bool has_w = sized.attribute("width") && !iequals(trim(sized.attribute("width").value()), "auto");
    const bool has_h = sized.attribute("height") && !iequals(trim(sized.attribute("height").value()), "auto");
    w = has_w ? size_length(sized, "width", Axis::x, 0, unit, &wp) : 0;
    h = has_h ? size_length(sized, "height", Axis::y, 0, unit, &hp) : 0;
    const double auto_w = vb && !disabled ? vb->w : 300, auto_h = vb && !disabled ? vb->h : 150;
    if (wp) w = auto_w * w / 100;
    if (hp) h = auto_h * h / 100;
    if (!has_w && !has_h) {
      w = auto_w;
      h = auto_h;
    } else if (!has_w) {
      w = vb && !disabled ? h * vb->w / vb->h : 300;
    } else if (!has_h) {
      h = vb && !disabled ? w * vb->h / vb->w : 150;
    }
    out_.viewport = {0, 0, w, h};
  } else {
    if (!size_from) {  // a used <symbol>: <use>'s x, y are already applied
      x = length(n, "x", Axis::x, 0, vp);
      y = length(n, "y", Axis::y, 0, vp);
    }
    w = size_length(sized, "width", Axis::x, vp.width, vp);
    h = size_length(sized, "height", Axis::y, vp.height, vp);
  }
  if (disabled || w == 0 || h == 0) return false;
  if (vb) {
    m = m * view_box_map(n, *vb, x, y, w, h);
    vp = {vb->w, vb->h};
  } else {
    m = m * Affine::translate(x, y);
    vp = {w, h};
  }
  return true;
}

void Reader::render(const pugi::xml_node& n, const Affine& parent, const Style& inherited,
                    const Viewport& vp, std::size_t depth, const pugi::xml_node* use_site) {
  if (depth > lim_.max_svg_depth)
    too_large("SVG nesting (through <use>) is deeper than " + std::to_string(lim_.max_svg_depth));
  if (++instances_ > lim_.max_svg_elements)
    too_large("the SVG expands (through <use>) to more than " + std::to_string(lim_.max_svg_elements) +
              " elements");
  const std::string_view name = local_name(n);
  if (const auto d = property(n, "display"); d && iequals(*d, "none")) return;
  Style s = inherited;
  if (const auto v = property(n, "fill")) s.fill = paint_of(*v, s.fill);
  if (const auto v = property(n, "stroke")) s.stroke = paint_of(*v, s.stroke);
  if (const auto v = property(n, "visibility")) {
    if (iequals(*v, "hidden") || iequals(*v, "collapse")) s.visible = false;
    else if (iequals(*v, "visible")) s.visible = true;
  }
  Affine m = parent * transform_of(n);
  Viewport inner = vp;
  element_ = n;

  if (name == "svg" || (name == "symbol" && use_site)) {
    if (!viewport(n, name == "symbol" ? use_site : nullptr, m, inner, depth == 1)) return;
    render_children(n, m, s, inner, depth);
    return;
  }
  if (name == "g" || name == "a") {
    render_children(n, m, s, vp, depth);
    return;
  }
  if (name == "switch") {
    // The first child whose conditions hold; we satisfy no extension and no language test.
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling()) {
      if (c.type() != pugi::node_element || c.attribute("requiredExtensions") || c.attribute("systemLanguage"))
        continue;
      render(c, m, s, vp, depth + 1);
      break;
    }
    return;
  }
  if (name == "use") {
    const char* href = n.attribute("href").value();
    if (!*href) href = n.attribute("xlink:href").value();
    std::string_view ref = trim(href);
    if (ref.size() < 2 || ref[0] != '#') return;  // external references are never followed
    const auto it = ids_.find(ref.substr(1));
    if (it == ids_.end()) return;
    const pugi::xml_node target = it->second;
    if (std::find(use_stack_.begin(), use_stack_.end(), target) != use_stack_.end())
      invalid(n, "<use> refers (indirectly) to itself");
    for (pugi::xml_node a = n; a; a = a.parent())
      if (a == target) invalid(n, "<use> refers to its own ancestor");
    m = m * Affine::translate(length(n, "x", Axis::x, 0, vp), length(n, "y", Axis::y, 0, vp));
    use_stack_.push_back(target);
    render(target, m, s, vp, depth + 1, &n);
    use_stack_.pop_back();
    return;
  }
  const bool shape = name == "path" || name == "rect" || name == "circle" || name == "ellipse" ||
                     name == "line" || name == "polyline" || name == "polygon";
  if (!shape || !s.visible) return;  // text, image, defs, clipPath, mask, style, ...: ignored
  const bool fill_only =
      s.stroke == Paint::none || (s.stroke == Paint::unset && s.fill == Paint::painted);
  if (fill_only && !opt_.include_filled) return;
  if (name == "path") path(n, m);
  else if (name == "rect") rect(n, m, vp);
  else if (name == "circle") ellipse(n, m, vp, true);
  else if (name == "ellipse") ellipse(n, m, vp, false);
  else if (name == "line") line(n, m, vp);
  else points_shape(n, m, name == "polygon");
}

Drawing Reader::run() {
  if (!(opt_.flatten_tolerance > 0) || !std::isfinite(opt_.flatten_tolerance))
    throw InvalidInput(opt_.pointer, "flatten_tolerance must be a positive finite number");
  pugi::xml_document xml;
  // parse_doctype keeps the DOCTYPE as a node so that entity declarations can be refused;
  // pugixml never expands entities other than the five predefined ones and character refs.
  const unsigned flags = pugi::parse_default | pugi::parse_doctype;
  const pugi::xml_parse_result r = xml.load_buffer(doc_.data(), doc_.size(), flags, pugi::encoding_auto);
  if (!r) {
    const auto off = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, r.offset));
    const auto line = 1 + std::count(doc_.begin(), doc_.begin() + std::min(off, doc_.size()), '\n');
    parse_error(std::string("malformed SVG (XML): ") + r.description() + " at line " + std::to_string(line));
  }
  for (pugi::xml_node c = xml.first_child(); c; c = c.next_sibling()) {
    if (c.type() != pugi::node_doctype) continue;
    const std::string_view dt = c.value();
    if (dt.find("<!ENTITY") != std::string_view::npos)
      parse_error("the DOCTYPE declares entities; documents with entity declarations are refused");
  }
  const pugi::xml_node root = xml.document_element();
  if (!root || local_name(root) != "svg")
    parse_error(std::string("the root element is <") + (root ? root.name() : "") + ">, expected <svg>");

  // Iterative walk (no recursion on hostile depth): count, measure depth, index ids.
  std::size_t elements = 0, depth = 1;
  for (pugi::xml_node n = root; n;) {
    if (n.type() == pugi::node_element) {
      if (++elements > lim_.max_svg_elements)
        too_large("the SVG has more than " + std::to_string(lim_.max_svg_elements) + " elements");
      if (depth > lim_.max_svg_depth)
        too_large("the SVG nests deeper than " + std::to_string(lim_.max_svg_depth) + " elements");
      if (const char* id = n.attribute("id").value(); *id) ids_.emplace(id, n);
    }
    if (n.type() == pugi::node_element && n.first_child()) {
      n = n.first_child();
      ++depth;
      continue;
    }
    while (n && n != root && !n.next_sibling()) {
      n = n.parent();
      --depth;
    }
    if (!n || n == root) break;
    n = n.next_sibling();
  }
  render(root, Affine{}, Style{}, Viewport{}, 1);
  return std::move(out_);
}

}  // namespace

Drawing read_svg(std::string_view document, const SvgReadOptions& options, const Limits& limits) {
  return Reader(document, options, limits).run();
}

}  // namespace sketchlift::api
