#pragma once
/// Line-level helpers for edits that keep a YAML design file's text, comments and layout
/// (`blue migrate`, the bench fit's fitted design): block-style YAML only, indentation by
/// spaces.
#include <string>

namespace blue {

/// Column of the first non-space character, npos for a line of spaces only.
inline std::size_t yaml_indent_of(const std::string& line) {
  const std::size_t i = line.find_first_not_of(' ');
  return i == std::string::npos ? std::string::npos : i;
}

/// True for an empty line, a line of spaces or a comment line.
inline bool yaml_blank_or_comment(const std::string& line) {
  const std::size_t i = line.find_first_not_of(' ');
  return i == std::string::npos || line[i] == '#';
}

}  // namespace blue
