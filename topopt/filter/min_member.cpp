// Minimum member size: see min_member.hpp.
#include "topopt/filter/min_member.hpp"

#include <cmath>
#include <cstdio>

#include "core/input_error.hpp"

namespace blue::topopt {

namespace {
std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char s[256];
  std::snprintf(s, sizeof s, f, a, b, c);
  return s;
}
}  // namespace

std::string apply_min_member(SimpOptions& o, const Grid& g, double min_member) {
  require(std::isfinite(min_member) && min_member >= 0, "min_member", min_member * 1e3, "mm", "must be >= 0");
  if (min_member == 0) return "";
  const double r = min_member / (2 * g.h);
  if (r <= o.rmin && o.filter == FilterKind::density)
    // The filter's own length scale (members about 2 rmin wide) is already at least the
    // minimum member: a projection would only sharpen the boundary, at the price of a
    // continuation that does not settle by the design-change criterion.
    return fmt("minimum member %.4g mm <= 2 rmin = %.4g mm: the density filter's length scale covers it "
               "(no projection)",
               min_member * 1e3, 2 * o.rmin * g.h * 1e3);
  o.filter = FilterKind::heaviside;
  const bool raised = r > o.rmin;
  if (raised) o.rmin = r;
  return fmt("minimum member %.4g mm: heaviside projection, rmin = %.4g elements", min_member * 1e3, o.rmin) +
         (raised ? std::string(" (raised to min_member / 2)")
                 : fmt(" (the filter radius already gives members of about %.4g mm)", 2 * o.rmin * g.h * 1e3));
}

}  // namespace blue::topopt
