#pragma once

#include <functional>

namespace cellfly::core {

struct ScalarMinimum {
  double x = 0.0;
  double value = 0.0;
};

struct ScalarMinimumOptions {
  int scan_points = 512;  ///< coarse grid that locates the global minimum's bracket
  double x_tolerance = 1e-9;
};

/// The global minimum of a smooth f on [lo, hi] given its derivative df: a coarse scan of f
/// picks the best grid cell, then the zero of df inside that cell is found by Brent's
/// root-finding method (bisection safeguarded inverse quadratic interpolation). Working on the
/// derivative is what gives x to x_tolerance: near a minimum f is flat to sqrt(machine
/// epsilon), so a search on f alone can only place x to about 1e-8 relative.
/// The end points are candidates too (a minimum on the boundary). Local minima narrower than
/// the scan's grid step can be missed. Throws std::invalid_argument if lo > hi.
ScalarMinimum minimise_smooth(const std::function<double(double)>& f, const std::function<double(double)>& df,
                              double lo, double hi, const ScalarMinimumOptions& options = {});

/// A zero of g on [a, b] where g(a) and g(b) have opposite signs (or one is zero), by Brent's
/// method, to |x - x*| <= tolerance. Throws std::invalid_argument if the signs agree.
double find_root(const std::function<double(double)>& g, double a, double b, double tolerance = 1e-12);

}  // namespace cellfly::core
