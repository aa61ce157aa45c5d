// Heap allocations made by the process so far: a program that links allocation_count.cpp has every malloc
// counted (Eigen's matrices and the standard library's operator new both end there). glibc only; not in a
// sanitizer build, whose runtime owns malloc (AllocationsSoFar then returns nothing).
#pragma once

#include <cstdint>
#include <optional>

namespace gazecast::bench {

struct AllocationCount {
  uint64_t allocations = 0;
  uint64_t bytes = 0;
};

std::optional<AllocationCount> AllocationsSoFar();

}  // namespace gazecast::bench
