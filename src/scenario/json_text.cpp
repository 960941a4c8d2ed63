#include "scenario/json_text.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <set>

#include "scenario/json_schema.hpp"

namespace ranav {

using nlohmann::json;

size_t find_invalid_utf8(std::string_view s) {
  const size_t n = s.size();
  size_t i = 0;
  while (i < n) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      ++i;
      continue;
    }
    size_t len = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF) {
      len = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      len = 3;
      if (c == 0xE0) lo = 0xA0;  // overlong
      if (c == 0xED) hi = 0x9F;  // UTF-16 surrogates
    } else if (c >= 0xF0 && c <= 0xF4) {
      len = 4;
      if (c == 0xF0) lo = 0x90;  // overlong
      if (c == 0xF4) hi = 0x8F;  // above U+10FFFF
    } else {
      return i;
    }
    if (i + len > n) return i;
    for (size_t k = 1; k < len; ++k) {
      const auto b = static_cast<unsigned char>(s[i + k]);
      const unsigned char blo = k == 1 ? lo : 0x80, bhi = k == 1 ? hi : 0xBF;
      if (b < blo || b > bhi) return i;
    }
    i += len;
  }
  return std::string_view::npos;
}

size_t find_excess_nesting(std::string_view s, int max_depth) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return i;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::string_view::npos;
}

std::string line_col(std::string_view text, size_t offset) {
  if (offset > text.size()) offset = text.size();
  size_t line = 1, col = 1;
  for (size_t i = 0; i < offset; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++line;
      col = 1;
    } else if ((c & 0xC0) != 0x80) {
      ++col;
    }
  }
  return std::to_string(line) + ":" + std::to_string(col);
}

namespace {

/// Tracks the path during a callback parse to name the first duplicate key.
class DuplicateKeyFinder {
 public:
  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: frames_.push_back({true, {}, {}, 0}); break;
      case json::parse_event_t::array_start: frames_.push_back({false, {}, {}, 0}); break;
      case json::parse_event_t::key: {
        Frame& f = frames_.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second && duplicate_.empty()) duplicate_ = path();
        break;
      }
      case json::parse_event_t::value: next_element(); break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!frames_.empty()) frames_.pop_back();
        next_element();
        break;
    }
    return true;
  }
  /// Pointer of the first duplicate key, "" when there is none.
  const std::string& duplicate() const { return duplicate_; }
  /// Pointer of the value being parsed (after a failure: where it failed).
  std::string current() const { return path(); }

 private:
  struct Frame {
    bool object;
    std::set<std::string> keys;
    std::string key;
    size_t index;
  };
  void next_element() {
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().index;
  }
  std::string path() const {
    std::string p;
    for (const auto& f : frames_)
      p += "/" + (f.object ? json_pointer_token(f.key) : std::to_string(f.index));
    return p;
  }
  std::vector<Frame> frames_;
  std::string duplicate_;
};

/// nlohmann's message without its "[json.exception...] parse error at ...: " prefix.
std::string parse_reason(const std::string& what) {
  const size_t at = what.find("parse error");
  const size_t colon = at == std::string::npos ? std::string::npos : what.find(": ", at);
  return colon == std::string::npos ? what : what.substr(colon + 2);
}

/// "number overflow parsing '1e400'" from nlohmann's out_of_range message.
std::string parse_reason_406(const std::string& what) {
  const size_t at = what.find("] ");
  return at == std::string::npos ? what : what.substr(at + 2);
}

/// Byte offset of the first control character JSON never allows, or npos.
size_t find_control_byte(std::string_view s) {
  for (size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') return i;
  }
  return std::string_view::npos;
}

void collect_non_finite(const json& v, const std::string& ptr, std::vector<std::string>& out) {
  if (v.is_number_float()) {
    if (!std::isfinite(v.get<double>())) out.push_back(ptr);
  } else if (v.is_array()) {
    for (size_t i = 0; i < v.size(); ++i) collect_non_finite(v[i], ptr + "/" + std::to_string(i), out);
  } else if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it)
      collect_non_finite(it.value(), ptr + "/" + json_pointer_token(it.key()), out);
  }
}

}  // namespace

bool parse_json_text(const std::string& text, const std::string& filename, json& out,
                     std::string& error) {
  if (text.size() > kMaxJsonBytes) {
    error = filename + ": file is too large (" + std::to_string(text.size()) +
            " bytes; the limit is " + std::to_string(kMaxJsonBytes >> 20) + " MiB)";
    return false;
  }
  if (text.empty()) {
    error = filename + ":1:1: the file is empty (expected a JSON object)";
    return false;
  }
  const size_t bad = find_invalid_utf8(text);
  if (bad != std::string::npos) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(text[bad]));
    error = filename + ":" + line_col(text, bad) + ": invalid UTF-8 (byte " + hex + ")";
    return false;
  }
  const size_t ctrl = find_control_byte(text);
  if (ctrl != std::string::npos) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(text[ctrl]));
    error = filename + ":" + line_col(text, ctrl) + ": control character " + hex +
            " (not JSON text: a binary file?)";
    return false;
  }
  const size_t deep = find_excess_nesting(text);
  if (deep != std::string::npos) {
    error = filename + ":" + line_col(text, deep) + ": nesting deeper than " +
            std::to_string(kMaxJsonDepth) + " levels";
    return false;
  }
  DuplicateKeyFinder dup;
  try {
    out = json::parse(text, std::ref(dup));
  } catch (const json::parse_error& e) {
    const size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    error = filename + ":" + line_col(text, offset) + ": " + parse_reason(e.what());
    return false;
  } catch (const json::out_of_range& e) {
    // nlohmann throws this (without a position) for a float that overflows.
    error = filename + ": " + pointer_text(dup.current()) + ": number is too large for a double (" +
            parse_reason_406(e.what()) + ")";
    return false;
  } catch (const json::exception& e) {
    error = filename + ": " + e.what();
    return false;
  }
  if (!dup.duplicate().empty()) {
    error = filename + ": " + dup.duplicate() + ": duplicate key";
    return false;
  }
  return true;
}

std::vector<std::string> non_finite_numbers(const json& doc) {
  std::vector<std::string> out;
  collect_non_finite(doc, "", out);
  return out;
}

}  // namespace ranav
