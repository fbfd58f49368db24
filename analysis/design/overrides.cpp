#include "analysis/design/overrides.hpp"

#include <cctype>

#include "analysis/design/design_node.hpp"
#include "core/input_error.hpp"
#include "core/text.hpp"
#include "core/utf8.hpp"

namespace blue::design {
namespace {

// "a.b[2].c" -> {"a", "b", "2", "c"}; "[2]" becomes its own segment.
std::vector<std::string> split_path(const std::string& path, const std::string& where) {
  std::vector<std::string> out;
  std::string cur;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const char c = path[i];
    if (c == '.') {
      if (cur.empty() && (out.empty() || path[i - 1] != ']')) throw InputError(where + ": empty key in the path");
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else if (c == '[') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos) throw InputError(where + ": missing ']' in the path");
      out.push_back(path.substr(i + 1, close - i - 1));
      i = close;
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  if (out.empty()) throw InputError(where + ": empty path");
  return out;
}

bool is_index(const std::string& s) {
  if (s.empty() || s.size() > 9) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

// The element of a sequence named by index or by its `name:` field.
YAML::Node sequence_element(const YAML::Node& seq, const std::string& seg, const std::string& where,
                            const std::string& so_far) {
  if (is_index(seg)) {
    const std::size_t i = std::stoul(seg);
    if (i >= seq.size())
      throw InputError(where + ": " + so_far + " has " + std::to_string(seq.size()) + " elements; index " + seg +
                       " is out of range");
    return seq[i];
  }
  std::vector<std::string> names;
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const YAML::Node e = seq[i];
    if (e.IsMap() && e["name"] && e["name"].IsScalar()) {
      names.push_back(e["name"].Scalar());
      if (names.back() == seg) return e;
    }
  }
  const std::string hint = nearest(seg, names);
  throw InputError(where + ": " + so_far + " has no element named '" + seg + "'" +
                   (hint.empty() ? std::string() : "; did you mean '" + hint + "'?") +
                   " (name an element by its `name:` or by its index, e.g. [0])");
}

}  // namespace

Override parse_override(const std::string& text) {
  const std::string shown = "--set " + printable_text(text);  // newlines and bad bytes never echoed raw
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos)
    throw InputError(shown + ": expected KEY=VALUE, e.g. --set robot.dimensions.femur=250mm");
  Override o{trim(text.substr(0, eq)), trim(text.substr(eq + 1))};
  if (o.path.empty()) throw InputError(shown + ": the key before '=' is empty");
  if (o.value.empty()) throw InputError(shown + ": the value after '=' is empty");
  if (const std::size_t bad = first_invalid_utf8(text); bad != std::string::npos)
    throw InputError(shown + ": not UTF-8 at " + byte_place(text, bad) + ": write the key and value as UTF-8 text");
  return o;
}

void apply_overrides(YAML::Node& root, const std::vector<Override>& overrides) {
  for (const Override& o : overrides) {
    const std::string where = "--set " + printable_text(o.path + "=" + o.value);
    const std::vector<std::string> segs = split_path(o.path, where);
    YAML::Node node;
    node.reset(root);
    std::string so_far;
    for (std::size_t k = 0; k < segs.size(); ++k) {
      const std::string& seg = segs[k];
      const bool last = k + 1 == segs.size();
      const std::string shown = so_far.empty() ? "the design" : "'" + so_far + "'";
      YAML::Node next;
      if (node.IsSequence()) {
        next = sequence_element(node, seg, where, shown);
      } else if (node.IsMap()) {
        if (!node[seg]) {
          std::vector<std::string> keys;
          for (auto it = node.begin(); it != node.end(); ++it)
            if (it->first.IsScalar()) keys.push_back(it->first.Scalar());
          const std::string hint = nearest(seg, keys);
          if (last && hint.empty()) {
            // A key the file leaves at its default: added here. The section's own parser refuses
            // it if the section has no such key; a key close to one the file has is taken for a
            // misspelling of it and refused below (free-form maps such as robot.dimensions
            // would otherwise take it silently).
            node[seg] = YAML::Node(o.value);
            break;
          }
          throw InputError(where + ": " + shown + " has no key '" + seg + "'" +
                           (hint.empty() ? std::string() : "; did you mean '" + hint + "'?"));
        }
        next = node[seg];
      } else {
        throw InputError(where + ": " + shown + " is a value, not a section: '" + seg + "' cannot be below it");
      }
      so_far += (so_far.empty() ? "" : ".") + seg;
      if (last) {
        if (next.IsMap() || next.IsSequence())
          throw InputError(where + ": '" + so_far + "' is a " + (next.IsMap() ? "section" : "list") +
                           "; --set replaces single values (name a key inside it)");
        // Assigning through the node changes it in place: a YAML alias of it (*femur) follows.
        next = YAML::Node(o.value);
      }
      node.reset(next);  // rebind (operator= would overwrite the node itself)
    }
  }
}

YAML::Node node_at_path(const YAML::Node& root, const std::string& path) {
  YAML::Node node;
  node.reset(root);
  for (const std::string& seg : split_path(path, path)) {
    YAML::Node next;
    if (node.IsSequence()) {
      try {
        next = sequence_element(node, seg, path, path);
      } catch (const InputError&) {
        return YAML::Node(YAML::NodeType::Undefined);
      }
    } else if (node.IsMap() && node[seg]) {
      next = node[seg];
    } else {
      return YAML::Node(YAML::NodeType::Undefined);
    }
    node.reset(next);
  }
  return node;
}

}  // namespace blue::design
