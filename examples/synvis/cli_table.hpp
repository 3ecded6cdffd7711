// `synvis run`'s table of one query's counts and timings, for people (the JSON is for tools).
#pragma once
#include <ostream>

#include <synvis/results.hpp>

namespace synvis::cli {

// Whether the times printed are a session's first frame, which compiles shaders (and, on Mesa, JITs
// them at the first draw) and allocates, or medians of frames after it (`synvis run --frames N`).
enum class TimedFrame { first, warm };

void printTable(std::ostream& out, const QueryResult& result, TimedFrame timed = TimedFrame::warm);

}  // namespace synvis::cli
