#include "examples/synvis/batch_shard.hpp"

#include <cstdlib>

namespace synvis::cli {
namespace {

// A whole number of at most 9 digits (shard indices and counts are small).
std::optional<std::size_t> parseCount(const std::string& text) {
    if (text.empty() || text.size() > 9) return std::nullopt;
    std::size_t value = 0;
    for (char c : text) {
        if (c < '0' || c > '9') return std::nullopt;
        value = value * 10 + std::size_t(c - '0');
    }
    return value;
}

std::optional<Shard> checked(std::size_t index, std::size_t count, const std::string& from, std::string& problem) {
    if (count == 0) {
        problem = from + ": the shard count must be at least 1";
        return std::nullopt;
    }
    if (index >= count) {
        problem = from + ": the shard index " + std::to_string(index) + " must be below the count " +
                  std::to_string(count) + " (indices start at 0)";
        return std::nullopt;
    }
    return Shard{index, count};
}

std::optional<std::size_t> fromEnvironment(const EnvironmentLookup& environment, const char* name,
                                           std::string& problem) {
    const std::optional<std::string> text = environment(name);
    if (!text) return std::nullopt;
    const std::optional<std::size_t> value = parseCount(*text);
    if (!value) problem = std::string("--shard auto: ") + name + "=" + *text + " is not a whole number";
    return value;
}

}  // namespace

EnvironmentLookup processEnvironment() {
    return [](const char* name) -> std::optional<std::string> {
        const char* value = std::getenv(name);
        return value ? std::optional<std::string>(value) : std::nullopt;
    };
}

std::optional<Shard> parseShard(const std::string& text, std::optional<std::size_t> count_option,
                                const EnvironmentLookup& environment, std::string& problem) {
    problem.clear();
    if (text.empty()) return Shard{};
    if (text != "auto") {
        const std::size_t slash = text.find('/');
        const std::optional<std::size_t> index = slash == std::string::npos ? std::nullopt : parseCount(text.substr(0, slash));
        const std::optional<std::size_t> count = slash == std::string::npos ? std::nullopt : parseCount(text.substr(slash + 1));
        if (!index || !count) {
            problem = "--shard " + text + ": expected i/N (this process's index from 0, and the number of shards) or auto";
            return std::nullopt;
        }
        return checked(*index, *count, "--shard " + text, problem);
    }
    // Slurm job arrays number tasks by SLURM_ARRAY_TASK_ID; --array=0-(N-1) makes them shard indices.
    const std::optional<std::size_t> slurm_id = fromEnvironment(environment, "SLURM_ARRAY_TASK_ID", problem);
    if (!problem.empty()) return std::nullopt;
    if (slurm_id) {
        const std::optional<std::size_t> slurm_count = fromEnvironment(environment, "SLURM_ARRAY_TASK_COUNT", problem);
        if (!problem.empty()) return std::nullopt;
        if (!slurm_count) {
            problem = "--shard auto: SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not";
            return std::nullopt;
        }
        return checked(*slurm_id, *slurm_count, "--shard auto (SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT)", problem);
    }
    // Kubernetes indexed Jobs give the index only; the count is the Job's `completions`.
    const std::optional<std::size_t> k8s_index = fromEnvironment(environment, "JOB_COMPLETION_INDEX", problem);
    if (!problem.empty()) return std::nullopt;
    if (k8s_index) {
        std::optional<std::size_t> count = count_option;
        if (!count) count = fromEnvironment(environment, "SYNVIS_SHARD_COUNT", problem);
        if (!problem.empty()) return std::nullopt;
        if (!count) {
            problem = "--shard auto: JOB_COMPLETION_INDEX is set; give the shard count with --shard-count N or "
                      "SYNVIS_SHARD_COUNT (the Job's completions)";
            return std::nullopt;
        }
        return checked(*k8s_index, *count, "--shard auto (JOB_COMPLETION_INDEX)", problem);
    }
    problem = "--shard auto: neither SLURM_ARRAY_TASK_ID (a Slurm job array) nor JOB_COMPLETION_INDEX (a Kubernetes "
              "indexed Job) is set; use --shard i/N";
    return std::nullopt;
}

}  // namespace synvis::cli
