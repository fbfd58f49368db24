#pragma once
/// Small text helpers shared by every layer: trimming, and the "did you mean" hints of the
/// parsers (units, design paths and keys, `--vary` specs, subcommands).
#include <cctype>
#include <string>
#include <string_view>
#include <vector>

namespace blue {

/// `s` without leading and trailing white space (std::isspace).
inline std::string trim(std::string_view s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return std::string(s.substr(a, b - a));
}

/// Levenshtein distance, for "did you mean" hints.
std::size_t edit_distance(const std::string& a, const std::string& b);
/// The closest of `candidates` to `word` (empty when none is close enough to be a hint: at
/// most a third of the word wrong, minimum 2 edits).
std::string nearest(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace blue
