#include "analysis/design/design_node.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "core/input_error.hpp"
#include "core/utf8.hpp"

namespace blue::design {

namespace {
std::string scalar_text(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "(empty)";
  if (n.IsScalar()) return printable_text(n.Scalar());
  if (n.IsSequence()) return "(a list)";
  return "(a map)";
}

// "names used (SI): robot.dimensions.femur = 0.2 m (blue.yaml:170), robot.dimensions.shin = 0.2 m
// (blue.yaml:171)" for the names `text` uses; a name whose value is zero is listed first, as
// "robot.dimensions.femur = 0 m (blue.yaml:170) is zero", since it is the likely cause.
std::string names_used(const std::string& text, const Symbols& symbols,
                       const std::map<std::string, std::string>* places = nullptr) {
  std::string s, zero;
  for (const auto& [name, q] : symbols) {
    if (!mentions_symbol(text, Symbols{{name, q}})) continue;
    std::ostringstream v;
    v << q.si << ' ' << q.dimension.to_string();
    std::string item = "robot.dimensions." + name + " = " + v.str();
    if (places)
      if (const auto it = places->find(name); it != places->end()) item += " (" + it->second + ")";
    if (q.si == 0.0) zero += (zero.empty() ? std::string() : std::string(", ")) + item + " is zero";
    else s += (s.empty() ? std::string() : std::string(", ")) + item;
  }
  if (!zero.empty()) return zero + (s.empty() ? std::string() : "; other names used (SI): " + s);
  return "names used (SI): " + s;
}

const char* bound_rule(Bound b) {
  switch (b) {
    case Bound::positive: return "must be > 0";
    case Bound::non_negative: return "must be >= 0";
    case Bound::fraction: return "must be in (0, 1], i.e. (0, 100] %";
    case Bound::any: break;
  }
  return "";
}

bool within(double v, Bound b) {
  switch (b) {
    case Bound::positive: return v > 0;
    case Bound::non_negative: return v >= 0;
    case Bound::fraction: return v > 0 && v <= 1;
    case Bound::any: return true;
  }
  return true;
}
}  // namespace

DesignNode::DesignNode(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

DesignNode::DesignNode(YAML::Node node, std::string file, std::string path, std::shared_ptr<const Symbols> symbols)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), symbols_(std::move(symbols)) {}

DesignNode::DesignNode(YAML::Node node, std::string file, std::string path, std::shared_ptr<const Symbols> symbols,
                       std::shared_ptr<const std::map<std::string, std::string>> symbol_places)
    : node_(std::move(node)),
      file_(std::move(file)),
      path_(std::move(path)),
      symbols_(std::move(symbols)),
      symbol_places_(std::move(symbol_places)) {}

DesignNode DesignNode::make(YAML::Node node, std::string path) const {
  return DesignNode(std::move(node), file_, std::move(path), symbols_, symbol_places_);
}

const Symbols& DesignNode::symbols() const {
  static const Symbols none;
  return symbols_ ? *symbols_ : none;
}

int DesignNode::line() const {
  const YAML::Mark m = node_.Mark();
  return m.line >= 0 ? m.line + 1 : 0;
}
bool DesignNode::is_map() const { return node_.IsMap(); }
bool DesignNode::is_sequence() const { return node_.IsSequence(); }
bool DesignNode::is_scalar() const { return node_.IsScalar(); }
bool DesignNode::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}
std::size_t DesignNode::size() const { return node_.IsSequence() || node_.IsMap() ? node_.size() : 0; }

std::string DesignNode::child_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::string DesignNode::where(const std::string& key) const {
  int ln = line();
  std::string p = path_;
  // A scalar without a place in the file was set on the command line (`--set PATH=VALUE`
  // replaces the node with one that has no mark): the message blames --set, not the file.
  bool from_set = key.empty() && node_.IsDefined() && node_.IsScalar() && node_.Mark().line < 0;
  if (!key.empty()) {
    p = child_path(key);
    if (node_.IsMap() && node_[key].IsDefined()) {
      const YAML::Mark m = node_[key].Mark();
      if (m.line >= 0) ln = m.line + 1;
      else from_set = node_[key].IsScalar();
    }
  }
  if (from_set) return "--set " + (p.empty() ? std::string("(top level)") : p);
  std::ostringstream o;
  o << file_;
  if (ln > 0) o << ':' << ln;
  o << ": " << (p.empty() ? "(top level)" : p);
  return o.str();
}

