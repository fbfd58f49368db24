#pragma once
/// A read-only view of one node of a design file (YAML) that knows its file, line and
/// field path, so that every error it raises reads like
///   `blue.yaml:14: actuator.belt.stages[0].center_distance = -40 mm: must be > 0`.
/// Every section parser of the design goes through it: values with units are parsed by
/// blue::units into SI, unknown keys are refused with the nearest known key as a hint.
#include <yaml-cpp/yaml.h>

#include <functional>
#include <memory>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis/design/expression.hpp"
#include "core/text.hpp"
#include "core/units.hpp"

namespace blue::design {

/// A rule on a parsed SI value, applied after unit conversion.
enum class Bound {
  any,           ///< any finite value
  positive,      ///< > 0
  non_negative,  ///< >= 0
  fraction,      ///< in (0, 1], i.e. (0, 100] %
};

class DesignNode {
 public:
  /// `file` is the name used in messages ("blue.yaml" or "<embedded BLUE design>").
  DesignNode(YAML::Node node, std::string file, std::string path);
  /// The same, with the named dimensions that quantities below this node may use in
  /// expressions ("femur - 40 mm"; see expression.hpp). Children inherit them.
  DesignNode(YAML::Node node, std::string file, std::string path, std::shared_ptr<const Symbols> symbols);
  /// The same, with where each name is stated ("blue.yaml:170"), so that a value derived from
  /// a dimension that breaks its rule names the dimension's line too.
  DesignNode(YAML::Node node, std::string file, std::string path, std::shared_ptr<const Symbols> symbols,
             std::shared_ptr<const std::map<std::string, std::string>> symbol_places);
  /// The names quantities may use (empty when none).
  const Symbols& symbols() const;

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  /// 1-based line of this node in the file (0 when unknown).
  int line() const;
  bool is_map() const;
  bool is_sequence() const;
  bool is_scalar() const;
  bool has(const std::string& key) const;
  /// Number of elements of a sequence.
  std::size_t size() const;

  /// Refuses any key not in `known`: "unknown key 'centre_distanse'; did you mean
  /// 'center_distance'?". Call once per map section with every key it understands.
  void expect_keys(std::initializer_list<const char*> known) const;
  void expect_keys(const std::vector<std::string>& known) const;

  /// The child map/sequence/scalar `key`; throws "missing required field" if absent.
  DesignNode child(const std::string& key) const;
  std::optional<DesignNode> optional_child(const std::string& key) const;
  /// Element i of a sequence (path "...[i]").
  DesignNode at(std::size_t i) const;
  /// The elements of a sequence, or throws if this node is not a sequence.
  std::vector<DesignNode> elements() const;
  /// (key, node) of a map, in file order.
  std::vector<std::pair<std::string, DesignNode>> entries() const;

  /// A quantity with a unit, converted to SI and checked against `expected` and `bound`.
  double quantity(const std::string& key, const units::Dimension& expected,
                  Bound bound = Bound::positive) const;
  double quantity_or(const std::string& key, const units::Dimension& expected, double fallback_si,
                     Bound bound = Bound::positive) const;
  std::optional<double> optional_quantity(const std::string& key, const units::Dimension& expected,
                                          Bound bound = Bound::positive) const;
  /// This scalar node itself as a quantity (for sequences of quantities).
  double as_quantity(const units::Dimension& expected, Bound bound = Bound::positive) const;
  /// A sequence of quantities ("[29 rpm, 37 rpm]").
  std::vector<double> quantity_list(const std::string& key, const units::Dimension& expected,
                                    Bound bound = Bound::positive) const;

  /// A plain number (dimensionless), finite, checked against `bound`.
  double number(const std::string& key, Bound bound = Bound::any) const;
  double number_or(const std::string& key, double fallback, Bound bound = Bound::any) const;
  double as_number(Bound bound = Bound::any) const;
  /// An integer >= min_value.
  long integer(const std::string& key, long min_value = 0) const;
  long integer_or(const std::string& key, long fallback, long min_value = 0) const;
  long as_integer(long min_value = 0) const;
  std::vector<long> integer_list(const std::string& key, long min_value = 0) const;
  std::string string(const std::string& key) const;
  std::string string_or(const std::string& key, const std::string& fallback) const;
  std::string as_string() const;
  /// One of `choices`, else "must be one of a, b, c".
  std::string choice(const std::string& key, std::initializer_list<const char*> choices) const;
  std::string choice_or(const std::string& key, std::initializer_list<const char*> choices,
                        const std::string& fallback) const;
  bool boolean_or(const std::string& key, bool fallback) const;

  /// Throws InputError "<file>:<line>: <path>[.key] = <value>: <rule>".
  [[noreturn]] void fail(const std::string& key, const std::string& rule) const;
  /// Prefix "<file>:<line>: <path>" for messages raised by section parsers.
  std::string where(const std::string& key = "") const;

  const YAML::Node& yaml() const { return node_; }

 private:
  std::string child_path(const std::string& key) const;
  DesignNode make(YAML::Node node, std::string path) const;
  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::shared_ptr<const Symbols> symbols_;
  std::shared_ptr<const std::map<std::string, std::string>> symbol_places_;
};

// "Did you mean" hints (core/text.hpp), under the names the design code has always used.
using blue::edit_distance;
using blue::nearest;

}  // namespace blue::design
