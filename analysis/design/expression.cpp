#include "analysis/design/expression.hpp"

#include <cctype>
#include <cmath>
#include <vector>

#include "analysis/design/design_node.hpp"
#include "core/input_error.hpp"
#include "core/utf8.hpp"

namespace blue::design {
namespace {

bool name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Recursive-descent evaluator over the text; pos_ is the next unread character.
class Evaluator {
 public:
  Evaluator(std::string_view text, const Symbols& symbols) : text_(text), symbols_(symbols) {}

  units::Quantity run() {
    if (text_.size() > kMaxExpressionLength)
      fail("is " + std::to_string(text_.size()) + " characters long, more than the limit of " +
           std::to_string(kMaxExpressionLength) + " for one expression");
    units::Quantity q = expr();
    skip_space();
    if (pos_ < text_.size()) fail("unexpected '" + std::string(1, text_[pos_]) + "'");
    if (!std::isfinite(q.si)) fail("the result is not finite");
    return q;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError("expression '" + printable_text(text_, 120) + "': " + why + " (at character " +
                     std::to_string(pos_ + 1) + ")");
  }
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool eat(char c) {
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }

  units::Quantity expr() {
    units::Quantity a = term();
    for (;;) {
      const std::size_t at = pos_;
      if (eat('+')) add(a, term(), +1.0, at);
      else if (eat('-')) add(a, term(), -1.0, at);
      else return a;
    }
  }
  void add(units::Quantity& a, const units::Quantity& b, double sign, std::size_t at) {
    if (a.dimension != b.dimension) {
      pos_ = at;
      fail("cannot add or subtract a " + units::describe(a.dimension) + " and a " + units::describe(b.dimension));
    }
    a.si += sign * b.si;
  }

  units::Quantity term() {
    units::Quantity a = factor();
    for (;;) {
      if (eat('*')) {
        const units::Quantity b = factor();
        a.si *= b.si;
        a.dimension = a.dimension * b.dimension;
      } else if (eat('/')) {
        const units::Quantity b = factor();
        if (b.si == 0.0) fail("division by zero");
        a.si /= b.si;
        a.dimension = a.dimension / b.dimension;
      } else {
        return a;
      }
    }
  }

  // Each nested '(' or unary sign is one level deeper (the recursion of factor()).
  struct Deeper {
    explicit Deeper(Evaluator& e) : e_(e) {
      if (++e_.depth_ > kMaxExpressionDepth)
        e_.fail("nested more than " + std::to_string(kMaxExpressionDepth) +
                " levels deep (parentheses and unary signs), the limit for one expression");
    }
    ~Deeper() { --e_.depth_; }
    Evaluator& e_;
  };

  units::Quantity factor() {
    const Deeper level(*this);
    if (eat('-')) {
      units::Quantity q = factor();
      q.si = -q.si;
      return q;
    }
    if (eat('+')) return factor();
    if (eat('(')) {
      units::Quantity q = expr();
      if (!eat(')')) fail("missing ')'");
      return q;
    }
    skip_space();
    if (pos_ >= text_.size()) fail("a value or a name is missing");
    if (name_start(text_[pos_])) return symbol();
    return literal();
  }

  units::Quantity symbol() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && name_char(text_[pos_])) ++pos_;
    const std::string name(text_.substr(start, pos_ - start));
    const auto it = symbols_.find(name);
    if (it == symbols_.end()) {
      std::vector<std::string> known;
      for (const auto& [k, v] : symbols_) known.push_back(k);
      const std::string hint = nearest(name, known);
      pos_ = start;
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      fail("unknown name '" + name + "'" + (hint.empty() ? "" : "; did you mean '" + hint + "'?") +
           " (names: " + (list.empty() ? "none" : list) + ")");
    }
    return it->second;
  }

  // A number and, directly after it (spaces allowed before the unit), a unit without spaces.
  // The unit stops before '*' or '/' when a name, a number or '(' follows.
  units::Quantity literal() {
    const std::size_t start = pos_;
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      const bool exp_sign = (c == '+' || c == '-') && pos_ > start && (text_[pos_ - 1] == 'e' || text_[pos_ - 1] == 'E');
      if (std::isdigit(static_cast<unsigned char>(c)) || c == '.' || exp_sign ||
          ((c == 'e' || c == 'E') && pos_ + 1 < text_.size() &&
           (std::isdigit(static_cast<unsigned char>(text_[pos_ + 1])) || text_[pos_ + 1] == '-' || text_[pos_ + 1] == '+')))
        ++pos_;
      else
        break;
    }
    if (pos_ == start) fail("expected a number, a name or '('");
    std::string number(text_.substr(start, pos_ - start));
    std::size_t unit_start = pos_;
    while (unit_start < text_.size() && text_[unit_start] == ' ') ++unit_start;
    std::size_t end = unit_start;
    auto unit_char = [](unsigned char c) { return std::isalnum(c) || c == '%' || c == '^' || c == '_' || c >= 0x80; };
    if (end < text_.size() && (name_start(text_[end]) || text_[end] == '%' || static_cast<unsigned char>(text_[end]) >= 0x80)) {
      // The first word must not be a name (2 femur is not a unit).
      std::size_t w = end;
      while (w < text_.size() && name_char(text_[w])) ++w;
      if (symbols_.count(std::string(text_.substr(end, w - end))) == 0) {
        while (end < text_.size()) {
          const unsigned char c = static_cast<unsigned char>(text_[end]);
          if (unit_char(c)) {
            ++end;
          } else if ((c == '*' || c == '/') && end + 1 < text_.size()) {
            std::size_t n = end + 1;
            if (!name_start(text_[n]) && text_[n] != '%' && static_cast<unsigned char>(text_[n]) < 0x80) break;
            std::size_t w2 = n;
            while (w2 < text_.size() && name_char(text_[w2])) ++w2;
            if (symbols_.count(std::string(text_.substr(n, w2 - n)))) break;
            end = n;
          } else {
            break;
          }
        }
      }
    }
    const std::string unit(text_.substr(unit_start, end - unit_start));
    pos_ = end > unit_start ? end : pos_;
    try {
      return units::parse(unit.empty() ? number : number + " " + unit);
    } catch (const InputError& e) {
      pos_ = start;
      fail(e.what());
    }
  }

  std::string_view text_;
  const Symbols& symbols_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

bool mentions_symbol(std::string_view text, const Symbols& symbols) {
  if (symbols.empty()) return false;
  std::size_t i = 0;
  while (i < text.size()) {
    if (name_start(text[i]) && (i == 0 || !name_char(text[i - 1]))) {
      std::size_t j = i;
      while (j < text.size() && name_char(text[j])) ++j;
      if (symbols.find(text.substr(i, j - i)) != symbols.end()) return true;
      i = j;
    } else {
      ++i;
    }
  }
  return false;
}

units::Quantity evaluate_expression(std::string_view text, const Symbols& symbols) {
  return Evaluator(text, symbols).run();
}

}  // namespace blue::design
