// Sources of a design's values from its comments: see sources.hpp.
#include "analysis/design/sources.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <list>
#include <memory>
#include <mutex>
#include <sstream>

#include "core/input_error.hpp"
#include "core/text.hpp"

namespace blue::design {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The comment of one line: the text after a '#' that starts the line or follows a blank,
// outside quotes ("" when none).
std::string line_comment(const std::string& line) {
  bool single = false, dbl = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '\'' && !dbl) single = !single;
    else if (c == '"' && !single) dbl = !dbl;
    else if (c == '#' && !single && !dbl && (i == 0 || std::isspace(static_cast<unsigned char>(line[i - 1]))))
      return trim(line.substr(i + 1));
  }
  return "";
}

// The part of a line's comment that speaks of `key` ("diameter: paper (8 mm)"), else the first part.
std::string comment_for(const std::string& comment, const std::string& key) {
  std::vector<std::string> parts;
  std::string cur;
  std::istringstream in(comment);
  while (std::getline(in, cur, ';')) parts.push_back(trim(cur));
  if (parts.empty()) return "";
  for (const std::string& p : parts)
    if (!key.empty() && p.rfind(key + ":", 0) == 0) return trim(p.substr(key.size() + 1));
  return comment;
}

struct Walker {
  std::vector<std::string> lines;
  std::vector<ValueSource> out;

  std::string comment_at(int line) const {
    return line >= 1 && line <= static_cast<int>(lines.size()) ? line_comment(lines[line - 1]) : "";
  }

  // `inherited`: the nearest enclosing key's comment (already split for this key).
  void walk(const YAML::Node& node, const std::string& path, const std::string& key, int key_line,
            const std::string& inherited) {
    const std::string own_line = comment_at(key_line);
    std::string here = own_line.empty() ? inherited : comment_for(own_line, key);
    if (node.IsMap()) {
      for (auto it = node.begin(); it != node.end(); ++it) {
        const std::string k = it->first.Scalar();
        walk(it->second, path.empty() ? k : path + "." + k, k, it->first.Mark().line + 1, here);
      }
      return;
    }
    if (node.IsSequence()) {
      bool scalars = true;
      for (const auto& e : node) scalars = scalars && e.IsScalar();
      if (!scalars) {
        for (std::size_t i = 0; i < node.size(); ++i) {
          const int ln = node[i].Mark().line + 1;
          // An element's own line comment (a flow map on one line) before the list's.
          walk(node[i], path + "[" + std::to_string(i) + "]", "", ln, here);
        }
        return;
      }
    }
    if (!node.IsScalar() && !node.IsSequence()) return;
    ValueSource v;
    v.path = path;
    v.line = node.Mark().line + 1;
    if (node.IsScalar()) {
      v.value = node.Scalar();
    } else {
      std::string t = "[";
      for (std::size_t i = 0; i < node.size(); ++i) t += (i ? ", " : "") + node[i].Scalar();
      v.value = t + "]";
    }
    const std::string own = comment_at(v.line);
    if (!own.empty()) {
      v.comment = comment_for(own, key);
    } else {
      v.comment = here;
      v.inherited = !here.empty();
    }
    v.kind = v.comment.empty() ? SourceKind::not_stated : classify_comment(v.comment);
    out.push_back(std::move(v));
  }
};

}  // namespace

const char* to_string(SourceKind k) {
  switch (k) {
    case SourceKind::paper: return "paper";
    case SourceKind::datasheet: return "datasheet";
    case SourceKind::standard: return "standard";
    case SourceKind::assumed: return "assumed";
    case SourceKind::tool_default: return "tool default";
    case SourceKind::noted: return "noted";
    case SourceKind::not_stated: return "not stated";
  }
  return "?";
}

SourceKind classify_comment(const std::string& comment) {
  const std::string c = lower(trim(comment));
  // The first word decides when it names a kind ("assumed: ...", "paper: 8 mm"); otherwise
  // the comment's words, an assumption first (a value that is partly assumed is assumed).
  auto starts = [&](const char* w) { return c.rfind(w, 0) == 0; };
  if (starts("assumed")) return SourceKind::assumed;
  if (starts("paper")) return SourceKind::paper;
  if (starts("datasheet")) return SourceKind::datasheet;
  if (c.find("assumed") != std::string::npos || c.find("assumption") != std::string::npos) return SourceKind::assumed;
  if (c.find("paper") != std::string::npos) return SourceKind::paper;
  if (c.find("datasheet") != std::string::npos) return SourceKind::datasheet;
  for (const char* w : {"shigley", "iso ", "iso-", "din ", "asme", "standard", "peterson", "handbook", "table "})
    if (c.find(w) != std::string::npos) return SourceKind::standard;
  return SourceKind::noted;
}

namespace {

std::vector<ValueSource> read_sources(const std::string& text, const std::string& file_name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file_name + ": not valid YAML: " + e.msg);
  }
  Walker w;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) w.lines.push_back(l);
  if (root.IsMap())
    for (auto it = root.begin(); it != root.end(); ++it)
      w.walk(it->second, it->first.Scalar(), it->first.Scalar(), it->first.Mark().line + 1, "");
  return w.out;
}

// The last answers by (file name, text), most recent first; a text that is refused is not kept.
struct SourcesMemo {
  std::mutex mutex;
  std::list<std::pair<std::string, std::shared_ptr<const std::vector<ValueSource>>>> entries;
};
constexpr std::size_t kSourcesMemoEntries = 4;

}  // namespace

std::vector<ValueSource> design_sources(const std::string& text, const std::string& file_name) {
  static SourcesMemo memo;
  std::string key = file_name;
  key.push_back('\0');
  key += text;
  {
    std::lock_guard<std::mutex> lock(memo.mutex);
    for (auto it = memo.entries.begin(); it != memo.entries.end(); ++it)
      if (it->first == key) {
        memo.entries.splice(memo.entries.begin(), memo.entries, it);
        return *memo.entries.front().second;
      }
  }
  auto values = std::make_shared<const std::vector<ValueSource>>(read_sources(text, file_name));
  std::lock_guard<std::mutex> lock(memo.mutex);
  memo.entries.emplace_front(std::move(key), values);
  if (memo.entries.size() > kSourcesMemoEntries) memo.entries.pop_back();
  return *values;
}

}  // namespace blue::design
