#pragma once
/// Text that leaves the program (JSON, reports, messages) is valid UTF-8. Inputs the user
/// controls (file paths, `--joint`, `--set` keys, CSV headers) may hold any bytes: they are
/// checked here and either refused with the byte's place (design files) or shown with each
/// invalid byte replaced by U+FFFD (everything that is only echoed). Header-only, no link
/// dependency, so that every module can use it.
#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

namespace blue {

/// Length of the valid UTF-8 sequence starting at s[i] (1-4), or 0 when s[i] does not start
/// one (a stray continuation byte, an overlong form, a surrogate, a code point above U+10FFFF
/// or a sequence cut short).
inline std::size_t utf8_sequence_length(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) n = 2;
  else if (c == 0xE0) n = 3, lo = 0xA0;
  else if (c >= 0xE1 && c <= 0xEC) n = 3;
  else if (c == 0xED) n = 3, hi = 0x9F;  // no UTF-16 surrogates
  else if (c >= 0xEE && c <= 0xEF) n = 3;
  else if (c == 0xF0) n = 4, lo = 0x90;
  else if (c >= 0xF1 && c <= 0xF3) n = 4;
  else if (c == 0xF4) n = 4, hi = 0x8F;  // <= U+10FFFF
  else return 0;
  if (i + n > s.size()) return 0;
  if (b(i + 1) < lo || b(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (b(i + k) < 0x80 || b(i + k) > 0xBF) return 0;
  return n;
}

/// Offset of the first byte of `s` that is not valid UTF-8, or std::string_view::npos.
inline std::size_t first_invalid_utf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8_sequence_length(s, i);
    if (n == 0) return i;
    i += n;
  }
  return std::string_view::npos;
}

/// True when every byte of `s` belongs to a valid UTF-8 sequence.
inline bool is_valid_utf8(std::string_view s) { return first_invalid_utf8(s) == std::string_view::npos; }

/// `s` with each byte that is not part of a valid UTF-8 sequence replaced by U+FFFD (the
/// replacement character, as browsers and nlohmann::json's `replace` handler show it).
inline std::string valid_utf8(std::string_view s) {
  if (is_valid_utf8(s)) return std::string(s);
  std::string out;
  out.reserve(s.size() + 8);
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8_sequence_length(s, i);
    if (n == 0) {
      out += "\xEF\xBF\xBD";
      ++i;
    } else {
      out.append(s.substr(i, n));
      i += n;
    }
  }
  return out;
}

/// "line 12, column 5 (byte 0xE9)": where `offset` of `text` is, for messages about a byte.
inline std::string byte_place(std::string_view text, std::size_t offset) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') ++line, column = 1;
    else ++column;
  }
  char hex[8];
  std::snprintf(hex, sizeof hex, "0x%02X", offset < text.size() ? static_cast<unsigned char>(text[offset]) : 0u);
  return "line " + std::to_string(line) + ", column " + std::to_string(column) + " (byte " + hex + ")";
}

/// `s` as a message may echo it: valid UTF-8, control characters (newline, tab, escape, ...)
/// written as \n, \t, \x1b, and cut to `max_chars` bytes with "..." (a message never spans
/// lines or carries a 50,000-character expression).
inline std::string printable_text(std::string_view s, std::size_t max_chars = 200) {
  const std::string v = valid_utf8(s);
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (out.size() >= max_chars) {
      // Cut at a character boundary.
      while (i < v.size() && (static_cast<unsigned char>(v[i]) & 0xC0) == 0x80) out += v[i++];
      if (i < v.size()) out += "...";
      break;
    }
    const unsigned char c = static_cast<unsigned char>(v[i]);
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (c < 0x20 || c == 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

}  // namespace blue
