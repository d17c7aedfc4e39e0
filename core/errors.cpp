#include "imualign/core/errors.h"

#include <charconv>
#include <sstream>

namespace imualign {

std::string formatNumber(double value)
{
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, value);
    return std::string(buf, r.ptr);
}

void require(bool ok, const std::string &what, double value, const std::string &rule)
{
    if (!ok)
        throw PreconditionError(what + " = " + formatNumber(value) + ": " + rule);
}

std::string formatFixed(double value, int decimals)
{
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(decimals);
    s << value;
    return s.str();
}

std::string formatSignificant(double value, int digits)
{
    std::ostringstream s;
    s.precision(digits);
    s << value;
    return s.str();
}

}  // namespace imualign
