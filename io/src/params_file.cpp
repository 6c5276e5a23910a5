#include "lgmd/io/params_file.hpp"

#include <toml++/toml.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

namespace lgmd::io {

namespace {

std::string describe(const Error& error) {
  char buf[160];
  format_error(error, buf, sizeof buf);
  return buf;
}

void set_number(Params& params, std::size_t id, double value, std::string_view where) {
  if (Expected<bool> ok = set_param(params, id, value); !ok) {
    throw ParamsError(std::string(where) + describe(ok.error()));
  }
}

void set_choice(Params& params, std::size_t id, std::string_view value, std::string_view where) {
  if (Expected<bool> ok = set_param_choice(params, id, value); !ok) {
    throw ParamsError(std::string(where) + describe(ok.error()));
  }
}

// "literal or rectified", "paper, onoff, adaptive, dlgmd, horn or lplc2".
std::string choice_list(const ParamInfo& info) {
  std::string out;
  for (std::size_t k = 0; k < info.choice_count; ++k) {
    out += k == 0 ? "" : k + 1 == info.choice_count ? " or " : ", ";
    out += info.choices[k];
  }
  return out;
}

std::string location(std::string_view source, const toml::source_region& region) {
  return std::string(source) + ":" + std::to_string(region.begin.line) + ": ";
}

// "W_I: not a parameter of model onoff (its parameters: ...)" where parameter `id` is not used by the selected model.
void check_model(const Params& params, std::size_t id, std::string_view where) {
  const ParamInfo& info = param_table()[id];
  if (used_by(info, params.model)) {
    return;
  }
  std::string own;
  for (const ParamInfo& p : param_table()) {
    if (used_by(p, params.model)) own += (own.empty() ? "" : ", ") + std::string(p.name);
  }
  throw ParamsError(std::string(where) + info.name + ": not a parameter of model " + model_name(params.model) +
                    " (its parameters: " + own + ")");
}

constexpr std::size_t kModelId = 10;

// Selecting a model starts from its defaults (docs/models/): the keys beside it apply on top, in any order.
void select_model(Params& params, const toml::node& node, std::string_view where) {
  if (!node.is_string()) {
    throw ParamsError(std::string(where) + "model: must be a string (" + choice_list(param_table()[kModelId]) + ")");
  }
  Params chosen;
  set_choice(chosen, kModelId, node.as_string()->get(), where);
  if (chosen.model != params.model) {
    params = default_params(chosen.model);
  }
}

void apply_table(Params& params, const toml::table& table, std::string_view source) {
  if (const toml::node* model = table.get("model")) {
    select_model(params, *model, location(source, model->source()));
  }
  for (const auto& [key, node] : table) {
    const std::string where = location(source, node.source());
    if (key.str() == "detector" && node.is_table()) {
      apply_table(params, *node.as_table(), source);
      continue;
    }
    const std::size_t id = param_id(key.str(), where);
    if (id == kModelId) {
      continue;
    }
    check_model(params, id, where);
    const ParamInfo& info = param_table()[id];
    if (info.kind == ParamKind::choice) {
      if (!node.is_string()) {
        throw ParamsError(where + std::string(info.name) + ": must be a string (" + choice_list(info) + ")");
      }
      set_choice(params, id, node.as_string()->get(), where);
    } else if (node.is_integer()) {
      set_number(params, id, static_cast<double>(node.as_integer()->get()), where);
    } else if (node.is_floating_point()) {
      set_number(params, id, node.as_floating_point()->get(), where);
    } else {
      throw ParamsError(where + std::string(info.name) + ": must be a number");
    }
  }
}

}  // namespace

std::size_t param_id(std::string_view name, std::string_view where) {
  const ParamInfo* info = find_param(name);
  if (info == nullptr) {
    // The paper's parameters and the decision rule's; the other models' are on their pages.
    std::string known;
    for (const ParamInfo& p : param_table()) {
      if (!used_by(p, Model::paper)) continue;
      known += known.empty() ? "" : ", ";
      known += p.name;
    }
    throw ParamsError(std::string(where) + "unknown parameter '" + std::string(name) + "' (known: " + known +
                      "; each model's own: docs/models/)");
  }
  return static_cast<std::size_t>(info - param_table().data());
}

double parse_param_value(std::size_t id, std::string_view value, std::string_view where) {
  const ParamInfo& info = param_table()[id];
  for (std::size_t k = 0; k < info.choice_count; ++k) {
    if (value == info.choices[k]) {
      return static_cast<double>(k);
    }
  }
  double number = 0.0;
  const char* end = value.data() + value.size();
  const auto [ptr, ec] = std::from_chars(value.data(), end, number);
  if (value.empty() || ec != std::errc() || ptr != end) {
    std::string expected = "a number";
    if (info.kind == ParamKind::choice) {
      expected = "one of ";
      for (std::size_t k = 0; k < info.choice_count; ++k) {
        expected += std::string(k == 0 ? "" : ", ") + info.choices[k];
      }
    }
    throw ParamsError(std::string(where) + info.name + ": '" + std::string(value) + "' is not " + expected);
  }
  return number;
}

Params parse_params_toml(std::string_view text, std::string_view source, const Params& base) {
  Params params = base;
  try {
    const toml::table table = toml::parse(text, source);
    apply_table(params, table, source);
  } catch (const toml::parse_error& e) {
    throw ParamsError(location(source, e.source()) + std::string(e.description()));
  }
  return params;
}

Params load_params_file(const std::string& path, const Params& base) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    throw ParamsError(path + ": cannot open parameter file");
  }
  std::string text;
  char chunk[4096];
  std::size_t got = 0;
  while ((got = std::fread(chunk, 1, sizeof chunk, file)) > 0) {
    text.append(chunk, got);
    if (text.size() > (1U << 20)) {
      std::fclose(file);
      throw ParamsError(path + ": parameter file is larger than 1 MiB");
    }
  }
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed) {
    throw ParamsError(path + ": cannot read parameter file");
  }
  return parse_params_toml(text, path, base);
}