void DesignNode::fail(const std::string& key, const std::string& rule) const {
  std::string value;
  if (key.empty())
    value = scalar_text(node_);
  else if (node_.IsMap())
    value = scalar_text(node_[key]);
  throw InputError(where(key) + " = " + value + ": " + rule);
}

void DesignNode::expect_keys(std::initializer_list<const char*> known) const {
  expect_keys(std::vector<std::string>(known.begin(), known.end()));
}

void DesignNode::expect_keys(const std::vector<std::string>& known) const {
  if (!node_.IsMap()) {
    throw InputError(where() + ": expected a map of fields (" + std::to_string(known.size()) +
                     " known keys), got " + scalar_text(node_));
  }
  const std::set<std::string> k(known.begin(), known.end());
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar()) throw InputError(where() + ": a key must be a plain name, got " + scalar_text(it->first));  // fuzz: non-scalar key
    const std::string key = it->first.as<std::string>();
    if (k.count(key)) continue;
    std::string msg = where(key) + ": unknown key '" + key + "'";
    const std::string hint = nearest(key, known);
    if (!hint.empty())
      msg += "; did you mean '" + hint + "'?";
    else {
      msg += "; known keys:";
      for (const auto& s : known) msg += " " + s;
    }
    throw InputError(msg);
  }
}

DesignNode DesignNode::child(const std::string& key) const {
  if (!node_.IsMap()) throw InputError(where() + ": expected a map with field '" + key + "'");
  const YAML::Node c = node_[key];
  if (!c.IsDefined() || c.IsNull()) throw InputError(where() + ": missing required field '" + key + "'");
  return make(c, child_path(key));
}

std::optional<DesignNode> DesignNode::optional_child(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return child(key);
}

DesignNode DesignNode::at(std::size_t i) const {
  if (!node_.IsSequence()) throw InputError(where() + ": expected a list");
  if (i >= node_.size()) throw InputError(where() + ": list has no element " + std::to_string(i));
  return make(node_[i], path_ + "[" + std::to_string(i) + "]");
}

std::vector<DesignNode> DesignNode::elements() const {
  if (!node_.IsSequence()) throw InputError(where() + " = " + scalar_text(node_) + ": expected a list");
  std::vector<DesignNode> out;
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(at(i));
  return out;
}

std::vector<std::pair<std::string, DesignNode>> DesignNode::entries() const {
  if (!node_.IsMap()) throw InputError(where() + " = " + scalar_text(node_) + ": expected a map");
  std::vector<std::pair<std::string, DesignNode>> out;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar()) throw InputError(where() + ": a key must be a plain name, got " + scalar_text(it->first));  // fuzz: non-scalar key
    const std::string key = it->first.as<std::string>();
    out.emplace_back(key, make(it->second, child_path(key)));
  }
  return out;
}

double DesignNode::as_quantity(const units::Dimension& expected, Bound bound) const {
  if (!node_.IsScalar()) throw InputError(where() + " = " + scalar_text(node_) + ": expected a value with a unit");
  double v = 0;
  try {
    const std::string& text = node_.Scalar();
    if (symbols_ && mentions_symbol(text, *symbols_)) {
      units::Quantity q;
      try {
        q = evaluate_expression(text, *symbols_);
      } catch (const InputError& e) {
        throw InputError(std::string(e.what()) + "; " + names_used(text, *symbols_, symbol_places_.get()));
      }
      if (q.dimension != expected)
        throw InputError("expected a " + units::describe(expected) + ", the expression gives a " +
                         units::describe(q.dimension));
      v = q.si;
    } else {
      v = units::parse_as(text, expected);
    }
  } catch (const InputError& e) {
    throw InputError(where() + " = " + printable_text(node_.Scalar()) + ": " + printable_text(e.what(), 4000));
  }
  if (!within(v, bound)) {
    // A value written from dimensions that breaks its rule: name the dimensions (and their
    // lines), since the cause is usually there (a dimension stated as 0 mm).
    const std::string& text = node_.Scalar();
    const bool derived = symbols_ && mentions_symbol(text, *symbols_);
    std::ostringstream got;
    got << v;
    throw InputError(where() + " = " + printable_text(text) + ": " + bound_rule(bound) +
                     (derived ? " (it evaluates to " + got.str() + " " + expected.to_string() + "; " +
                                    names_used(text, *symbols_, symbol_places_.get()) + ")"
                              : std::string()));
  }
  return v;
}

