#pragma once
/// A shin optimization's result as a document of the stage cache's folder (`blue check --cache
/// DIR`, check/stage_cache.hpp): every field of a topopt::SimpResult but its options, which the
/// stage derives from the design before it looks (and which are part of the cache key through
/// the inputs they come from). Doubles are written with round-trip precision; NaN as null.
#include <optional>

#include <nlohmann/json.hpp>

#include "topopt/simp.hpp"

namespace blue::check {

nlohmann::json simp_to_json(const topopt::SimpResult& r);

/// The result back, with `options` as its options; nullopt when the document lacks a field or
/// has one of the wrong type (a file of an older layout is a miss, not an error).
std::optional<topopt::SimpResult> simp_from_json(const nlohmann::json& j, const topopt::SimpOptions& options);

}  // namespace blue::check
