// `synvis run`'s table of one query's counts and timings, for people (the JSON is for tools).
#pragma once
#include <ostream>

#include <synvis/results.hpp>

namespace synvis::cli {

void printTable(std::ostream& out, const QueryResult& result);

}  // namespace synvis::cli
