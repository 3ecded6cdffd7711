// A command's options: CLI11 writes into them while parsing and the command reads them afterwards,
// so each command keeps one set for the whole run.
#pragma once
#include <string>

#include <CLI/CLI.hpp>

namespace synvis::cli {

// Adds the subcommand `name` to `parent` and points `options` at that command's one set of options.
template <class Options>
CLI::App* addCommandWithStorage(CLI::App& parent, Options*& options, const std::string& name,
                                const std::string& description) {
    static Options storage;
    options = &storage;
    return parent.add_subcommand(name, description);
}

}  // namespace synvis::cli
