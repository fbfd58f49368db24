// The sized design as text: the design file with each changed value replaced where the file
// states it (yaml-cpp marks), every comment and the layout kept, and a `sized:` comment on each
// changed line. See search.hpp (sized_design_text).
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "core/input_error.hpp"
#include "core/units.hpp"
#include "check/sizing/search.hpp"

namespace blue::sizing {
namespace {

struct Edit {
  std::size_t pos = 0, len = 0;  // the old token in the text
  std::string text;              // the new token
  int line = 0;
  std::string note;              // "old -> new"
};

// A value as a YAML plain scalar when it can be one, else double-quoted.
std::string yaml_token(const std::string& v) {
  const bool plain = !v.empty() && v.find_first_of(":#{}[],&*!|>'\"@`") == std::string::npos && v.front() != ' ' &&
                     v.back() != ' ' && v.front() != '%' && v.front() != '-';
  if (plain) return v;
  std::string q = "\"";
  for (char c : v) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}

// The extent of the scalar token starting at `pos` (plain or quoted).
std::size_t token_length(const std::string& text, std::size_t pos, const std::string& scalar, const std::string& path) {
  if (pos < text.size() && (text[pos] == '"' || text[pos] == '\'')) {
    const char q = text[pos];
    std::size_t k = pos + 1;
    while (k < text.size() && text[k] != q) k += (text[k] == '\\' && q == '"') ? 2 : 1;
    if (k >= text.size()) throw InputError("sized.yaml: cannot find the end of the quoted value at " + path);
    return k + 1 - pos;
  }
  if (text.compare(pos, scalar.size(), scalar) != 0)
    throw InputError("sized.yaml: the value of " + path + " is not written plainly in the file (multi-line or "
                     "anchored); edit it by hand: " + scalar);
  return scalar.size();
}

// Where a line's comment starts (a '#' after whitespace, outside quotes), or npos.
std::size_t comment_start(const std::string& line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
      return i;
    }
  }
  return std::string::npos;
}

// The same value written two ways ("20 g" and "20g", "0.02 kg"): equal text or equal SI value.
bool same_value(const std::string& a, const std::string& b) {
  if (a == b) return true;
  try {
    const units::Quantity qa = units::parse(a), qb = units::parse(b);
    return qa.dimension == qb.dimension && std::abs(qa.si - qb.si) <= 1e-12 * std::max(1.0, std::abs(qa.si));
  } catch (const std::exception&) {
    return false;
  }
}

// The position of the '}' that closes the flow map opening at `open` ('{'), or npos.
std::size_t closing_brace(const std::string& text, std::size_t open) {
  int depth = 0;
  char quote = 0;
  for (std::size_t i = open; i < text.size(); ++i) {
    const char c = text[i];
    if (quote) {
      if (c == quote) quote = 0;
      continue;
    }
    if (c == '"' || c == '\'') quote = c;
    else if (c == '{' || c == '[') ++depth;
    else if (c == '}' || c == ']') {
      if (--depth == 0) return c == '}' ? i : std::string::npos;
    }
  }
  return std::string::npos;
}

int line_of(const std::string& text, std::size_t pos) {
  return static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(std::min(pos, text.size())), '\n'));
}

}  // namespace

