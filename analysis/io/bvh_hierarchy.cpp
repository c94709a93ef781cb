#include "analysis/io/bvh_hierarchy.h"

#include <algorithm>
#include <optional>
#include <string_view>

#include "analysis/io/ascii_case.h"

namespace holostep::io::bvh {
namespace {

struct Token {
  std::string_view text;
  std::size_t line = 0;
  std::size_t column = 0;
};

// Tokens of the hierarchy, one line at a time, so each keyword can check what else is on its line
// (CHANNELS and OFFSET carry their values on the same line in every exporter we know).
class TokenStream {
 public:
  explicit TokenStream(text::LineCursor& cursor) : cursor_(cursor) {}

  // Next token, or nullopt at end of file.
  std::optional<Token> next() {
    while (index_ >= fields_.size()) {
      text::Line line;
      if (!cursor_.next(line)) return std::nullopt;
      fields_ = text::split_whitespace(line.text);
      line_ = line.number;
      index_ = 0;
    }
    const text::Field& f = fields_[index_++];
    return Token{f.text, line_, f.column};
  }
  // The rest of the current line, consumed.
  std::vector<Token> rest_of_line() {
    std::vector<Token> out;
    for (; index_ < fields_.size(); ++index_) {
      out.push_back({fields_[index_].text, line_, fields_[index_].column});
    }
    return out;
  }
  std::size_t line() const { return line_; }

 private:
  text::LineCursor& cursor_;
  std::vector<text::Field> fields_;
  std::size_t index_ = 0;
  std::size_t line_ = 0;
};

std::optional<Channel> channel_from(std::string_view name) {
  static constexpr std::pair<std::string_view, Channel> kNames[] = {
      {"Xposition", Channel::kXposition}, {"Yposition", Channel::kYposition},
      {"Zposition", Channel::kZposition}, {"Xrotation", Channel::kXrotation},
      {"Yrotation", Channel::kYrotation}, {"Zrotation", Channel::kZrotation}};
  for (const auto& [text, channel] : kNames) {
    if (ascii_iequal(name, text)) return channel;
  }
  return std::nullopt;
}

class Parser {
 public:
  Parser(const std::string& path, text::LineCursor& cursor)
      : path_(path), cursor_(cursor), tokens_(cursor) {}

  Result<Hierarchy> run() {
    auto first = tokens_.next();
    if (!first || !ascii_iequal(first->text, "HIERARCHY")) {
      const std::size_t line = first ? first->line : cursor_.last_number() + 1;
      return error(line, "expected 'HIERARCHY' as the first word of the file");
    }
    while (true) {
      auto t = tokens_.next();
      if (!t) return truncated();
      if (ascii_iequal(t->text, "MOTION")) {
        if (!open_.empty()) {
          const Joint& j = h_.joints[open_.back()];
          return error(t->line, "unbalanced braces: MOTION reached with " +
                                    std::to_string(open_.size()) + " block(s) still open ('" +
                                    j.name + "' opened at line " + std::to_string(j.line) + ")");
        }
        if (h_.joints.empty()) return error(t->line, "HIERARCHY has no ROOT joint");
        return std::move(h_);
      }
      if (auto r = keyword(*t); !r) return r.error();
    }
  }

 private:
  ReadError error(std::size_t line, const std::string& reason) const {
    return ReadError{path_, text::at_line(line), reason};
  }
  ReadError error_at(const Token& t, const std::string& reason) const {
    return ReadError{path_, text::at_line_column(t.line, t.column), reason};
  }
  ReadError truncated() const {
    std::string reason = "truncated: file ends inside the HIERARCHY";
    if (!open_.empty()) {
      reason += " with " + std::to_string(open_.size()) + " block(s) still open";
    }
    return error(cursor_.last_number(), reason + " (no MOTION section)");
  }

  Result<bool> keyword(const Token& t) {
    if (ascii_iequal(t.text, "ROOT") || ascii_iequal(t.text, "JOINT")) return begin_joint(t, false);
    if (ascii_iequal(t.text, "End")) return begin_joint(t, true);
    if (t.text == "{") {
      if (!awaiting_brace_)
        return error_at(t, "unexpected '{' (not after ROOT, JOINT or End Site)");
      awaiting_brace_ = false;
      open_.push_back(static_cast<int>(h_.joints.size()) - 1);
      return true;
    }
    if (awaiting_brace_) {
      return error_at(
          t, "expected '{' after '" + h_.joints.back().name + "', found " + text::quote(t.text));
    }
    if (t.text == "}") {
      if (open_.empty()) return error_at(t, "unbalanced braces: '}' without a matching '{'");
      open_.pop_back();
      return true;
    }
    if (open_.empty()) {
      return error_at(t, "expected ROOT, found " + text::quote(t.text) + " outside any joint");
    }
    Joint& j = h_.joints[open_.back()];
    if (ascii_iequal(t.text, "OFFSET")) return offset(t, j);
    if (ascii_iequal(t.text, "CHANNELS")) return channels(t, j);
    return error_at(t, "unexpected " + text::quote(t.text) + " in joint '" + j.name +
                           "' (expected OFFSET, CHANNELS, JOINT, End Site or '}')");
  }

