#pragma once
/// A minimum member size for the SIMP options, by a density filter plus Heaviside projection.
#include <string>

#include "topopt/problem.hpp"
#include "topopt/simp.hpp"

namespace blue::topopt {

/// Minimum member size by projection (Guest, Prevost & Belytschko, "Achieving minimum length
/// scale in topology optimization using nodal design variables and projection functions",
/// Int J Numer Meth Eng 61:238-254, 2004): a density filter of radius rmin followed by a
/// Heaviside projection makes solid members at least 2 rmin wide, so `min_member` [m] > 0 sets
/// the heaviside filter and rmin = max(rmin, min_member / (2 h)) [elements]. Our projection's
/// threshold is volume-preserving (about 0.5, not Guest's 0), with which the bound is
/// approximate (Wang, Lazarov & Sigmund 2011 show only the robust formulation imposes it
/// exactly); 0 leaves the options unchanged, and so does a min_member the density filter's own
/// length scale already covers (min_member <= 2 rmin h: members of the filtered field are about
/// 2 rmin wide; the projection would only sharpen the boundary). Returns a note describing what
/// was set.
std::string apply_min_member(SimpOptions& options, const Grid& grid, double min_member);

}  // namespace blue::topopt
