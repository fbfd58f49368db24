#pragma once
/// Where each value of a design file comes from, read from the file itself: the comment on a
/// value's line (or, without one, on the line of the nearest enclosing key) says its source,
/// by the convention the embedded BLUE design follows:
///   `# paper, "Design requirements": ...`   the published source (section or equation)
///   `# assumed: <why>`                      the designer's assumption, with the reason
///   `# datasheet ...`                       a manufacturer's datasheet
///   `# Shigley ... / ISO ... / standard`    a handbook or standard
/// A comment with none of these is kept as "noted"; a value without any comment is "not stated".
/// In a flow map (`{x: ..., diameter: 8 mm}  # diameter: paper (8 mm); centred (assumed)`) a
/// `;`-separated part that starts with a key's name applies to that key, the first part to the
/// others.
#include <string>
#include <vector>

namespace blue::design {

/// The kinds of source, most authoritative first. `tool_default` is a value the design does not
/// state and the tool supplies (a default of a parser or a rule of thumb); the assumption
/// register lists it (check/assumptions.hpp: tool_defaults) and moves it like an assumption.
enum class SourceKind { paper, datasheet, standard, assumed, tool_default, noted, not_stated };

/// "paper", "datasheet", "standard", "assumed", "tool default", "noted", "not stated".
const char* to_string(SourceKind k);

/// One scalar value of the file.
struct ValueSource {
  std::string path;      ///< dotted path as `--set` takes it: "robot.joint_limit.stiffness", "transmission.stages[0].driver_teeth"
  int line = 0;          ///< 1-based line of the value
  std::string value;     ///< the text as written: "200 N*m/rad"
  SourceKind kind = SourceKind::not_stated;
  std::string comment;   ///< the comment (part) it was classified from, without '#'
  bool inherited = false;  ///< the comment is the enclosing key's, not the value's own
};

/// Every scalar value under a map key of `text` (a design file), in file order. Values inside
/// lists of scalars (`[0, 0, 1]`) are reported once for the list. Throws InputError naming
/// `file_name` when the text is not YAML. A pure function of its two arguments: the last few
/// answers are kept (thread-safe), since one `blue check` asks for the same file's values several
/// times (the sources register, the tool defaults, the cards' sources, the fragile study).
std::vector<ValueSource> design_sources(const std::string& text, const std::string& file_name);

/// Classifies one comment (without the '#').
SourceKind classify_comment(const std::string& comment);

}  // namespace blue::design
