#include "lgmd/tune/objective.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace lgmd::tune {

namespace {

std::string trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) {
    s.remove_suffix(1);
  }
  return std::string(s);
}

double parse_bound(const std::string& term, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v) || v < 0.0 || v > 1.0) {
    throw ObjectiveError("objective term '" + term + "': the bound must be a rate between 0 and 1");
  }
  return v;
}

constexpr double kNoLead = -1e6;

}  // namespace

Objective parse_objective(std::string_view text) {
  Objective o;
  o.text = std::string(text);
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string term = trim(text.substr(start, comma - start));
    start = comma + 1;
    ObjectiveTerm t;
    if (term == "hit") {
      t.kind = ObjectiveTerm::Kind::hit;
    } else if (term == "lead") {
      t.kind = ObjectiveTerm::Kind::lead;
    } else if (term == "far") {
      t.kind = ObjectiveTerm::Kind::far;
    } else if (term == "balanced") {
      t.kind = ObjectiveTerm::Kind::balanced;
    } else if (term == "success") {
      t.kind = ObjectiveTerm::Kind::success;
    } else if (term == "fav") {
      t.kind = ObjectiveTerm::Kind::false_avoid;
    } else if (term.rfind("far<=", 0) == 0) {
      t.kind = ObjectiveTerm::Kind::far_at_most;
      t.bound = parse_bound(term, trim(term.substr(5)));
      t.bounded = true;
    } else if (term.rfind("fav<=", 0) == 0) {
      t.kind = ObjectiveTerm::Kind::false_avoid;
      t.bound = parse_bound(term, trim(term.substr(5)));
      t.bounded = true;
    } else {
      throw ObjectiveError("unknown objective term '" + term +
                           "' (far<=X, hit, lead, far, balanced; flights: fav<=X, fav, success)");
    }
    o.terms.push_back(t);
    if (comma == text.size()) {
      break;
    }
  }
  return o;
}

std::vector<double> Objective::score(const Metrics& m) const {
  const eval::Summary& s = m.summary;
  const double far = s.false_alarm_rate.value_or(0.0);
  const double hit = s.hit_rate.value_or(0.0);
  std::vector<double> out;
  for (const ObjectiveTerm& t : terms) {
    switch (t.kind) {
      case ObjectiveTerm::Kind::far_at_most: out.push_back(-std::max(0.0, far - t.bound)); break;
      case ObjectiveTerm::Kind::hit: out.push_back(hit); break;
      case ObjectiveTerm::Kind::far: out.push_back(-far); break;
      case ObjectiveTerm::Kind::balanced: out.push_back(hit - far); break;
      case ObjectiveTerm::Kind::lead:
        out.push_back(s.median_lead_s ? *s.median_lead_s : s.median_lead_frames.value_or(kNoLead));
        break;
      case ObjectiveTerm::Kind::success: out.push_back(m.success_rate); break;
      case ObjectiveTerm::Kind::false_avoid:
        out.push_back(t.bounded ? -std::max(0.0, m.false_avoid_rate - t.bound) : -m.false_avoid_rate);
        break;
    }
  }
  return out;
}

bool better(const std::vector<double>& a, const std::vector<double>& b) {
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    if (a[i] != b[i]) {
      return a[i] > b[i];
    }
  }
  return false;
}

}  // namespace lgmd::tune
