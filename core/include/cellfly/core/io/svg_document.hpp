#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "cellfly/geometry/vec2.hpp"

namespace cellfly::core {

using geometry::Vec2;

/// A small SVG builder in world coordinates (metres): a fixed world box is mapped onto the
/// canvas with north up (y flipped) and a margin. Styles are plain SVG attribute strings.
class SvgDocument {
 public:
  SvgDocument(Vec2 world_min, Vec2 world_max, double width_px = 900.0, double margin_px = 40.0);

  [[nodiscard]] Vec2 to_screen(const Vec2& world) const;
  [[nodiscard]] double scale() const { return scale_; }  ///< pixels per metre

  void circle(const Vec2& centre, double radius_m, const std::string& style);
  void dot(const Vec2& centre, double radius_px, const std::string& style);
  void line(const Vec2& a, const Vec2& b, const std::string& style);
  void polyline(const std::vector<Vec2>& points, const std::string& style);
  void text(const Vec2& at, const std::string& content, const std::string& style, Vec2 offset_px = {0, 0});
  /// Text placed in pixel coordinates (legends, titles).
  void screen_text(Vec2 px, const std::string& content, const std::string& style);
  void screen_rect(Vec2 px, Vec2 size, const std::string& style);
  void screen_line(Vec2 a, Vec2 b, const std::string& style);
  /// A scale bar with a round length (1, 2 or 5 x 10^k m) in the lower-left corner.
  void scale_bar();
  [[nodiscard]] double width() const { return width_; }
  [[nodiscard]] double height() const { return height_; }

  [[nodiscard]] std::string str() const;

 private:
  Vec2 min_;
  double scale_ = 1.0;
  double margin_ = 40.0;
  double width_ = 900.0;
  double height_ = 900.0;
  double max_y_ = 0.0;
  std::ostringstream body_;
};

/// Escapes &, <, >, " for SVG text and attributes.
std::string xml_escape(const std::string& text);

}  // namespace cellfly::core
