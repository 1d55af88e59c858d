#include "load_options.hpp"

#include "liftdyn/shiplift/state_space.hpp"
#include "options.hpp"

namespace liftdyn::cli {

void add_load_input_option(CLI::App* command, std::string& input) {
  command->add_option("--input", input, "the load (state-space's input names)")
      ->required()
      ->check(CLI::IsMember(enum_name_list<LoadInput>()));
}

void add_response_outputs_option(CLI::App* command, std::vector<std::string>& outputs) {
  command->add_option("--outputs", outputs, "comma-separated responses (default: all)")
      ->delimiter(',')
      ->check(CLI::IsMember(enum_name_list<ResponseOutput>()));
}

}  // namespace liftdyn::cli
