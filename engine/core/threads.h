#pragma once
// The thread count a --threads request becomes, for every tbb::task_arena illum makes.

namespace illum {

// `requested` threads (0: every core TBB may use) as a task_arena's concurrency: 0 stays
// 0 (the caller's automatic), and a count above the cores TBB may use becomes that many
// cores. TBB would run no more threads than that anyway, and would say so on stderr
// ("The number of workers is currently limited ..."); images are the same bytes at any
// count.
int arenaThreads(int requested);

}  // namespace illum
