// The parameter registry: each chapter declares its parameters once (name, type, default,
// range, unit, help) and the same entries feed the ImGui panel, --set, scene files,
// --list-params and the stats header.
#pragma once

#include <string>
#include <vector>

namespace sf::app {

enum class ParamType { Float, Int, Bool, Choice };

// The candidate closest to `name` by edit distance, for "did you mean ...?" ("" if none).
std::string nearest(const std::string& name, const std::vector<std::string>& candidates);

// Every number a parameter or a scene gives reaches the GPU as a float: whether `v` is within
// float's range (finite, |v| <= FLT_MAX), and that range as an error message writes it.
bool fitsFloat(double v);
std::string floatRangeText();

struct Param {
  std::string name;
  ParamType type = ParamType::Float;
  double value = 0, defaultValue = 0, min = 0, max = 0;  // Choice: index into choices
  std::string unit, help;
  std::vector<std::string> choices;
  // Changing it means building the solver again (a resolution, a precision, a scheme that
  // changes the pass list): the state is reset. Others are read live, every step.
  bool rebuild = false;
  // "" for a chapter's own parameters; "effects" for an effect's switch; an effect's name for
  // that effect's parameters (app/effects.h), which the panel shows under its checkbox.
  std::string group;

  std::string text() const;  // the value as --set would write it
  std::string rangeText() const;
};

class Registry {
 public:
  // Each returns the new entry so a declaration can go on: .rebuilds().
  Registry& addFloat(std::string name, double def, double min, double max, std::string unit, std::string help);
  Registry& addInt(std::string name, int def, int min, int max, std::string unit, std::string help);
  Registry& addBool(std::string name, bool def, std::string help);
  Registry& addChoice(std::string name, std::string def, std::vector<std::string> choices, std::string help);
  // Marks the parameter declared last as one that rebuilds the solver.
  Registry& rebuilds();

  bool has(const std::string& name) const;
  const Param& param(const std::string& name) const;  // throws UsageError with a suggestion
  const std::vector<Param>& all() const { return params_; }
  std::vector<Param>& all() { return params_; }

  double number(const std::string& name) const { return param(name).value; }
  float f(const std::string& name) const { return float(number(name)); }
  int i(const std::string& name) const { return int(number(name)); }
  bool b(const std::string& name) const { return number(name) != 0; }
  const std::string& choice(const std::string& name) const;

  // "name=value" as given to --set; throws UsageError naming the problem.
  void assign(const std::string& assignment);
  // Parses `text` for the parameter's type and range; throws UsageError.
  void set(const std::string& name, const std::string& text);
  void setNumber(const std::string& name, double value);  // checks the range
  void resetToDefaults();

  // --list-params: one line a parameter.
  std::string describe() const;
  // The registered name closest to `name` (edit distance), for "did you mean".
  std::string nearest(const std::string& name) const;

 private:
  Param& mutableParam(const std::string& name);
  std::vector<Param> params_;
};

}  // namespace sf::app
