#pragma once
/// Checks a design file's YAML text for what yaml-cpp accepts silently: a key written twice
/// in one map (`input_power: 32 W` then `input_power: 10 W`; yaml-cpp keeps the first).
#include <string>

namespace blue::design {

/// Deepest nesting of maps and lists a design file may have: BLUE's is 6; yaml-cpp itself
/// stops at 2000, and every reader that walks the tree is spared deeper ones.
inline constexpr int kMaxYamlDepth = 64;

/// Throws InputError "<file>:<line>: <path>: key 'k' appears twice in one map (first at
/// line L); a value is stated once" for the first duplicate key found. Text that is not valid
/// YAML is left to the loader (it gives the parser's message). Also throws "<file>:<line>: maps
/// and lists nested more than 64 levels deep" (kMaxYamlDepth), read from the parser's events
/// (aliases are not expanded).
void refuse_duplicate_keys(const std::string& text, const std::string& file_name);

/// Throws InputError "<file>:<line>: a second YAML document starts here ('---'): a design file
/// is one document" when `text` (whose first document is valid YAML) holds another document
/// after the first (YAML::Load would ignore it silently).
void refuse_extra_documents(const std::string& text, const std::string& file_name);

}  // namespace blue::design
