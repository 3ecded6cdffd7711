// What the crossover sweep measured, and how it is reported: the crossover table (fastest strategy
// and best k per resolution, with the margin to the runner-up) and the two plots.
#pragma once
#include <iosfwd>
#include <string>
#include <vector>

#include "examples/synvis/bench_lists.hpp"
#include "examples/synvis/bench_sweep.hpp"

namespace synvis::cli {

struct CrossoverRow {
    std::string scene, backend, context, algorithm;
    ViewSize size;
    StrategyResult strategy;  // runs already summarised and dropped
    std::string count_encoding;
    std::string note;
};

// One block per (scene, algorithm, back end), then one over every back end; rows per resolution.
void printCrossoverTable(std::ostream& out, const std::vector<CrossoverRow>& rows);

// crossover_time.png and crossover_best_k.png in `dir` for the first scene and algorithm measured;
// returns one line per plot that could not be made.
std::vector<std::string> writeCrossoverPlots(const std::string& dir, const std::vector<CrossoverRow>& rows);

}  // namespace synvis::cli
