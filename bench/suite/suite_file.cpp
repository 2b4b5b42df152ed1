#include "bench/suite/suite_file.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include "bench/sim/episode_runner.hpp"
#include "bench/sim/planner_context.hpp"
#include "bench/sim/simulated_world.hpp"
#include "bench/suite/episode_job.hpp"
#include "env/core/input_error.hpp"
#include "env/core/resource_limits.hpp"
#include "env/core/yaml_fields.hpp"
#include "metrics/io/number_format.hpp"
#include "planners/planner_registry.hpp"

namespace peacock::bench {
namespace {

// A planner entry with its parameter mapping still raw (grid axes unexpanded).
struct PlannerEntry {
  std::string name;
  std::string label;
  YAML::Node params;   // mapping or null
  std::string python;  // "package.module:Class" of a Python planner, else ""
};

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A suite's `python: package.module:Class` (docs/python.md "Suites"): well formed, the module
// importable from the suite file's folder (or PYTHONPATH) with the built module beside it, the
// class in it. Returns the class name, the entry's default label.
std::string checkPythonPlanner(const std::string& spec, const std::filesystem::path& base,
                               env::YamlFields& fields) {
  static const std::regex form(
      R"(^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*:[A-Za-z_][A-Za-z0-9_]*$)");
  if (!std::regex_match(spec, form))
    fields.fail("python", "expected package.module:Class (a module path, a colon, a class), got '" +
                              spec + "'");
  if (std::string(PEACOCK_PYTHON_EXE).empty())
    fields.fail("python",
                "this peacock-bench was built without the Python module (pybind11-dev "
                "and python3-numpy, docs/python.md \"Building\")");
  const std::string module = spec.substr(0, spec.find(':'));
  const std::string name = spec.substr(spec.find(':') + 1);
  const std::string script =
      "import importlib, sys; sys.path[:0] = [sys.argv[1], sys.argv[2]]; "
      "m = importlib.import_module(sys.argv[3]); "
      "sys.exit(0 if isinstance(getattr(m, sys.argv[4], None), type) else "
      "'no class ' + sys.argv[4] + ' in module ' + sys.argv[3])";
  const std::filesystem::path log =
      std::filesystem::temp_directory_path() /
      ("peacock_python_check_" + std::to_string(static_cast<long>(::getpid())) + ".log");
  const std::string command = shellQuoted(PEACOCK_PYTHON_EXE) + " -c " + shellQuoted(script) + " " +
                              shellQuoted(base.string()) + " " + shellQuoted(PEACOCK_PYTHON_PATH) +
                              " " + shellQuoted(module) + " " + shellQuoted(name) + " >" +
                              shellQuoted(log.string()) + " 2>&1";
  const int status = std::system(command.c_str());
  std::string output = readText(log);
  std::filesystem::remove(log);
  if (status != 0) {
    // The exception's last line says what went wrong (ModuleNotFoundError: ...).
    while (!output.empty() && output.back() == '\n') output.pop_back();
    const std::string last =
        output.substr(output.rfind('\n') == std::string::npos ? 0 : output.rfind('\n') + 1);
    fields.fail("python", "expected an importable module with class " + name + " (from " +
                              base.string() + " or PYTHONPATH): " + last);
  }
  return name;
}

// Bytes of an episode folder name: 255 (NAME_MAX) less ".partial." or ".stale." and a pid.
constexpr std::size_t kMaxEpisodeIdBytes = 200;

std::string safeName(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_' || c == '=' || c == '.' || c == '+';
    out += ok ? c : '_';
  }
  return out;
}

std::string flowYaml(const YAML::Node& mapping) {
  if (!mapping || mapping.size() == 0) return "{}";
  YAML::Emitter out;
  out << YAML::Flow << mapping;
  return out.c_str();
}

// Every grid point of an entry's params: (variant label, flow YAML). The last list-valued key
// varies fastest.
std::vector<std::pair<std::string, std::string>> gridPoints(const PlannerEntry& entry) {
  std::vector<std::string> keys;
  std::vector<YAML::Node> values;
  if (entry.params) {
    for (const auto& kv : entry.params) {
      keys.push_back(kv.first.Scalar());
      values.push_back(kv.second);
    }
  }
  std::size_t total = 1;
  for (const YAML::Node& v : values)
    if (v.IsSequence()) total *= v.size();
  std::vector<std::pair<std::string, std::string>> points;
  for (std::size_t n = 0; n < total; ++n) {
    // Digits of n in the mixed radix of the axes' sizes, last axis least significant.
    std::vector<std::size_t> index(keys.size(), 0);
    std::size_t rest = n;
    for (std::size_t k = keys.size(); k-- > 0;) {
      if (!values[k].IsSequence()) continue;
      index[k] = rest % values[k].size();
      rest /= values[k].size();
    }
    YAML::Node point(YAML::NodeType::Map);
    std::string variant;
    for (std::size_t k = 0; k < keys.size(); ++k) {
      if (values[k].IsSequence()) {
        point[keys[k]] = values[k][index[k]];
        variant += (variant.empty() ? "" : ",") + keys[k] + "=" + values[k][index[k]].Scalar();
      } else {
        point[keys[k]] = values[k];
      }
    }
    points.emplace_back(variant, flowYaml(point));
  }
  return points;
}

// The planner entries of a suite file: a registered planner's name or a Python class, a unique
// label, and parameters whose lists make a grid.
std::vector<PlannerEntry> readPlannerEntries(env::YamlFields& root, const YAML::Node& root_node,
                                             const std::filesystem::path& base) {
  if (!root.has("planners")) root.fail("planners", "required key is missing");
  std::vector<PlannerEntry> entries;
  std::vector<env::YamlFields> planner_fields = root.children("planners");
  if (planner_fields.empty()) root.fail("planners", "expected at least one planner entry");
  const std::vector<std::string> known = planners::plannerNames();
  std::set<std::string> labels;
  for (std::size_t i = 0; i < planner_fields.size(); ++i) {
    env::YamlFields& p = planner_fields[i];
    PlannerEntry entry;
    if (p.has("python")) {
      if (p.has("name")) p.fail("name", "give a planner's name or python, not both");
      p.require("python", entry.python);
      entry.name = "python";
      entry.label = checkPythonPlanner(entry.python, base, p);
    } else {
      p.require("name", entry.name);
      if (std::find(known.begin(), known.end(), entry.name) == known.end())
        p.fail("name", "unknown planner '" + entry.name +
                           "'; known planners: " + planners::knownPlanners());
      entry.label = entry.name;
    }
    p.read("label", entry.label);
    if (entry.label.empty() || safeName(entry.label) != entry.label)
      p.fail("label", "expected a label of letters, digits and - _ = . +");
    if (!labels.insert(entry.label).second)
      p.fail("label", "label '" + entry.label + "' is used by two entries (give each a label)");
    if (p.has("params")) {
      entry.params = root_node["planners"][i]["params"];
      p.child("params");  // read here as raw YAML; createPlanner checks its keys
      if (!entry.params.IsNull() && !entry.params.IsMap())
        p.fail("params", "expected a mapping of planner parameters");
      if (entry.params.IsMap()) {
        for (const auto& kv : entry.params) {
          if (kv.second.IsMap())
            p.fail("params", "parameter '" + kv.first.Scalar() +
                                 "' is a mapping; expected a value or a list");
          if (kv.second.IsSequence() && kv.second.size() == 0)
            p.fail("params", "parameter '" + kv.first.Scalar() + "' has an empty list");
          // A repeated value would give two episodes one folder (issue 27: "speed: [3, 3]" was
          // blamed on two scenarios with the same name).
          if (kv.second.IsSequence()) {
            std::set<std::string> values;
            for (const YAML::Node& value : kv.second)
              if (value.IsScalar() && !values.insert(value.Scalar()).second)
                p.fail("params",
                       "parameter '" + kv.first.Scalar() + "' lists " + value.Scalar() + " twice");
          }
        }
      }
    }
    p.finish();
    entries.push_back(entry);
  }

  return entries;
}

// The vehicle modes, each once.
std::vector<std::string> readModes(env::YamlFields& root) {
  std::vector<std::string> modes = {"kinematic", "dynamic"};
  root.read("modes", modes);
  if (modes.empty()) root.fail("modes", "expected at least one of kinematic, dynamic");
  for (std::size_t i = 0; i < modes.size(); ++i) {
    if (modes[i] != "kinematic" && modes[i] != "dynamic")
      root.fail("modes", "expected kinematic or dynamic, got '" + modes[i] + "'");
    if (std::find(modes.begin(), modes.begin() + static_cast<long>(i), modes[i]) !=
        modes.begin() + static_cast<long>(i))
      root.fail("modes", "mode '" + modes[i] + "' is listed twice");
  }

  return modes;
}

// The seeds: a count (0 .. count - 1) or a list of distinct unsigned integers.
std::vector<std::uint64_t> readSeeds(env::YamlFields& root, const YAML::Node& root_node) {
  std::vector<std::uint64_t> seeds;
  if (!root.has("seeds")) root.fail("seeds", "required key is missing (a count or a list)");
  if (root_node["seeds"].IsSequence()) {
    std::vector<std::string> list;
    root.read("seeds", list);
    if (list.empty()) root.fail("seeds", "expected a count >= 1 or a non-empty list of seeds");
    if (list.size() > static_cast<std::size_t>(env::limits::kMaxSuiteSeeds))
      root.fail("seeds", "expected at most 100000 seeds, got " + std::to_string(list.size()));
    std::set<std::uint64_t> listed;
    for (const std::string& s : list) {
      if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
        root.fail("seeds", "expected seeds as integers >= 0, got '" + s + "'");
      std::uint64_t seed = 0;
      try {
        seed = std::stoull(s);
      } catch (const std::exception&) {
        root.fail("seeds", "expected seeds as unsigned 64-bit integers, got '" + s + "'");
      }
      if (!listed.insert(seed).second) root.fail("seeds", "seed " + s + " is listed twice");
      seeds.push_back(seed);
    }
  } else {
    int count = 0;
    root.read("seeds", count);
    if (count <= 0) root.fail("seeds", "expected a count >= 1, got " + std::to_string(count));
    if (count > env::limits::kMaxSuiteSeeds)
      root.fail("seeds", "expected at most 100000 seeds, got " + std::to_string(count));
    for (int i = 0; i < count; ++i) seeds.push_back(static_cast<std::uint64_t>(i));
  }

  return seeds;
}

// What the suite overrides in every scenario: start jitter, camera noise, time limit.
ScenarioOverrides readOverrides(env::YamlFields& root) {
  ScenarioOverrides overrides;
  if (root.has("start_jitter")) {
    env::YamlFields jitter = root.child("start_jitter");
    double position = 0.0;
    double yaw = 0.0;
    jitter.require("position", position);
    jitter.require("yaw_deg", yaw);
    jitter.finish();
    overrides.start_jitter_m = position;
    overrides.yaw_jitter_deg = yaw;
    if (!(std::isfinite(position) && position >= 0.0))
      jitter.fail("position", "expected a finite distance >= 0 m");
    if (!(yaw >= 0.0 && yaw <= 180.0))
      jitter.fail("yaw_deg", "expected an angle in [0, 180] degrees");
  }
  if (root.has("camera_noise")) {
    double noise = 0.0;
    root.read("camera_noise", noise);
    if (!(std::isfinite(noise) && noise >= 0.0))
      root.fail("camera_noise", "expected a finite standard deviation >= 0 m");
    overrides.camera_noise_m = noise;
  }
  if (root.has("time_limit")) {
    double limit = 0.0;
    root.read("time_limit", limit);
    if (!(std::isfinite(limit) && limit > 0.0))
      root.fail("time_limit", "expected a number > 0 (s)");
    if (limit > env::limits::kMaxTimeLimit) {
      std::string text;
      metrics::appendShortest(text, limit);
      root.fail("time_limit", "expected at most 86400 s, got " + text + " s");
    }
    overrides.time_limit_s = limit;
  }
  return overrides;
}

// The grid is expanded into one spec per episode: bounded before it is built.
void requireEpisodeCount(env::YamlFields& root, const std::vector<PlannerEntry>& entries,
                         std::size_t scenarios, std::size_t modes, std::size_t seeds) {
  double episodes = 0.0;
  for (const PlannerEntry& entry : entries) {
    double points = 1.0;
    if (entry.params.IsMap())
      for (const auto& kv : entry.params)
        if (kv.second.IsSequence()) points *= static_cast<double>(kv.second.size());
    episodes += points;
  }
  episodes *= static_cast<double>(scenarios * modes * seeds);
  if (episodes > static_cast<double>(env::limits::kMaxSuiteEpisodes))
    root.fail("planners", "the suite expands to " + std::to_string(episodes) +
                              " episodes, more than the limit of 100000");
}

// One spec per scenario x planner entry x grid point x mode x seed, each with its folder name and
// the hash a resumed run compares.
void expandEpisodes(SuiteFile& suite, env::YamlFields& root, const std::filesystem::path& base,
                    const std::vector<std::string>& scenario_names,
                    const std::vector<PlannerEntry>& entries, const std::vector<std::string>& modes,
                    const std::vector<std::uint64_t>& seeds, const ScenarioOverrides& overrides) {
  const std::string& file = suite.file;
  for (const std::string& scenario_name : scenario_names) {
    const std::filesystem::path scenario_path =
        std::filesystem::absolute(base / scenario_name).lexically_normal();
    env::Scenario scenario;
    try {
      scenario = env::loadScenario(scenario_path);
    } catch (const env::InputError& e) {
      throw env::InputError(file, 0, "scenarios",
                            "scenario '" + scenario_name + "' does not load: " + e.what());
    }
    const std::string scenario_text = readText(scenario_path);
    for (const PlannerEntry& entry : entries) {
      for (const auto& [variant, params_yaml] : gridPoints(entry)) {
        for (const std::string& mode : modes) {
          for (const std::uint64_t seed : seeds) {
            EpisodeSpec e;
            e.scenario_file = scenario_path.string();
            e.scenario_name = scenario.name;
            e.planner = entry.name;
            e.label = entry.label;
            if (!entry.python.empty()) {
              e.python_class = entry.python;
              e.python_path = base.string();
            }
            e.variant = variant;
            e.params_yaml = params_yaml;
            e.mode = mode;
            e.seed = seed;
            e.overrides = overrides;
            e.id = safeName(scenario.name + "__" + entry.label +
                            (variant.empty() ? "" : "__" + variant) + "__" + mode + "__seed" +
                            std::to_string(seed));
            // The folder name, and while it is written with ".partial.<pid>" after it, must fit
            // the file system's 255 bytes (issue 27: a 300-byte label failed after the flight).
            if (e.id.size() > kMaxEpisodeIdBytes)
              root.fail("planners", "episode folder name '" + e.id.substr(0, 60) + "...' is " +
                                        std::to_string(e.id.size()) + " bytes, at most " +
                                        std::to_string(kMaxEpisodeIdBytes) +
                                        " (scenario name, label, parameter values, mode and "
                                        "seed): shorten the label '" +
                                        entry.label.substr(0, 40) + "' or the values");
            std::string identity = scenario_text + "\n" + e.label + "\n" + e.variant + "\n";
            for (const std::string& a : e.runArgs())
              if (a != e.scenario_file && a != e.python_path) identity += a + "\n";
            e.spec_hash = fnv1aHex(identity);
            suite.episodes.push_back(e);
          }
        }
      }
    }
  }
}

}  // namespace

