#pragma once
// The options that name the loads and responses of the forced model (shiplift/state_space.hpp), shared by
// state-space, frequency-response, forced-response and random-response.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace liftdyn::cli {

/// --input: one load by its state-space name (ground-acceleration, chamber-moment, ...), required.
void add_load_input_option(CLI::App* command, std::string& input);
/// --outputs: comma-separated responses by their state-space names; `outputs` holds the default (all).
void add_response_outputs_option(CLI::App* command, std::vector<std::string>& outputs);

}  // namespace liftdyn::cli
