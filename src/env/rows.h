// Internal to the env module: the one row-parallel loop over a map (the light search, the
// statistics, the SH projection, the built-in sky).
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace glance::detail {

/// body(j) for every row j in [0, h), in parallel in the caller's TBB arena. The callers give
/// each row results of its own and take sums across rows serially in row order afterwards, so
/// what they compute is the same bits on any number of threads as on one.
template <class Body> void for_each_row(int h, const Body& body) {
    tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& rows) {
        for (int j = rows.begin(); j < rows.end(); ++j) body(j);
    });
}

} // namespace glance::detail
