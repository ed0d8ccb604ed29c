#include "app/effects.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <stdexcept>

#include "gl/field.h"

namespace sf::app {

namespace {

std::vector<std::string> namesOf(const std::vector<EffectSpec>& effects) {
  std::vector<std::string> names;
  for (const auto& e : effects) names.push_back(e.name);
  return names;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// The index of `name` in the list, or -1.
int indexOf(const std::vector<EffectSpec>& effects, const std::string& name) {
  for (size_t k = 0; k < effects.size(); ++k)
    if (effects[k].name == name) return int(k);
  return -1;
}

// Marks effect k and, through its needs, everything it cannot run without.
void markWithNeeds(const std::vector<EffectSpec>& effects, int k, std::vector<bool>& running) {
  if (running[size_t(k)]) return;
  running[size_t(k)] = true;
  for (const auto& need : effects[size_t(k)].needs) {
    const int n = indexOf(effects, need);
    if (n >= 0) markWithNeeds(effects, n, running);
  }
}

}  // namespace

void declareEffects(Registry& params, const std::vector<EffectSpec>& effects) {
  for (size_t k = 0; k < effects.size(); ++k) {
    const EffectSpec& e = effects[k];
    if (params.has(e.name)) throw std::logic_error("effect " + e.name + ": a parameter of that name is already declared");
    for (const auto& need : e.needs) {
      const int n = indexOf(effects, need);
      // A need listed first is built first, so its fields exist when the effect that needs them is made.
      if (n < 0) throw std::logic_error("effect " + e.name + " needs '" + need + "', which is not one of the effects: " + joined(namesOf(effects)));
      if (size_t(n) >= k) throw std::logic_error("effect " + e.name + " needs " + need + ", listed after it: list a need before what needs it");
    }
    params.addBool(e.name, e.onByDefault, e.help).rebuilds();
    params.all().back().group = "effects";
    if (!e.declareParameters) continue;
    const size_t before = params.all().size();
    e.declareParameters(params);
    for (size_t p = before; p < params.all().size(); ++p) params.all()[p].group = e.name;
  }
}

// Whether a and b may not run together (either one says so).
bool conflict(const EffectSpec& a, const EffectSpec& b) {
  auto names = [](const EffectSpec& e, const std::string& other) {
    return std::find(e.conflicts.begin(), e.conflicts.end(), other) != e.conflicts.end();
  };
  return names(a, b.name) || names(b, a.name);
}

void applySceneEffects(const Scene& scene, const std::vector<EffectSpec>& effects, Registry& params, bool namesEveryNeed) {
  const toml::node* node = scene.table().get("effects");
  if (!node) return;
  if (effects.empty())
    scene.fail(*node, "'effects': this chapter has no effects to choose from (chapters offer them from 02 on); remove the key");
  const std::vector<std::string> known = namesOf(effects);
  const std::string list = "this chapter's effects: " + joined(known);
  const toml::array* entries = node->as_array();
  if (!entries) scene.fail(*node, "'effects' must be an array of effect names, e.g. effects = [\"" + known.front() + "\"]; " + list);
  std::vector<bool> on(effects.size(), false);
  for (const toml::node& entry : *entries) {
    const auto* name = entry.as_string();
    if (!name) scene.fail(entry, "an entry of 'effects' must be an effect's name in quotes; " + list);
    const int k = indexOf(effects, name->get());
    if (k < 0) scene.fail(entry, "unknown effect '" + name->get() + "' (did you mean '" + nearest(name->get(), known) + "'?); " + list);
    for (size_t j = 0; j < effects.size(); ++j)
      if (on[j] && conflict(effects[j], effects[size_t(k)]))
        scene.fail(entry, "effect '" + name->get() + "' conflicts with '" + effects[j].name + "', listed before it: name one of them; " + list);
    on[size_t(k)] = true;
  }
  if (namesEveryNeed)
    for (const toml::node& entry : *entries) {
      const EffectSpec& e = effects[size_t(indexOf(effects, entry.as_string()->get()))];
      std::vector<std::string> missing;
      for (const auto& need : e.needs)
        if (!on[size_t(indexOf(effects, need))]) missing.push_back(need);
      if (!missing.empty())
        scene.fail(entry, "effect '" + e.name + "' needs " + joined(missing) + ", which the list does not name: a scene here builds "
                   "exactly the effects it lists, so add " + (missing.size() == 1 ? "it" : "them") + "; " + list);
    }
  // Exactly the listed ones: every effect not named is switched off, whatever its default.
  for (size_t k = 0; k < effects.size(); ++k) params.setNumber(effects[k].name, on[k] ? 1 : 0);
}

std::string conflictAmong(const std::vector<EffectSpec>& effects, const Registry& params) {
  const std::vector<std::string> running = activeEffects(effects, params);
  for (size_t a = 0; a < running.size(); ++a)
    for (size_t b = a + 1; b < running.size(); ++b)
      if (conflict(effects[size_t(indexOf(effects, running[a]))], effects[size_t(indexOf(effects, running[b]))]))
        return "effects " + running[a] + " and " + running[b] + " cannot run together: switch one off";
  return "";
}

std::vector<std::string> activeEffects(const std::vector<EffectSpec>& effects, const Registry& params) {
  std::vector<bool> running(effects.size(), false);
  for (size_t k = 0; k < effects.size(); ++k)
    if (params.b(effects[k].name)) markWithNeeds(effects, int(k), running);
  std::vector<std::string> out;
  for (size_t k = 0; k < effects.size(); ++k)
    if (running[k]) out.push_back(effects[k].name);
  return out;
}

std::string neededBy(const std::vector<EffectSpec>& effects, const Registry& params, const std::string& name) {
  if (params.b(name)) return "";
  const std::vector<std::string> running = activeEffects(effects, params);
  std::vector<std::string> by;
  for (const auto& e : effects) {
    const bool runs = std::find(running.begin(), running.end(), e.name) != running.end();
    if (runs && std::find(e.needs.begin(), e.needs.end(), name) != e.needs.end()) by.push_back(e.name);
  }
  return joined(by);
}

namespace {
// Serial of a field -> the effect whose construction made it (Effect's opening comment).
std::mutex madeByMutex;
std::map<std::uint64_t, std::string>& madeBy() {
  static std::map<std::uint64_t, std::string> owners;
  return owners;
}
}  // namespace

Effect::Effect() : fieldsBefore_(gl::fieldsMadeSoFar()) {}

std::string effectThatMade(std::uint64_t serial) {
  std::lock_guard<std::mutex> lock(madeByMutex);
  const auto it = madeBy().find(serial);
  return it == madeBy().end() ? "" : it->second;
}

void Step::nameFields() {
  const std::uint64_t now = gl::fieldsMadeSoFar();
  std::lock_guard<std::mutex> lock(madeByMutex);
  for (size_t k = 0; k < effects_.size(); ++k) {
    Effect& e = *effects_[k].effect;
    if (e.named_) continue;  // a later Step over the same effects (a live rebuild of the pass list)
    e.named_ = true;
    const std::uint64_t upTo = k + 1 < effects_.size() ? effects_[k + 1].effect->fieldsBefore_ : now;
    for (std::uint64_t s = e.fieldsBefore_ + 1; s <= upTo; ++s) madeBy()[s] = effects_[k].name;
  }
}

Step& Step::pass(std::string name, std::function<void()> run, gl::Reads reads) {
  passes_.setBy("");
  passes_.add(std::move(name), std::move(run), reads);
  return *this;
}

Step& Step::effects(int stage) {
  for (const Named& e : effects_) {
    passes_.setBy(e.name);
    e.effect->addPasses(stage, passes_);
  }
  passes_.setBy("");
  return *this;
}

}  // namespace sf::app
