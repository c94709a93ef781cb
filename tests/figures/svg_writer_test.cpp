// The SVG writer: whatever a take name or path holds, the text written is well-formed XML (the
// figures test parses every figure with Python's xml.etree as well).
#include "analysis/figures/svg_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace holostep::figures {
namespace {

const std::string kFffd = "\xEF\xBF\xBD";

TEST(SvgEscape, MarkupCharactersBecomeEntities) {
  EXPECT_EQ(escape_xml("a&b<c>d\"e'f"), "a&amp;b&lt;c&gt;d&quot;e&apos;f");
  EXPECT_EQ(escape_xml("&amp;"), "&amp;amp;");  // escaped again, not taken as an entity
  EXPECT_EQ(escape_xml(""), "");
  EXPECT_EQ(escape_xml("plain take 131_02"), "plain take 131_02");
}

TEST(SvgEscape, ForbiddenControlCharactersAreReplaced) {
  EXPECT_EQ(escape_xml(std::string("a\x01"
                                   "b",
                                   3)),
            "a" + kFffd + "b");
  EXPECT_EQ(escape_xml(std::string("a\0b", 3)), "a" + kFffd + "b");
  EXPECT_EQ(escape_xml("\x1F"), kFffd);
  // Tab, line feed and carriage return are XML characters.
  EXPECT_EQ(escape_xml("a\tb\nc\rd"), "a\tb\nc\rd");
}

TEST(SvgEscape, ValidUtf8IsKeptInvalidBytesAreReplaced) {
  EXPECT_EQ(escape_xml("\xCE\xB3 = 45\xC2\xB0"), "\xCE\xB3 = 45\xC2\xB0");  // γ = 45°
  EXPECT_EQ(escape_xml("\xF0\x9F\x91\xA3"), "\xF0\x9F\x91\xA3");            // U+1F463 footprints
  EXPECT_EQ(escape_xml("a\xFF"
                       "b"),
            "a" + kFffd + "b");                                              // never valid
  EXPECT_EQ(escape_xml("\xC3"), kFffd);                                      // truncated
  EXPECT_EQ(escape_xml("\xC0\xAF"), kFffd + kFffd);                          // overlong '/'
  EXPECT_EQ(escape_xml("\xED\xA0\x80"), kFffd + kFffd + kFffd);              // a surrogate
  EXPECT_EQ(escape_xml("\xEF\xBF\xBE"), kFffd + kFffd + kFffd);              // U+FFFE
  EXPECT_EQ(escape_xml("\xF4\x90\x80\x80"), kFffd + kFffd + kFffd + kFffd);  // > U+10FFFF
}

TEST(SvgNumber, ShortFixedFormNeverNegativeZero) {
  EXPECT_EQ(svg_number(1.0), "1");
  EXPECT_EQ(svg_number(1.5), "1.5");
  EXPECT_EQ(svg_number(1.23456), "1.23");
  EXPECT_EQ(svg_number(-0.001), "0");
  EXPECT_EQ(svg_number(-0.0), "0");
  EXPECT_EQ(svg_number(-2.5), "-2.5");
  EXPECT_EQ(svg_number(0.000212, 6), "0.000212");
  EXPECT_EQ(svg_number(100.0, 0), "100");
  EXPECT_EQ(svg_number(std::nan(""), 2), "0");
}

TEST(SvgWriter, EscapesAttributesAndTextAndClosesWhatIsOpen) {
  SvgWriter svg(100, 50, "Take <a&b>", "desc \"q\"");
  svg.open("g", {{"class", "panel"}, {"data-take", "x\"y<z"}});
  svg.text(1, 2, "5 < 6 & 7 > 3");
  svg.leaf("rect", {{"x", "0"}});
  const std::string doc = svg.finish();
  EXPECT_EQ(doc.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n", 0), 0u);
  EXPECT_NE(doc.find("<title>Take &lt;a&amp;b&gt;</title>"), std::string::npos);
  EXPECT_NE(doc.find("<desc>desc &quot;q&quot;</desc>"), std::string::npos);
  EXPECT_NE(doc.find("data-take=\"x&quot;y&lt;z\""), std::string::npos);
  EXPECT_NE(doc.find(">5 &lt; 6 &amp; 7 &gt; 3</text>"), std::string::npos);
  // finish() closed the group and the root, innermost first.
  const auto g = doc.rfind("</g>");
  const auto root = doc.rfind("</svg>");
  ASSERT_NE(g, std::string::npos);
  ASSERT_NE(root, std::string::npos);
  EXPECT_LT(g, root);
  EXPECT_EQ(doc.substr(root), "</svg>\n");
}

}  // namespace
}  // namespace holostep::figures
