#pragma once
// The number of heap allocations the test program has made so far: moments.cpp replaces the
// global operator new to count them.

#include <cstddef>

namespace test {
std::size_t allocation_count();
}  // namespace test
