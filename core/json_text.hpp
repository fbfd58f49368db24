#pragma once
/// The one way the toolkit turns JSON into text (stdout, results.json, size.json, ...).
#include <nlohmann/json.hpp>

#include <string>

namespace blue {

/// `j` as text, indented by `indent` spaces. A string that holds bytes that are not UTF-8 (a
/// file path, a `--joint` value, a CSV column name: anything the user typed) is written with
/// U+FFFD in place of each such byte; nlohmann's default would throw type_error 316 and abort
/// the run with no output.
inline std::string json_text(const nlohmann::json& j, int indent = 2) {
  return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace blue
