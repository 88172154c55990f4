// The subcommands of the eom program; each registers its options on the app
// and returns the function that runs it.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace eom::cli {

using Run = std::function<void()>;

/// `eom eval`: numeric terms of the equations of motion at a state.
Run add_eval(CLI::App& app);

}  // namespace eom::cli
