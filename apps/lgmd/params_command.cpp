// `lgmd params`: prints the parameters (Table 1 by default) as a commented TOML file.
#include <cstdio>

#include "commands.hpp"
#include "lgmd/io/params_file.hpp"
#include "param_options.hpp"

namespace lgmd::cli {

void add_params_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("params", "Print the detector parameters as a commented TOML file");
  cmd->footer(
      "Examples:\n"
      "  lgmd params > my.toml                 # Table 1 defaults, ready to edit\n"
      "  lgmd params --params my.toml --set T_s=30   # the values a run would use\n");
  auto options = std::make_shared<ParamOptions>();
  add_param_options(*cmd, *options);
  cmd->callback([options] {
    const std::string text = io::params_to_toml(resolve_params(*options));
    std::fwrite(text.data(), 1, text.size(), stdout);
  });
}

}  // namespace lgmd::cli
