#include "cellfly/core/io/svg_document.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>

namespace cellfly::core {

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

SvgDocument::SvgDocument(Vec2 world_min, Vec2 world_max, double width_px, double margin_px)
    : min_(world_min), margin_(margin_px), width_(width_px) {
  const Vec2 span = (world_max - world_min).cwiseMax(Vec2(1e-9, 1e-9));
  scale_ = (width_px - 2.0 * margin_px) / span.x();
  height_ = span.y() * scale_ + 2.0 * margin_px;
  max_y_ = world_max.y();
  body_ << std::fixed << std::setprecision(2);
}

Vec2 SvgDocument::to_screen(const Vec2& w) const {
  return {margin_ + (w.x() - min_.x()) * scale_, margin_ + (max_y_ - w.y()) * scale_};
}

void SvgDocument::circle(const Vec2& c, double r, const std::string& style) {
  const Vec2 s = to_screen(c);
  body_ << "<circle cx=\"" << s.x() << "\" cy=\"" << s.y() << "\" r=\"" << r * scale_ << "\" " << style << "/>\n";
}

void SvgDocument::dot(const Vec2& c, double r_px, const std::string& style) {
  const Vec2 s = to_screen(c);
  body_ << "<circle cx=\"" << s.x() << "\" cy=\"" << s.y() << "\" r=\"" << r_px << "\" " << style << "/>\n";
}

void SvgDocument::line(const Vec2& a, const Vec2& b, const std::string& style) {
  screen_line(to_screen(a), to_screen(b), style);
}

void SvgDocument::screen_line(Vec2 a, Vec2 b, const std::string& style) {
  body_ << "<line x1=\"" << a.x() << "\" y1=\"" << a.y() << "\" x2=\"" << b.x() << "\" y2=\"" << b.y() << "\" " << style
        << "/>\n";
}

void SvgDocument::polyline(const std::vector<Vec2>& points, const std::string& style) {
  body_ << "<polyline points=\"";
  for (const Vec2& p : points) {
    const Vec2 s = to_screen(p);
    body_ << s.x() << ',' << s.y() << ' ';
  }
  body_ << "\" fill=\"none\" " << style << "/>\n";
}

void SvgDocument::text(const Vec2& at, const std::string& content, const std::string& style, Vec2 offset) {
  screen_text(to_screen(at) + offset, content, style);
}

void SvgDocument::screen_text(Vec2 px, const std::string& content, const std::string& style) {
  body_ << "<text x=\"" << px.x() << "\" y=\"" << px.y() << "\" " << style << ">" << xml_escape(content) << "</text>\n";
}

void SvgDocument::screen_rect(Vec2 px, Vec2 size, const std::string& style) {
  body_ << "<rect x=\"" << px.x() << "\" y=\"" << px.y() << "\" width=\"" << size.x() << "\" height=\"" << size.y()
        << "\" " << style << "/>\n";
}

void SvgDocument::scale_bar() {
  const double target_m = 0.2 * (width_ - 2.0 * margin_) / scale_;
  const double decade = std::pow(10.0, std::floor(std::log10(target_m)));
  double length_m = decade;
  for (double f : {2.0, 5.0, 10.0}) {
    if (f * decade <= target_m) length_m = f * decade;
  }
  const Vec2 a(margin_, height_ - 0.4 * margin_);
  const Vec2 b(margin_ + length_m * scale_, a.y());
  screen_line(a, b, "stroke=\"#222\" stroke-width=\"3\"");
  screen_line(a - Vec2(0, 5), a + Vec2(0, 5), "stroke=\"#222\" stroke-width=\"2\"");
  screen_line(b - Vec2(0, 5), b + Vec2(0, 5), "stroke=\"#222\" stroke-width=\"2\"");
  std::ostringstream label;
  if (length_m >= 1000.0) {
    label << length_m / 1000.0 << " km";
  } else {
    label << length_m << " m";
  }
  screen_text(b + Vec2(8, 4), label.str(), "font-family=\"sans-serif\" font-size=\"13\" fill=\"#222\"");
}

std::string SvgDocument::str() const {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width_ << "\" height=\"" << height_
      << "\" viewBox=\"0 0 " << width_ << ' ' << height_ << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << body_.str() << "</svg>\n";
  return out.str();
}

}  // namespace cellfly::core