std::string sized_design_text(const design::Design& design, const SearchResult& result, const Candidate& c) {
  const std::string& text = design.text;
  const YAML::Node root = YAML::Load(text);
  // Every value to write: the design's --set values first, then the candidate's.
  struct Change {
    design::Override o;
    std::string why;
  };
  std::vector<Change> changes;
  for (const design::Override& o : design.overrides) changes.push_back({o, "--set"});
  for (std::size_t i = 0; i < result.space.variables.size(); ++i) {
    const Variable& v = result.space.variables[i];
    for (const design::Override& o : v.overrides(c.choice.at(i)))
      changes.push_back({o, v.why == "--vary" ? v.name + ", --vary" : v.name + ": " + v.why});
  }
  // Later changes of a path win (a --vary value over a --set one).
  std::map<std::string, std::size_t> last;
  for (std::size_t k = 0; k < changes.size(); ++k) last[changes[k].o.path] = k;
  std::vector<Edit> edits;
  std::map<int, std::vector<std::string>> added_lines;  // block-map keys the file leaves out, after line N
  for (std::size_t k = 0; k < changes.size(); ++k) {
    if (last[changes[k].o.path] != k) continue;
    const design::Override& o = changes[k].o;
    const YAML::Node n = design::node_at_path(root, o.path);
    const std::string key = o.path.substr(o.path.rfind('.') + 1);
    if (!n) {
      // A key the file leaves out (a joint's own motor): added to its map, in the map's style.
      const std::size_t dot = o.path.rfind('.');
      const YAML::Node parent = dot == std::string::npos ? YAML::Node() : design::node_at_path(root, o.path.substr(0, dot));
      if (parent && parent.IsMap() && parent.Mark().pos >= 0) {
        const std::string note = key + " added: " + o.value + " (" + changes[k].why + ")";
        const auto at = static_cast<std::size_t>(parent.Mark().pos);
        if (parent.Style() == YAML::EmitterStyle::Flow && at < text.size() && text[at] == '{') {
          const std::size_t close = closing_brace(text, at);
          if (close != std::string::npos) {
            Edit e;
            e.pos = close;
            e.len = 0;
            e.text = ", " + key + ": " + yaml_token(o.value);
            e.line = line_of(text, close);
            e.note = note;
            edits.push_back(e);
            continue;
          }
        } else if (parent.size() > 0 && parent.begin()->second.IsScalar()) {
          // After the map's first key (a one-line scalar), at its indentation.
          const YAML::Mark fk = parent.begin()->first.Mark();
          added_lines[fk.line].push_back(std::string(static_cast<std::size_t>(fk.column), ' ') + key + ": " +
                                         yaml_token(o.value) + "  # sized: " + note);
          continue;
        }
      }
    }
    if (!n || !n.IsScalar())
      throw InputError("sized.yaml: " + o.path + " is not a value the design file states; state it in the file (at "
                       "its current value) so that blue size can write the sized value there");
    if (same_value(n.Scalar(), o.value)) continue;  // unchanged
    const YAML::Mark m = n.Mark();
    if (m.pos < 0) throw InputError("sized.yaml: no position for " + o.path + " in the design text");
    Edit e;
    e.pos = static_cast<std::size_t>(m.pos);
    e.len = token_length(text, e.pos, n.Scalar(), o.path);
    e.text = yaml_token(o.value);
    e.line = m.line;
    e.note = key + " " + n.Scalar() + " -> " + o.value + " (" + changes[k].why + ")";
    edits.push_back(e);
  }
  // Replace tokens from the end, so earlier positions stay valid (no newline is added).
  std::sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) { return a.pos > b.pos; });
  for (std::size_t k = 1; k < edits.size(); ++k)
    if (edits[k].pos + edits[k].len > edits[k - 1].pos)
      throw InputError("sized.yaml: two changes overlap in the design text (an alias?)");
  std::string out = text;
  std::map<int, std::vector<std::string>> notes;
  for (const Edit& e : edits) {
    out.replace(e.pos, e.len, e.text);
    notes[e.line].insert(notes[e.line].begin(), e.note);
  }
  // A `sized:` comment on each changed line; its old comment follows as `was: ...`.
  std::istringstream in(out);
  std::ostringstream o;
  o << "# Sized by `blue size` (objective: " << (result.objective == Objective::mass ? "total mass" : "smallest margin")
    << ") from " << design.source_file << ": " << result.screened << " candidates screened, "
    << result.confirmations.size() << " checked in full.\n"
    << "# Every value it changed carries a `sized: old -> new (why)` comment; the rest is the design as given.\n";
  std::string line;
  int ln = 0;
  while (std::getline(in, line)) {
    auto it = notes.find(ln++);
    if (it != notes.end()) {
      const std::size_t cs = comment_start(line);
      std::string code = cs == std::string::npos ? line : line.substr(0, cs);
      while (!code.empty() && (code.back() == ' ' || code.back() == '\t')) code.pop_back();
      std::string note = "sized: ";
      for (std::size_t k = 0; k < it->second.size(); ++k) note += (k ? "; " : "") + it->second[k];
      if (cs != std::string::npos) note += "; was: " + line.substr(cs + 1 + (line.size() > cs + 1 && line[cs + 1] == ' '));
      line = code + "  # " + note;
    }
    o << line << '\n';
    auto add = added_lines.find(ln - 1);
    if (add != added_lines.end())
      for (const std::string& l : add->second) o << l << '\n';
  }
  return o.str();
}

}  // namespace blue::sizing
