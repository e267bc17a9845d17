// The thread count of a parallel loop. Output never depends on it (a render is
// deterministic for any thread count); only the time does.
#pragma once

#include <omp.h>

namespace rlab {

// A `threads` setting (RenderSettings::threads and the like) as an OpenMP num_threads
// value: 0 (or less) means every core, omp_get_max_threads().
inline int thread_count(int threads) { return threads > 0 ? threads : omp_get_max_threads(); }

}  // namespace rlab
