// core/quad/parallel_cycles.h — independent per-cycle jobs on a few threads (thesis 3.2 lays
// out each cycle on its own; 3.3 joins them afterwards).
#pragma once
#include <functional>

namespace sketchlift::quad {

/// Threads a call may use when it asks for `requested` (<= 0: hardware_concurrency()).
int layout_thread_count(int requested);

/// Runs job(i) for every i in [0, n) on up to layout_thread_count(threads) threads, the
/// caller's included, claiming indices in increasing order. Threads beyond the caller's come
/// from one process-wide budget: a helper thread is started only while all calls together
/// hold fewer than hardware_concurrency() threads, and it leaves, between two jobs, while
/// they hold more. The callers' own threads always work. So concurrent requests on a server
/// share the cores instead of multiplying their threads: a lone request uses every core, a
/// full server about one per request.
/// Once a job throws, no further index is claimed; after the running jobs end, the exception
/// of the lowest index that threw is rethrown. Every index below it has run, so the outcome
/// is the serial loop's, provided each job writes only its own results.
void parallel_cycles(int n, int threads, const std::function<void(int)>& job);

}  // namespace sketchlift::quad
