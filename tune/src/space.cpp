#include "lgmd/tune/space.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "lgmd/io/params_file.hpp"

namespace lgmd::tune {

namespace {

const ParamInfo& info(std::size_t id) {
  return param_table()[id];
}

std::size_t id_of(std::string_view name) {
  const ParamInfo* p = find_param(name);
  return static_cast<std::size_t>(p - param_table().data());
}

std::string where(std::string_view source, const toml::source_region& region, std::string_view key) {
  std::string out(source);
  if (region.begin.line > 0) {
    out += ":" + std::to_string(region.begin.line);
  }
  return out + ": " + std::string(key) + ": ";
}

double number(const toml::node& node, const std::string& at, const char* what) {
  if (const auto v = node.value<double>()) {
    return *v;
  }
  throw SpaceError(at + what + " must be a number");
}

// Checks bounds against the registry: both valid values of the parameter, lo < hi, log needs lo > 0.
void check(Dimension& d, const std::string& at) {
  const ParamInfo& p = info(d.param);
  Params probe;
  if (!std::isfinite(d.lo) || !std::isfinite(d.hi)) {
    throw SpaceError(at + "bounds must be finite");
  }
  if (!(d.lo < d.hi)) {
    throw SpaceError(at + "min must be below max");
  }
  for (const double v : {d.lo, d.hi}) {
    if (auto r = set_param(probe, d.param, v); !r) {
      throw SpaceError(at + "bound " + std::to_string(v) + " is not a valid value (" + std::string(r.error().problem) +
                       ")");
    }
  }
  if (d.log_scale && d.lo <= 0.0) {
    throw SpaceError(at + "a log scale needs min > 0");
  }
  if (p.kind == ParamKind::integer && std::floor(d.hi) - std::ceil(d.lo) < 1.0) {
    throw SpaceError(at + "an integer range needs at least two values");
  }
}

}  // namespace

std::string_view Dimension::name() const {
  return info(param).name;
}

double Dimension::decode(double u) const {
  u = std::clamp(u, 0.0, 1.0);
  const ParamInfo& p = info(param);
  if (p.kind == ParamKind::choice) {
    const auto count = static_cast<double>(choices.size());
    const auto k = std::min(static_cast<std::size_t>(u * count), choices.size() - 1);
    return choices[k];
  }
  double v = log_scale ? std::exp(std::log(lo) + u * (std::log(hi) - std::log(lo))) : lo + u * (hi - lo);
  if (p.kind == ParamKind::integer) {
    v = std::clamp(std::round(v), std::ceil(lo), std::floor(hi));
  }
  return std::clamp(v, lo, hi);
}

double Dimension::encode(double value) const {
  if (info(param).kind == ParamKind::choice) {
    const auto it = std::find(choices.begin(), choices.end(), static_cast<int>(std::lround(value)));
    const auto k = it == choices.end() ? 0 : it - choices.begin();
    return (static_cast<double>(k) + 0.5) / static_cast<double>(choices.size());
  }
  const double v = std::clamp(value, lo, hi);
  return log_scale ? (std::log(v) - std::log(lo)) / (std::log(hi) - std::log(lo)) : (v - lo) / (hi - lo);
}

Params SearchSpace::decode(std::span<const double> unit) const {
  Params p = fixed;
  for (std::size_t i = 0; i < dims.size(); ++i) {
    // Decoded values lie inside checked bounds, so set_param cannot fail here.
    (void)set_param(p, dims[i].param, dims[i].decode(unit[i]));
  }
  return p;
}

std::vector<double> SearchSpace::encode(const Params& params) const {
  std::vector<double> u(dims.size());
  for (std::size_t i = 0; i < dims.size(); ++i) {
    u[i] = dims[i].encode(get_param(params, dims[i].param));
  }
  return u;
}

SearchSpace default_space(const Params& base) {
  SearchSpace s;
  s.fixed = base;
  auto add = [&](std::string_view name, double lo, double hi, bool log_scale) {
    Dimension d;
    d.param = id_of(name);
    d.lo = lo;
    d.hi = hi;
    d.log_scale = log_scale;
    s.dims.push_back(d);
  };
  auto add_choice = [&](std::string_view name, std::vector<int> choices) {
    Dimension d;
    d.param = id_of(name);
    d.choices = std::move(choices);
    s.dims.push_back(d);
  };
  // Each model's few parameters that set its sensitivity (docs/models/); the rest keep their defaults. The decision
  // rule is searched for every model: consecutive or window (n_sp of n_window = 10 frames).
  switch (base.model) {
    case Model::paper:
      add("T_de", 20, 2000, true);
      add("C1", 0, 300, false);
      add("C2", 10, 300, true);
      add("T_s", 5, 95, false);
      add("n_sp", 1, 10, false);
      add("T_FFI", 5, 255, true);
      add("W_I", 0, 2, false);
      add_choice("s_rule", {0, 1});
      return s;
    case Model::onoff:
    case Model::adaptive:
      add("T_de", 1, 300, true);
      add("onoff_w_on", 0, 3, false);
      add("onoff_w_off", 0, 3, false);
      add("sfa_tau", 2, 100, true);
      add("T_s", 20, 92, false);
      break;
    case Model::dlgmd:
      add("dlgmd_a", 0, 4, false);
      add("dlgmd_T_g", 0.01, 2, true);
      add("dlgmd_k", 0.0005, 0.1, true);
      add("T_s", 5, 95, false);
      break;
    case Model::horn: add("T_s", 5, 100, false); break;
    case Model::lplc2:
      add("lplc_sigma", 0.5, 2, false);
      add("T_s", 5, 95, false);
      break;
  }
  add("n_sp", 1, 10, false);
  add("T_FFI", 5, 255, true);
  add_choice("decision", {0, 1});
  return s;
}

SearchSpace parse_space_toml(std::string_view text, std::string_view source, const Params& base) {
  toml::table table;
  try {
    table = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << source << ":" << e.source().begin.line << ": " << e.description();
    throw SpaceError(msg.str());
  }
  SearchSpace s;
  s.fixed = base;
  // toml++ iterates keys in sorted order; the file's order is the one users expect in reports.
  std::vector<std::pair<std::string, const toml::node*>> entries;
  for (const auto& [key, value] : table) {
    entries.emplace_back(std::string(key.str()), &value);
  }
  std::stable_sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    const auto& x = a.second->source().begin;
    const auto& y = b.second->source().begin;
    return x.line != y.line ? x.line < y.line : x.column < y.column;
  });
  for (const auto& [name, node_ptr] : entries) {
    const toml::node& node = *node_ptr;
    const std::string at = where(source, node.source(), name);
    const ParamInfo* p = find_param(name);
    if (p == nullptr) {
      throw SpaceError(at + "unknown parameter (see `lgmd params`)");
    }
    const std::size_t id = id_of(name);
    for (const Dimension& d : s.dims) {
      if (d.param == id) {
        throw SpaceError(at + "given twice");
      }
    }
    Dimension d;
    d.param = id;
    if (p->kind == ParamKind::choice && node.is_array()) {
      for (const auto& item : *node.as_array()) {
        const auto value = item.value<std::string>();
        bool found = false;
        for (std::size_t k = 0; value && k < p->choice_count; ++k) {
          if (*value == p->choices[k]) {
            d.choices.push_back(static_cast<int>(k));
            found = true;
          }
        }
        if (!found) {
          throw SpaceError(at + "choices must be names of values (literal, rectified)");
        }
      }
      if (d.choices.empty()) {
        throw SpaceError(at + "needs at least one choice");
      }
      s.dims.push_back(d);
      continue;
    }
    if (const auto* array = node.as_array()) {
      if (array->size() != 2) {
        throw SpaceError(at + "a range is [min, max]");
      }
      d.lo = number(*array->get(0), at, "min");
      d.hi = number(*array->get(1), at, "max");
    } else if (const auto* t = node.as_table()) {
      for (const auto& [k, v] : *t) {
        if (k != "min" && k != "max" && k != "scale") {
          throw SpaceError(at + "unknown key '" + std::string(k.str()) + "' (min, max, scale)");
        }
      }
      if (!t->contains("min") || !t->contains("max")) {
        throw SpaceError(at + "a range needs min and max");
      }
      d.lo = number(*t->get("min"), at, "min");
      d.hi = number(*t->get("max"), at, "max");
      if (const auto* scale = t->get("scale")) {
        const auto v = scale->value<std::string>();
        if (!v || (*v != "linear" && *v != "log")) {
          throw SpaceError(at + "scale must be \"linear\" or \"log\"");
        }
        d.log_scale = *v == "log";
      }
    } else {
      // A fixed value, with the parameter files' rules and messages.
      std::string value;
      if (const auto str = node.value_exact<std::string>()) {
        value = *str;
      } else if (const auto num = node.value_exact<double>()) {
        std::ostringstream digits;
        digits.precision(17);
        digits << *num;
        value = digits.str();
      } else if (const auto integer = node.value_exact<std::int64_t>()) {
        value = std::to_string(*integer);
      } else {
        throw SpaceError(at + "must be a range [min, max], a table {min, max, scale}, a list of choices or a value");
      }
      try {
        io::apply_param_text(s.fixed, name, value);
      } catch (const io::ParamsError& e) {
        throw SpaceError(at + e.what());
      }
      s.fixed_names.push_back(name);
      continue;
    }
    if (p->kind == ParamKind::choice) {
      throw SpaceError(at + "a choice is searched as a list of value names");
    }
    check(d, at);
    s.dims.push_back(d);
  }
  if (s.dims.empty()) {
    throw SpaceError(std::string(source) + ": no parameter to search");
  }
  return s;
}

SearchSpace load_space_file(const std::string& path, const Params& base) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw SpaceError(path + ": cannot read the space file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_space_toml(text.str(), path, base);
}

std::string space_to_toml(const SearchSpace& space) {
  std::ostringstream out;
  out.precision(17);
  for (const std::string& name : space.fixed_names) {
    const ParamInfo* p = find_param(name);
    const double v = get_param(space.fixed, id_of(name));
    if (p->kind == ParamKind::choice) {
      out << name << " = \"" << p->choices[static_cast<std::size_t>(v)] << "\"\n";
    } else {
      out << name << " = " << v << "\n";
    }
  }
  for (const Dimension& d : space.dims) {
    const ParamInfo& p = info(d.param);
    out << p.name << " = ";
    if (p.kind == ParamKind::choice) {
      out << "[";
      for (std::size_t k = 0; k < d.choices.size(); ++k) {
        out << (k ? ", " : "") << "\"" << p.choices[d.choices[k]] << "\"";
      }
      out << "]\n";
    } else {
      out << "{ min = " << d.lo << ", max = " << d.hi << ", scale = \"" << (d.log_scale ? "log" : "linear") << "\" }\n";
    }
  }
  return out.str();
}

}  // namespace lgmd::tune
