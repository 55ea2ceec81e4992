#include "engine/core/threads.h"

#include <tbb/info.h>

#include <algorithm>

namespace illum {

int arenaThreads(int requested) {
    if (requested <= 0) return 0;
    return std::min(requested, tbb::info::default_concurrency());
}

}  // namespace illum
