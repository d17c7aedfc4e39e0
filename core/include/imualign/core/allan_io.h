#pragma once
// Reading sample columns from text/CSV recordings for the Allan engine.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace imualign {

struct SampleColumns {
    std::vector<std::vector<double>> columns;  // one vector per requested column, in request order
    std::int64_t rows = 0;                     // data rows read
    bool had_header = false;                   // a first non-numeric row was skipped as a header
};

// Reads the requested columns (1-based) of a text or CSV file in 1 MiB chunks.
// Fields are separated by commas, semicolons, tabs or spaces; blank lines and
// lines starting with '#' are skipped; a first row with no numeric field is a
// header. Each column vector is reserved once from a newline count (plus
// spare_capacity), so memory is one array per column without regrowth.
// Throws PreconditionError "<path>:<line>: ..." for a non-numeric, NaN or
// infinite value or a missing column, "<path>: ..." for an unreadable or empty file.
// Preconditions: columns non-empty, each >= 1.
SampleColumns readSampleColumns(const std::string &path, const std::vector<int> &columns,
                                std::size_t spare_capacity = 1);

}  // namespace imualign