std::string fnv1aHex(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

std::vector<std::string> EpisodeSpec::runArgs() const {
  const std::string named = python_class.empty() ? planner : "python:" + python_class;
  std::vector<std::string> args = {
      "--scenario", scenario_file, "--planner", named,    "--planner-params-yaml",
      params_yaml,  "--mode",      mode,        "--seed", std::to_string(seed)};
  for (const std::string& a : overrides.runArgs()) args.push_back(a);
  if (!python_class.empty()) args.insert(args.end(), {"--python-path", python_path});
  return args;
}

SuiteFile loadSuiteFile(const std::filesystem::path& path) {
  const std::string file = path.string();
  const std::filesystem::path base = std::filesystem::absolute(path).parent_path();
  const YAML::Node root_node = env::loadYamlFile(file);
  env::YamlFields root(root_node, file);
  SuiteFile suite;
  suite.file = file;
  root.require("name", suite.name);
  if (suite.name.empty() || safeName(suite.name) != suite.name)
    root.fail("name", "expected a non-empty name of letters, digits and - _ = . +");

  std::vector<std::string> scenario_names;
  root.require("scenarios", scenario_names);
  if (scenario_names.empty()) root.fail("scenarios", "expected at least one scenario file");
  const std::vector<PlannerEntry> entries = readPlannerEntries(root, root_node, base);
  const std::vector<std::string> modes = readModes(root);
  const std::vector<std::uint64_t> seeds = readSeeds(root, root_node);
  const ScenarioOverrides overrides = readOverrides(root);
  if (root.has("episode_wall_limit_s")) {
    root.read("episode_wall_limit_s", suite.episode_wall_limit_s);
    if (!(std::isfinite(suite.episode_wall_limit_s) && suite.episode_wall_limit_s > 0.0))
      root.fail("episode_wall_limit_s", "expected a number > 0 (s of wall-clock time)");
  }
  root.finish();
  requireEpisodeCount(root, entries, scenario_names.size(), modes.size(), seeds.size());
  expandEpisodes(suite, root, base, scenario_names, entries, modes, seeds, overrides);

  std::set<std::string> ids;
  for (const EpisodeSpec& e : suite.episodes)
    if (!ids.insert(e.id).second)
      root.fail("scenarios", "two episodes share the folder name '" + e.id +
                                 "': two scenarios with the same name");
  return suite;
}

void requireSizeAllowed(const SuiteFile& suite, bool large) {
  if (large || suite.episodes.size() <= kLargeSuiteEpisodes) return;
  throw env::InputError(suite.file, 0, "seeds",
                        "the suite expands to " + std::to_string(suite.episodes.size()) +
                            " episodes, more than " + std::to_string(kLargeSuiteEpisodes) +
                            " (at the paper suite's 5-10 s of CPU each, about " +
                            std::to_string(suite.episodes.size() * 5 / 3600) + "-" +
                            std::to_string(suite.episodes.size() * 10 / 3600) +
                            " CPU-hours): pass --large to run or plan it");
}

void checkSuite(const SuiteFile& suite, std::ostream* progress) {
  std::map<std::string, bool> checked_scenarios;
  std::set<std::string> checked_planners;
  std::size_t settings = 0;
  {
    std::set<std::string> distinct;
    for (const EpisodeSpec& e : suite.episodes)
      distinct.insert(e.scenario_file + "|" + e.label + "|" + e.variant);
    settings = distinct.size();
  }
  auto last_line = std::chrono::steady_clock::now();
  const auto report = [&](bool last) {
    if (progress == nullptr || settings < 100) return;
    const auto now = std::chrono::steady_clock::now();
    if (!last && now - last_line < std::chrono::seconds(5)) return;
    last_line = now;
    *progress << "suite: checked " << checked_planners.size() << "/" << settings
              << " planner settings\n"
              << std::flush;
  };
  for (const EpisodeSpec& e : suite.episodes) {
    if (checked_scenarios.contains(e.scenario_file)) continue;
    checked_scenarios[e.scenario_file] = true;
    env::Scenario scenario = env::loadScenario(e.scenario_file);
    e.overrides.applyTo(scenario);
    // Without jitter or noise a seed changes only a planner's own random draws: Peacock, which
    // draws none, flies the same episode from every seed (issue 27).
    if (progress != nullptr && scenario.start_jitter_position == 0.0 &&
        scenario.start_jitter_yaw == 0.0 && scenario.camera.noise_stddev == 0.0) {
      std::set<std::uint64_t> seeds;
      bool peacock = false;
      for (const EpisodeSpec& other : suite.episodes)
        if (other.scenario_file == e.scenario_file) {
          seeds.insert(other.seed);
          peacock = peacock || other.planner == "peacock";
        }
      if (seeds.size() > 1 && peacock)
        *progress << "suite: note: scenario " << scenario.name
                  << " has no start jitter and no camera noise, so Peacock flies the same "
                     "episode from each of its "
                  << seeds.size() << " seeds (set start_jitter in the suite to vary them)\n";
    }
    std::optional<SimulatedWorld> loaded;
    try {
      loaded.emplace(loadSimulatedWorld(scenario));
      std::set<std::uint64_t> seeds;
      for (const EpisodeSpec& other : suite.episodes)
        if (other.scenario_file == e.scenario_file) seeds.insert(other.seed);
      for (const std::uint64_t seed : seeds) episodeStart(*loaded, seed);
    } catch (const env::InputError& error) {
      // A value the suite set is the suite's to fix (issue 27: a suite's time_limit: 1e9 or a
      // large start_jitter was blamed on the scenario file).
      const std::string field = error.field();
      const bool time = e.overrides.time_limit_s && field == "time_limit";
      const bool start =
          e.overrides.start_jitter_m && (field.starts_with("start") || field == "takeoff_altitude");
      if (!time && !start) throw;
      throw env::InputError(suite.file, 0, time ? "time_limit" : "start_jitter",
                            error.message() + " (with this suite's " +
                                (time ? "time_limit" : "start_jitter") + " on scenario " +
                                e.scenario_file + ")");
    }
    for (const EpisodeSpec& other : suite.episodes) {
      if (other.scenario_file != e.scenario_file) continue;
      const std::string key = other.label + "|" + other.variant;
      if (!checked_planners.insert(e.scenario_file + "|" + key).second) continue;
      if (!other.python_class.empty()) continue;  // checked importable at load
      const YAML::Node params = YAML::Load(other.params_yaml);
      env::YamlFields fields(params, suite.file,
                             "planners[" + other.label + "].params" +
                                 (other.variant.empty() ? "" : " (" + other.variant + ")"));
      const auto planner = planners::createPlanner(other.planner, fields);
      planner->setup(plannerContext(scenario, 0));
      report(false);
      if (scenario.planning_latency.mode == env::LatencyMode::fixed &&
          !scenario.planning_latency.fixedFor(planner->name())) {
        throw env::InputError(e.scenario_file, 0, "planning_latency.fixed_s",
                              "mode fixed has no time for planner '" + planner->name() +
                                  "' (planners[" + other.label + "])");
      }
    }
  }
  report(true);
}

}  // namespace peacock::bench
