// Which observers a `synvis batch` process takes: every N-th, from --shard i/N or from the
// scheduler's environment (Slurm job arrays, Kubernetes indexed Jobs).
#pragma once
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

namespace synvis::cli {

struct Shard {
    std::size_t index = 0, count = 1;  // this process takes observers o with o % count == index
    bool takes(std::size_t observer) const { return observer % count == index; }
};

// The environment, as getenv reads it (a parameter so tests can give their own).
using EnvironmentLookup = std::function<std::optional<std::string>(const char* name)>;
EnvironmentLookup processEnvironment();

// "i/N" (0 <= i < N), "auto", or empty (the whole batch). "auto" reads SLURM_ARRAY_TASK_ID with
// SLURM_ARRAY_TASK_COUNT, else JOB_COMPLETION_INDEX with `count_option` (--shard-count) or
// SYNVIS_SHARD_COUNT. On a problem: none, and `problem` says what, naming the option or variable.
std::optional<Shard> parseShard(const std::string& text, std::optional<std::size_t> count_option,
                                const EnvironmentLookup& environment, std::string& problem);

}  // namespace synvis::cli