  Result<bool> begin_joint(const Token& t, bool end_site) {
    const bool root = ascii_iequal(t.text, "ROOT");
    if (!root && open_.empty()) {
      return error_at(t, text::quote(t.text) + " outside any ROOT block");
    }
    if (root && !open_.empty()) return error_at(t, "ROOT inside another joint");
    if (!open_.empty() && h_.joints[open_.back()].end_site) {
      return error_at(t, "End Site blocks cannot contain joints");
    }
    auto rest = tokens_.rest_of_line();
    // A '{' on the same line as the name is legal; hand it back to the brace logic.
    const bool brace_on_line = !rest.empty() && rest.back().text == "{";
    if (brace_on_line) rest.pop_back();
    Joint j;
    j.line = t.line;
    j.end_site = end_site;
    j.parent = open_.empty() ? -1 : open_.back();
    if (end_site) {
      if (rest.size() != 1 || !ascii_iequal(rest[0].text, "Site")) {
        return error_at(t, "expected 'End Site'");
      }
      const std::string base = h_.joints[j.parent].name + "_End";
      j.name = base;
      for (int n = 2; std::any_of(h_.joints.begin(), h_.joints.end(),
                                  [&](const Joint& o) { return o.name == j.name; });
           ++n) {
        j.name = base + std::to_string(n);
      }
    } else {
      if (rest.empty()) return error_at(t, std::string(t.text) + " without a name");
      // Some exporters put spaces in names; keep the whole rest of the line.
      const char* begin = rest.front().text.data();
      const char* end = rest.back().text.data() + rest.back().text.size();
      j.name.assign(begin, end);
    }
    h_.joints.push_back(std::move(j));
    awaiting_brace_ = true;
    if (brace_on_line) {
      awaiting_brace_ = false;
      open_.push_back(static_cast<int>(h_.joints.size()) - 1);
    }
    return true;
  }

  Result<bool> offset(const Token& t, Joint& j) {
    const auto values = tokens_.rest_of_line();
    if (values.size() != 3) {
      return error_at(t, "OFFSET of '" + j.name + "' needs 3 numbers on its line, found " +
                             std::to_string(values.size()));
    }
    for (int k = 0; k < 3; ++k) {
      const text::Number n = text::parse_number(values[k].text);
      if (n.status != text::NumberStatus::kOk) {
        return text::number_error(path_, values[k].line, {values[k].text, values[k].column},
                                  n.status, "OFFSET of '" + j.name + "'");
      }
      j.offset[k] = n.value;
    }
    return true;
  }

  Result<bool> channels(const Token& t, Joint& j) {
    if (j.end_site) return error_at(t, "End Site '" + j.name + "' cannot have CHANNELS");
    if (!j.channels.empty()) return error_at(t, "second CHANNELS line for '" + j.name + "'");
    const auto rest = tokens_.rest_of_line();
    const auto count = rest.empty() ? std::nullopt : text::parse_integer(rest[0].text);
    if (!count || *count < 0 || *count > 6) {
      return error_at(t, "CHANNELS of '" + j.name + "' must start with a count from 0 to 6");
    }
    if (static_cast<long>(rest.size()) - 1 != *count) {
      return error_at(t, "CHANNELS of '" + j.name + "' says " + std::to_string(*count) +
                             " but lists " + std::to_string(rest.size() - 1) + " channel names");
    }
    for (std::size_t i = 1; i < rest.size(); ++i) {
      const auto c = channel_from(rest[i].text);
      if (!c) {
        return error_at(rest[i], "unknown channel name " + text::quote(rest[i].text) +
                                     " in joint '" + j.name +
                                     "' (expected Xposition, Yposition, Zposition, Xrotation, "
                                     "Yrotation or Zrotation)");
      }
      if (std::find(j.channels.begin(), j.channels.end(), *c) != j.channels.end()) {
        return error_at(rest[i], "channel " + text::quote(rest[i].text) +
                                     " listed twice in joint '" + j.name + "'");
      }
      j.channels.push_back(*c);
    }
    j.first_channel = h_.channel_count;
    h_.channel_count += j.channels.size();
    return true;
  }

  const std::string& path_;
  text::LineCursor& cursor_;
  TokenStream tokens_;
  Hierarchy h_;
  std::vector<int> open_;  // joints whose '{' is open, innermost last
  bool awaiting_brace_ = false;
};

}  // namespace

Result<Hierarchy> parse_hierarchy(const std::string& path, text::LineCursor& cursor) {
  return Parser(path, cursor).run();
}

}  // namespace holostep::io::bvh
