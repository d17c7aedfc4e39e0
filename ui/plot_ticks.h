#pragma once
// Private to ui/: the tick step of the QPainter plots (live plots, soak plot).

#include <cmath>

namespace imualign::ui::detail {

// The smallest of 1, 2, 5 x 10^k that is >= v (1 for v <= 0 or NaN).
inline double niceCeil(double v)
{
    if (!(v > 0))
        return 1;
    const double p = std::pow(10.0, std::floor(std::log10(v)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= v * (1 - 1e-9))
            return m * p;
    return 10 * p;
}

}  // namespace imualign::ui::detail