void apply_param_text(Params& params, std::string_view name, std::string_view value) {
  const std::size_t id = param_id(name, "--set: ");
  if (id == kModelId) {
    Params chosen;
    set_choice(chosen, id, value, "--set: ");
    if (chosen.model != params.model) params = default_params(chosen.model);
    return;
  }
  check_model(params, id, "--set: ");
  const ParamInfo& info = param_table()[id];
  if (info.kind == ParamKind::choice) {
    set_choice(params, id, value, "--set: ");
    return;
  }
  set_number(params, id, parse_param_value(id, value, "--set "), "--set: ");
}

void apply_param_assignment(Params& params, std::string_view assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw ParamsError("--set: expected NAME=VALUE, got '" + std::string(assignment) + "'");
  }
  apply_param_text(params, assignment.substr(0, eq), assignment.substr(eq + 1));
}

std::string params_to_toml(const Params& params) {
  std::string out = params.model == Model::paper
                        ? "# lgmd detector parameters (Zhao et al. 2018, Table 1; see docs/model.md).\n"
                        : "# lgmd detector parameters of model " + std::string(model_name(params.model)) +
                              " (see docs/models/" + model_name(params.model) + ".md).\n";
  out += "# Use with `lgmd detect --params FILE`; override one with `--set NAME=VALUE`.\n\n";
  for (std::size_t id = 0; id < param_table().size(); ++id) {
    const ParamInfo& info = param_table()[id];
    if (!listed(params, id)) continue;
    out += "# ";
    out += info.description;
    out += "\n";
    out += info.name;
    out += " = ";
    const double value = get_param(params, id);
    if (info.kind == ParamKind::choice) {
      out += "\"";
      out += info.choices[static_cast<std::size_t>(value)];
      out += "\"";
    } else {
      char buf[32];
      const auto result = std::to_chars(buf, buf + sizeof buf, value);
      std::string text(buf, result.ptr);
      // TOML needs a decimal point to read a real back as a float; integers stay integers.
      if (info.kind == ParamKind::real && text.find_first_of(".eE") == std::string::npos) {
        text += ".0";
      }
      out += text;
    }
    out += "\n\n";
  }
  return out;
}

std::string param_value_text(std::size_t id, double value) {
  const ParamInfo& info = param_table()[id];
  if (info.kind == ParamKind::choice && value >= 0 && value < static_cast<double>(info.choice_count) &&
      value == static_cast<double>(static_cast<std::size_t>(value))) {
    return info.choices[static_cast<std::size_t>(value)];
  }
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, value);
  return {buf, result.ptr};
}

std::string param_refusal_reason(std::size_t id, double value) {
  const ParamInfo& info = param_table()[id];
  Params scratch;
  const Expected<bool> ok = set_param(scratch, id, value);
  // Accepted here: the running detector cannot use it (the integer path's W_I limit).
  std::string reason = ok ? "the detector cannot run it" : ok.error().problem;
  if (info.kind != ParamKind::choice) {
    reason += "; valid: " + std::string(info.min_exclusive ? "(" : "[") + param_value_text(id, info.min) + ", " +
              param_value_text(id, info.max) + "]" + (info.kind == ParamKind::integer ? ", integers" : "");
  }
  return reason;
}

}  // namespace lgmd::io
