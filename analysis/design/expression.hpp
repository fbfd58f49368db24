#pragma once
/// Quantities written as arithmetic on named design dimensions, so that a design states each
/// length once and everything that depends on it follows:
///
///   robot:
///     dimensions:
///       femur: 0.20 m
///       shin: 0.20 m
///       foot_length: 70 mm
///       shin_hole_spacing: shin - foot_length     # a dimension may use the ones above it
///   bodies: ... pose: {xyz: [femur - 40 mm, 0 mm, 0 mm]}
///   printed_parts: femur: bending_lever: femur - 10 mm
///
/// Grammar: expr = term {('+'|'-') term}; term = factor {('*'|'/') factor};
/// factor = ['+'|'-'] factor | '(' expr ')' | name | number [unit]. A unit is written
/// without spaces inside an expression ("40 mm", "2 N*m", "0.5*femur"). Sums need the same
/// dimension; products and quotients combine dimensions. Everything is SI after evaluation.
#include <map>
#include <string>
#include <string_view>

#include "core/units.hpp"

namespace blue::design {

/// Longest expression evaluated [characters]: a design's expressions are a line long; a longer
/// text is refused before parsing, naming this limit.
inline constexpr std::size_t kMaxExpressionLength = 4096;
/// Deepest nesting of parentheses and unary signs: the evaluator is recursive, and 20,000
/// nested parentheses would overflow the stack. Refused naming this limit.
inline constexpr int kMaxExpressionDepth = 64;

/// Named quantities an expression may use (SI values with their dimension).
using Symbols = std::map<std::string, units::Quantity, std::less<>>;

/// True when `text` contains one of `symbols` as a whole word (so it is an expression).
bool mentions_symbol(std::string_view text, const Symbols& symbols);

/// Evaluates `text`. Throws InputError naming the text and the position for a syntax error,
/// an unknown name (with the nearest known one), a sum of different dimensions, a division
/// by zero, a non-finite result, a text longer than kMaxExpressionLength or nested deeper than
/// kMaxExpressionDepth.
units::Quantity evaluate_expression(std::string_view text, const Symbols& symbols);

}  // namespace blue::design
