// A small SVG 1.1 writer: elements with escaped attribute values and text, numbers in a fixed
// short form, and a stack of open elements so the document is always well-formed XML when it is
// finished. The figures (figures_*.cpp) write through it and nothing else, so every string that
// comes from data (take names, paths, reasons) passes the escaping.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace holostep::figures {

// `text` as XML character data or attribute value: & < > " ' become entities; control
// characters XML 1.0 forbids (below U+0020 except tab, line feed, carriage return) and bytes
// that are not valid UTF-8 become U+FFFD, so any file name can be shown.
std::string escape_xml(std::string_view text);

// A coordinate or length: at most `decimals` decimals, trailing zeros dropped, never "-0";
// non-finite values print as 0 (SVG has no NaN; callers skip such points before).
std::string svg_number(double value, int decimals = 2);

struct SvgAttribute {
  std::string name;
  std::string value;  // raw: escaped when written
};
using SvgAttributes = std::vector<SvgAttribute>;

class SvgWriter {
 public:
  // The root <svg> with its size in pixels and a <title> and <desc> (what and whence).
  SvgWriter(double width_px, double height_px, std::string_view title, std::string_view desc);

  // <tag a="v"/>
  void leaf(std::string_view tag, const SvgAttributes& attributes);
  // <tag a="v"> ... until close()
  void open(std::string_view tag, const SvgAttributes& attributes = {});
  void close();
  // <tag a="v">escaped text</tag> (text, title, tspan)
  void text_element(std::string_view tag, const SvgAttributes& attributes, std::string_view text);
  // <text x y ...>: `anchor` start | middle | end; `extra` is appended (class, fill, ...).
  void text(double x_px, double y_px, std::string_view content, std::string_view anchor = "start",
            double size_px = 12.0, const SvgAttributes& extra = {});

  // Closes every open element and returns the document.
  std::string finish();

 private:
  void start_tag(std::string_view tag, const SvgAttributes& attributes);
  std::string out_;
  std::vector<std::string> open_;
};

}  // namespace holostep::figures
