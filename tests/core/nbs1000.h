#pragma once
// The NBS 1000-point data set (NIST SP 1065): a formula, so the tests generate it.
#include <cstdint>
#include <vector>

inline std::vector<double> nbs1000Rate()
{
    std::vector<double> y;
    y.reserve(1001);
    std::uint64_t n = 1234567890;
    for (int i = 0; i < 1000; ++i) {  // the first value is n0 itself
        y.push_back(static_cast<double>(n) / 2147483647.0);
        n = (16807 * n) % 2147483647ULL;
    }
    return y;
}
