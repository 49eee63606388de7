// SPDX-License-Identifier: MIT
#pragma once
// Shared by the contenders: benchmark names and registration.
// Names read "contender/key:value/...", e.g. "moments/scheme:chaikin/D:2/T:double/n:4096";
// the ratios script parses them.

#include <benchmark/benchmark.h>

#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>

namespace submoments_bench {

template <class T>
std::string type_name() {
    if constexpr (std::is_same_v<T, float>) return "float";
    else if constexpr (std::is_same_v<T, double>) return "double";
    else return "mpq";
}

/// "key:value" fields joined by '/', after the contender's name.
inline std::string bench_name(std::string contender) { return contender; }
template <class Value, class... Rest>
std::string bench_name(std::string contender, const char* key, const Value& value, Rest&&... rest) {
    std::string v;
    if constexpr (std::is_arithmetic_v<Value>) v = std::to_string(value);
    else v = std::string(value);
    return bench_name(contender + "/" + key + ":" + v, std::forward<Rest>(rest)...);
}

/// Registers f(state) under name; items processed = control points per iteration.
template <class F>
void add(const std::string& name, std::size_t points, F f) {
    benchmark::RegisterBenchmark(name.c_str(), [f, points](benchmark::State& state) {
        f(state);
        state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * points));
    });
}

/// Runs fn once at static initialisation: how each contender's file registers itself.
struct registrar {
    template <class F>
    explicit registrar(F fn) { fn(); }
};

}  // namespace submoments_bench
