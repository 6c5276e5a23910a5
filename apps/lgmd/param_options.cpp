#include "param_options.hpp"

#include "lgmd/io/params_file.hpp"

namespace lgmd::cli {

void add_param_options(CLI::App& command, ParamOptions& options) {
  command.add_option("--params", options.file, "TOML file of detector parameters (see `lgmd params`)")
      ->type_name("FILE");
  command.add_option("--set", options.sets, "Override one parameter, e.g. --set T_s=30 --set s_rule=rectified")
      ->type_name("NAME=VALUE")
      ->allow_extra_args(false);
}

Params resolve_params(const ParamOptions& options) {
  Params params;
  if (!options.file.empty()) {
    params = io::load_params_file(options.file, params);
  }
  for (const std::string& assignment : options.sets) {
    io::apply_param_assignment(params, assignment);
  }
  return params;
}

}  // namespace lgmd::cli