double DesignNode::quantity(const std::string& key, const units::Dimension& expected, Bound bound) const {
  return child(key).as_quantity(expected, bound);
}

double DesignNode::quantity_or(const std::string& key, const units::Dimension& expected, double fallback_si,
                               Bound bound) const {
  return has(key) ? quantity(key, expected, bound) : fallback_si;
}

std::optional<double> DesignNode::optional_quantity(const std::string& key, const units::Dimension& expected,
                                                    Bound bound) const {
  if (!has(key)) return std::nullopt;
  return quantity(key, expected, bound);
}

std::vector<double> DesignNode::quantity_list(const std::string& key, const units::Dimension& expected,
                                              Bound bound) const {
  std::vector<double> out;
  for (const auto& e : child(key).elements()) out.push_back(e.as_quantity(expected, bound));
  return out;
}

double DesignNode::as_number(Bound bound) const {
  if (!node_.IsScalar()) throw InputError(where() + " = " + scalar_text(node_) + ": expected a number");
  double v = 0;
  try {
    const std::string& text = node_.Scalar();
    if (symbols_ && mentions_symbol(text, *symbols_)) {
      const units::Quantity q = evaluate_expression(text, *symbols_);
      if (q.dimension != units::dim::none)
        throw InputError("expected a plain number, the expression gives a " + units::describe(q.dimension));
      v = q.si;
    } else {
      v = units::parse_as(text, units::dim::none);
    }
  } catch (const InputError& e) {
    throw InputError(where() + " = " + printable_text(node_.Scalar()) + ": " + printable_text(e.what(), 4000));
  }
  if (!within(v, bound)) throw InputError(where() + " = " + printable_text(node_.Scalar()) + ": " + bound_rule(bound));
  return v;
}

double DesignNode::number(const std::string& key, Bound bound) const { return child(key).as_number(bound); }
double DesignNode::number_or(const std::string& key, double fallback, Bound bound) const {
  return has(key) ? number(key, bound) : fallback;
}

long DesignNode::as_integer(long min_value) const {
  if (!node_.IsScalar()) throw InputError(where() + " = " + scalar_text(node_) + ": expected a whole number");
  const std::string& s = node_.Scalar();
  std::size_t pos = 0;
  long v = 0;
  try {
    v = std::stol(s, &pos);
  } catch (...) {
    pos = 0;
  }
  if (pos == 0 || pos != s.size()) throw InputError(where() + " = " + s + ": expected a whole number");
  if (v < min_value)
    throw InputError(where() + " = " + s + ": must be >= " + std::to_string(min_value));
  return v;
}
long DesignNode::integer(const std::string& key, long min_value) const { return child(key).as_integer(min_value); }
long DesignNode::integer_or(const std::string& key, long fallback, long min_value) const {
  return has(key) ? integer(key, min_value) : fallback;
}
std::vector<long> DesignNode::integer_list(const std::string& key, long min_value) const {
  std::vector<long> out;
  for (const auto& e : child(key).elements()) out.push_back(e.as_integer(min_value));
  return out;
}

std::string DesignNode::as_string() const {
  if (!node_.IsScalar()) throw InputError(where() + " = " + scalar_text(node_) + ": expected text");
  return node_.Scalar();
}
std::string DesignNode::string(const std::string& key) const { return child(key).as_string(); }
std::string DesignNode::string_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

std::string DesignNode::choice(const std::string& key, std::initializer_list<const char*> choices) const {
  const std::string v = string(key);
  std::vector<std::string> c(choices.begin(), choices.end());
  if (std::find(c.begin(), c.end(), v) != c.end()) return v;
  std::string rule = "must be one of";
  for (const auto& s : c) rule += " " + s;
  const std::string hint = nearest(v, c);
  if (!hint.empty()) rule += "; did you mean '" + hint + "'?";
  fail(key, rule);
}
std::string DesignNode::choice_or(const std::string& key, std::initializer_list<const char*> choices,
                                  const std::string& fallback) const {
  return has(key) ? choice(key, choices) : fallback;
}

bool DesignNode::boolean_or(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const std::string v = string(key);
  if (v == "true" || v == "yes" || v == "on") return true;
  if (v == "false" || v == "no" || v == "off") return false;
  fail(key, "must be true or false");
}

}  // namespace blue::design
