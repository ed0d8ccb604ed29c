#include "app/params.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "app/errors.h"

namespace sf::app {

namespace {

// The shortest text that reads back as the same double: "0.1", not "0.10000000000000001", and
// all 17 digits of 2 pi, so that a value written out (fields.json, stats) sets the same run.
std::string formatNumber(double v) {
  for (int digits = 6;; ++digits) {
    std::ostringstream s;
    s.precision(digits);
    s << v;
    if (digits >= 17 || std::strtod(s.str().c_str(), nullptr) == v) return s.str();
  }
}

size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

std::string nearest(const std::string& name, const std::vector<std::string>& candidates) {
  std::string best;
  size_t bestDistance = size_t(-1);
  for (const auto& c : candidates) {
    const size_t d = editDistance(name, c);
    if (d < bestDistance) bestDistance = d, best = c;
  }
  return best;
}

namespace {

const char* typeName(ParamType t) {
  switch (t) {
    case ParamType::Float: return "float";
    case ParamType::Int: return "int";
    case ParamType::Bool: return "bool";
    case ParamType::Choice: return "choice";
  }
  return "?";
}

}  // namespace

std::string Param::text() const {
  switch (type) {
    case ParamType::Bool: return value != 0 ? "true" : "false";
    case ParamType::Choice: return choices.at(size_t(value));
    case ParamType::Int: return std::to_string(long(value));
    case ParamType::Float: return formatNumber(value);
  }
  return "";
}

std::string Param::rangeText() const {
  switch (type) {
    case ParamType::Bool: return "true|false";
    case ParamType::Choice: {
      std::string s;
      for (const auto& c : choices) s += (s.empty() ? "" : "|") + c;
      return s;
    }
    default: return "[" + formatNumber(min) + ", " + formatNumber(max) + "]";
  }
}

std::string floatRangeText() {
  // 8 digits: float's largest value as a float writes it (the double's 17 would say more than is there).
  char text[64];
  std::snprintf(text, sizeof text, "[%.8g, %.8g]", -double(std::numeric_limits<float>::max()), double(std::numeric_limits<float>::max()));
  return text;
}

bool fitsFloat(double v) { return std::abs(v) <= double(std::numeric_limits<float>::max()); }

Registry& Registry::addFloat(std::string name, double def, double min, double max, std::string unit, std::string help) {
  // A float parameter reaches the GPU as a float: a range beyond float's would admit values that
  // become infinite there.
  if (!(fitsFloat(min) && fitsFloat(max) && min <= def && def <= max))
    throw std::logic_error("parameter " + name + ": its range must hold its default and lie within float's");
  params_.push_back({std::move(name), ParamType::Float, def, def, min, max, std::move(unit), std::move(help), {}, false});
  return *this;
}

Registry& Registry::addInt(std::string name, int def, int min, int max, std::string unit, std::string help) {
  params_.push_back({std::move(name), ParamType::Int, double(def), double(def), double(min), double(max), std::move(unit), std::move(help), {}, false});
  return *this;
}

Registry& Registry::addBool(std::string name, bool def, std::string help) {
  params_.push_back({std::move(name), ParamType::Bool, def ? 1.0 : 0.0, def ? 1.0 : 0.0, 0, 1, "", std::move(help), {}, false});
  return *this;
}

Registry& Registry::addChoice(std::string name, std::string def, std::vector<std::string> choices, std::string help) {
  auto it = std::find(choices.begin(), choices.end(), def);
  if (it == choices.end()) throw std::logic_error("default of " + name + " is not one of its choices");
  const double index = double(it - choices.begin());
  params_.push_back({std::move(name), ParamType::Choice, index, index, 0, double(choices.size() - 1), "", std::move(help), std::move(choices), false});
  return *this;
}

Registry& Registry::rebuilds() {
  params_.back().rebuild = true;
  return *this;
}

bool Registry::has(const std::string& name) const {
  return std::any_of(params_.begin(), params_.end(), [&](const Param& p) { return p.name == name; });
}

std::string Registry::nearest(const std::string& name) const {
  std::vector<std::string> names;
  for (const auto& p : params_) names.push_back(p.name);
  return app::nearest(name, names);
}

const Param& Registry::param(const std::string& name) const {
  for (const auto& p : params_)
    if (p.name == name) return p;
  std::string valid;
  for (const auto& p : params_) valid += (valid.empty() ? "" : ", ") + p.name;
  std::string msg = "unknown parameter '" + name + "'";
  if (!params_.empty()) msg += " (did you mean '" + nearest(name) + "'?); valid parameters: " + valid;
  throw UsageError(msg);
}

Param& Registry::mutableParam(const std::string& name) { return const_cast<Param&>(param(name)); }

const std::string& Registry::choice(const std::string& name) const {
  const Param& p = param(name);
  if (p.type != ParamType::Choice) throw std::logic_error(name + " is not a choice parameter");
  return p.choices.at(size_t(p.value));
}

void Registry::assign(const std::string& assignment) {
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw UsageError("--set expects name=value, got '" + assignment + "'");
  set(assignment.substr(0, eq), assignment.substr(eq + 1));
}

void Registry::set(const std::string& name, const std::string& text) {
  Param& p = mutableParam(name);
  switch (p.type) {
    case ParamType::Bool:
      if (text == "true" || text == "1" || text == "on") p.value = 1;
      else if (text == "false" || text == "0" || text == "off") p.value = 0;
      else throw UsageError("parameter " + name + " is a bool: use true or false, not '" + text + "'");
      return;
    case ParamType::Choice: {
      auto it = std::find(p.choices.begin(), p.choices.end(), text);
      if (it == p.choices.end())
        throw UsageError("parameter " + name + " must be one of " + p.rangeText() + ", not '" + text + "'");
      p.value = double(it - p.choices.begin());
      return;
    }
    case ParamType::Int:
    case ParamType::Float: {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !std::isfinite(v))
        throw UsageError("parameter " + name + " expects a number, not '" + text + "'");
      if (p.type == ParamType::Int && v != std::floor(v))
        throw UsageError("parameter " + name + " expects a whole number, not '" + text + "'");
      setNumber(name, v);
      return;
    }
  }
}

void Registry::setNumber(const std::string& name, double v) {
  Param& p = mutableParam(name);
  if (!fitsFloat(v))
    throw UsageError("parameter " + name + " = " + formatNumber(v) + " is beyond float range " + floatRangeText() +
                     " (the GPU reads it as a float); its range is " + p.rangeText() + (p.unit.empty() ? "" : " " + p.unit));
  if (!(v >= p.min && v <= p.max))
    throw UsageError("parameter " + name + " = " + formatNumber(v) + " is out of range " + p.rangeText() +
                     (p.unit.empty() ? "" : " " + p.unit));
  p.value = p.type == ParamType::Float ? v : std::round(v);
}

void Registry::resetToDefaults() {
  for (auto& p : params_) p.value = p.defaultValue;
}

std::string Registry::describe() const {
  std::ostringstream s;
  for (const auto& p : params_) {
    Param def = p;
    def.value = p.defaultValue;
    s << p.name << " (" << typeName(p.type) << ") = " << p.text() << "  default " << def.text();
    s << "  range " << p.rangeText();
    if (!p.unit.empty()) s << " " << p.unit;
    if (p.rebuild) s << "  [rebuilds]";
    // Chapters with effects (app/effects.h): which lines are switches and whose parameters the rest are.
    if (p.group == "effects") s << "  [effect: switches " << p.name << " on or off]";
    else if (p.group == "realtime") s << "  [real time]";
    else if (!p.group.empty()) s << "  [effect " << p.group << "'s parameter]";
    s << "\n    " << p.help << "\n";
  }
  return s.str();
}

}  // namespace sf::app
