#pragma once
/// The sources of a check card's numbers, as the report writers name them: traced by the check
/// library (check/input_sources.hpp), printed here.
#include "check/input_sources.hpp"

namespace blue::reports {
using check::source_text;
using check::source_where;
using check::trace_sources;
}  // namespace blue::reports
