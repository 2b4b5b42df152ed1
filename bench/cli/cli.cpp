#include "bench/cli/cli.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>
#include <ostream>
#include <sstream>

#include "bench/sim/episode_files.hpp"
#include "bench/sim/episode_runner.hpp"
#include "bench/sim/planner_context.hpp"
#include "bench/sim/scenario_overrides.hpp"
#include "bench/sim/simulated_world.hpp"
#include "bench/suite/child_process.hpp"
#include "bench/suite/episode_job.hpp"
#include "bench/suite/suite_file.hpp"
#include "bench/suite/suite_folder_lock.hpp"
#include "bench/suite/suite_report_files.hpp"
#include "bench/suite/suite_runner.hpp"
#include "env/core/input_error.hpp"
#include "env/core/libm_probe.hpp"
#include "env/core/resource_limits.hpp"
#include "env/core/yaml_fields.hpp"
#include "env/scenario/scenario.hpp"
#include "env/sensors/embree_isa_probe.hpp"
#include "env/trajectory/waypoint_path.hpp"
#include "metrics/io/atomic_file.hpp"
#include "metrics/io/build_info.hpp"
#include "metrics/io/host_info.hpp"
#include "metrics/io/scenario_yaml.hpp"
#include "metrics/report/claims.hpp"
#include "metrics/report/episode_table.hpp"
#include "metrics/report/suite_compare.hpp"
#include "metrics/report/suite_episode.hpp"
#include "metrics/report/table3_report.hpp"
#include "metrics/report/world_ranking.hpp"
#include "planners/planner_registry.hpp"
#include "planners/scripted_planner.hpp"

namespace peacock::bench {
namespace {

// Options shared by the episode commands.
struct EpisodeArgs {
  std::string scenario;
  std::vector<std::string> model_paths;
  std::string mode = "kinematic";
  std::uint64_t seed = 0;
  std::string out_dir;
  // Suite overrides of the scenario's values (NaN: the scenario's own).
  double time_limit = std::nan("");
  double start_jitter = std::nan("");
  double yaw_jitter = std::nan("");
  double camera_noise = std::nan("");
};

ScenarioOverrides overridesOf(const EpisodeArgs& args) {
  ScenarioOverrides o;
  if (!std::isnan(args.time_limit)) o.time_limit_s = args.time_limit;
  if (!std::isnan(args.start_jitter)) o.start_jitter_m = args.start_jitter;
  if (!std::isnan(args.yaw_jitter)) o.yaw_jitter_deg = args.yaw_jitter;
  if (!std::isnan(args.camera_noise)) o.camera_noise_m = args.camera_noise;
  o.validate("");
  return o;
}

// A number option must be a finite number: "nan" and "inf" would otherwise pass as values
// (a NaN override even reads as "not given").
const CLI::Validator kFiniteNumber(
    [](std::string& text) -> std::string {
      char* end = nullptr;
      const double value = std::strtod(text.c_str(), &end);
      if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value))
        return "expected a finite number, got '" + text + "'";
      return "";
    },
    "NUMBER");

// A seed is an unsigned 64-bit integer in decimal: no sign, no wrap-around, not empty.
const CLI::Validator kSeedNumber(
    [](std::string& text) -> std::string {
      std::uint64_t value = 0;
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
      if (text.empty() || error != std::errc() || end != text.data() + text.size())
        return "expected an unsigned 64-bit integer (0 to 18446744073709551615), got '" + text +
               "'";
      return "";
    },
    "UINT64");

// The input file options must name something before anything is loaded.
void requirePath(const std::string& path, const std::string& option) {
  if (path.empty()) throw env::InputError("", 0, option, "expected a file, got an empty path");
}

// The planner is named on the command line, not in the parameter file: an unknown name is
// the option's error.
void requirePlannerName(const std::string& name) {
  const std::vector<std::string> names = planners::plannerNames();
  if (std::find(names.begin(), names.end(), name) != names.end()) return;
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
  throw env::InputError("", 0, "--planner",
                        "unknown planner '" + name + "'; known planners: " + known);
}

void addEpisodeOptions(CLI::App& command, EpisodeArgs& args) {
  command
      .add_option("--scenario", args.scenario, "scenario YAML (e.g. env/scenarios/paper_maze.yaml)")
      ->required();
  command.add_option("--model-path", args.model_paths,
                     "extra folder to resolve model:// includes (repeatable; GAZEBO_MODEL_PATH "
                     "is also searched)");
  command.add_option("--mode", args.mode, "vehicle model")
      ->check(CLI::IsMember({"kinematic", "dynamic"}));
  command.add_option("--seed", args.seed, "episode seed (recorded in every result)")
      ->check(kSeedNumber);
  command.add_option("--out", args.out_dir, "output folder for episode.json, CSVs and map.bt")
      ->required();
}

// The scenario file with the command line's extra model:// folders.
env::Scenario loadScenarioWith(const std::string& file,
                               const std::vector<std::string>& model_paths) {
  env::Scenario scenario = env::loadScenario(file);
  for (const std::string& path : model_paths) scenario.model_paths.emplace_back(path);
  return scenario;
}

SimulatedWorld prepareWorld(const EpisodeArgs& args) {
  requirePath(args.scenario, "--scenario");
  checkEpisodeFolder(args.out_dir, "--out");  // before the episode flies, not after
  env::Scenario scenario = loadScenarioWith(args.scenario, args.model_paths);
  overridesOf(args).applyTo(scenario);
  return loadSimulatedWorld(scenario);
}

// What ran, resolved, into the record (item of design.md "Results schema").
void recordResolved(EpisodeOutput& output, const std::string& planner_params,
                    const SimulatedWorld& world) {
  output.record.planner_resolved_params = planner_params;
  output.record.scenario_resolved = metrics::scenarioYaml(world.scenario);
}

EpisodeOptions episodeOptions(const EpisodeArgs& args) {
  EpisodeOptions options;
  options.mode = args.mode == "dynamic" ? env::VehicleMode::dynamic : env::VehicleMode::kinematic;
  options.seed = args.seed;
  return options;
}

void printSummary(const EpisodeOutput& output, const std::string& out_dir, std::ostream& out) {
  const metrics::EpisodeRecord& r = output.record;
  char at_reference[96];
  if (r.reference_time_reached) {
    std::snprintf(at_reference, sizeof at_reference, "%.1f m^3 at t = %.2f s",
                  r.mapped_volume_at_reference_time_m3, r.reference_time_s);
  } else {  // there is no volume at a time the episode did not reach
    std::snprintf(at_reference, sizeof at_reference, "no volume at t = %.2f s (ended earlier)",
                  r.reference_time_s);
  }
  char line[640];
  std::snprintf(line, sizeof line,
                "status: %s (%s) at t = %.2f s, position (%.2f, %.2f, %.2f)\n"
                "mapped volume: %.1f m^3 in bounds (%.1f unbounded), coverage %.3f, %s\n"
                "tracking error: rms %.4f m, max %.4f m; cycles %llu, recoveries %llu; "
                "frames %llu; real-time factor %.1f\n",
                r.status.c_str(), r.status_detail.c_str(), r.end_time_s, r.end_position.x(),
                r.end_position.y(), r.end_position.z(), r.table3.mapped_volume_m3,
                r.mapped_volume_unbounded_m3, r.coverage, at_reference, r.tracking_error_rms_m,
                r.tracking_error_max_m, static_cast<unsigned long long>(r.cycles),
                static_cast<unsigned long long>(r.recoveries),
                static_cast<unsigned long long>(r.frames), output.timing.real_time_factor);
  out << line << "results: " << out_dir << "\n";
}

int flyCommand(const EpisodeArgs& args, const std::string& waypoints, double speed,
               std::ostream& out) {
  if (!(speed >= env::limits::kMinFlySpeed && speed <= env::limits::kMaxFlySpeed))
    throw env::InputError("", 0, "--speed", "expected a speed in [0.01, 100] m/s");
  requirePath(waypoints, "--waypoints");
  const std::vector<Eigen::Vector3d> points = env::loadWaypoints(waypoints);
  const SimulatedWorld world = prepareWorld(args);
  const env::Trajectory path = env::waypointTrajectory(points, speed);
  planners::ScriptedPlanner planner(path);
  EpisodeOptions options = episodeOptions(args);
  options.planner_params_yaml = "{waypoints: " + waypoints + "}";
  EpisodeOutput output = runEpisode(world, planner, options);
  YAML::Node fly_params;
  fly_params["waypoints"] = waypoints;
  fly_params["speed"] = speed;
  std::string waypoints_file;
  double cruise_speed = 0.0;
  env::YamlFields resolved(fly_params, "fly");  // the same resolved form as a planner's
  resolved.read("waypoints", waypoints_file);
  resolved.read("speed", cruise_speed);
  recordResolved(output, resolved.resolvedYaml(), world);
  writeEpisodeFiles(args.out_dir, output);
  out << metrics::table3Markdown({{"scripted flight", output.record.table3}});
  printSummary(output, args.out_dir, out);
  return 0;
}

int runCommand(const EpisodeArgs& args, const std::string& planner_name,
               const std::string& params_file, const std::string& params_text, double snapshot_at,
               std::ostream& out, std::ostream& err) {
  if (!std::isfinite(snapshot_at) || (snapshot_at < 0.0 && snapshot_at != -1.0))
    throw env::InputError("", 0, "--snapshot-at", "expected a finite time >= 0 s");
  if (!params_file.empty() && !params_text.empty())
    throw env::InputError("", 0, "--planner-params-yaml",
                          "give --planner-params or --planner-params-yaml, not both");
  requirePlannerName(planner_name);
  const SimulatedWorld world = prepareWorld(args);
  YAML::Node params_node;
  if (!params_file.empty()) params_node = env::loadYamlFile(params_file);
  if (!params_text.empty()) {
    try {
      params_node = YAML::Load(params_text);
    } catch (const YAML::DeepRecursion& e) {
      throw env::InputError(
          "", 0, "--planner-params-yaml",
          "expected YAML nested less deeply: more than " + std::to_string(e.depth()) + " levels");
    } catch (const YAML::Exception& e) {
      throw env::InputError("", 0, "--planner-params-yaml",
                            std::string("expected a YAML mapping: ") + e.what());
    }
    env::requireUtf8Scalars(params_node, "--planner-params-yaml");
  }
  const std::string params_label = params_file.empty() ? "--planner-params" : params_file;
  env::YamlFields params(params_node, params_label);
  const std::unique_ptr<planners::Planner> planner = planners::createPlanner(planner_name, params);
  {
    env::YamlFields probe_params(params_node, params_label);
    checkPlannerSetup(*planners::createPlanner(planner_name, probe_params), world.scenario,
                      params_label);
  }
  EpisodeOptions options = episodeOptions(args);
  options.planner_params_yaml = params_node ? YAML::Dump(params_node) : "{}";
  options.snapshot_time = snapshot_at;
  EpisodeOutput output = runEpisode(world, *planner, options);
  recordResolved(output, params.resolvedYaml(), world);
  writeEpisodeFiles(args.out_dir, output);
  if (snapshot_at >= 0.0 && !output.snapshot) {
    err << "note: the episode ended before a planning cycle at or after --snapshot-at "
        << snapshot_at << " s: no snapshot written\n";
  }
  out << metrics::table3Markdown(
      {{planner_name + " (" + args.mode + ", seed " + std::to_string(args.seed) + ")",
        output.record.table3},
       metrics::paperPeacockRow(),
       metrics::paperMbpRow()});
  printSummary(output, args.out_dir, out);
  return 0;
}

// A mistyped --episode-exe made every episode a recorded process_failed that a rerun then
// skipped as complete: it is refused before anything runs.
void requireEpisodeExecutable(const std::string& exe) {
  if (exe.empty() || !findExecutable(exe).empty()) return;
  throw env::InputError(
      "", 0, "--episode-exe",
      "expected an executable file (a path, or a program on PATH), got '" + exe + "'");
}

// Options of the suite's subcommands.
struct SuiteFileArgs {
  std::string file;
  std::string out_dir;
  int jobs = 1;
  bool overwrite = false;
  bool plots = false;
  bool large = false;  // --large: more than kLargeSuiteEpisodes episodes
  std::string episode_exe;
};

SuiteRunOptions suiteRunOptions(const SuiteFileArgs& args) {
  if (args.jobs < 1) throw env::InputError("", 0, "-j", "expected at least 1 job");
  SuiteRunOptions options;
  options.out = args.out_dir;
  options.jobs = args.jobs;
  options.overwrite = args.overwrite;
  options.episode_executable = args.episode_exe;
  requireEpisodeExecutable(args.episode_exe);
  return options;
}

int suiteRunCommand(const SuiteFileArgs& args, std::ostream& out, std::ostream& err) {
  const SuiteRunOptions options = suiteRunOptions(args);
  const SuiteFile suite = loadSuiteFile(args.file);
  requireSizeAllowed(suite, args.large);
  checkSuite(suite, &err);
  const SuiteFolderLock lock(options.out, "suite run " + args.file, true);
  prepareSuiteDir(suite, options);
  const SuiteRunSummary summary = runSuiteProcesses(suite, options, err);
  if (summary.interrupted) {
    err << "suite: interrupted; rerun the same command to resume\n";
    return 130;
  }
  writeSuiteReport(options.out, args.plots, out, err);
  out << "suite " << suite.name << ": " << summary.total << " episodes, " << summary.skipped
      << " already complete, " << summary.ran << " run, " << summary.failed << " failed\n";
  return 0;
}

int suitePlanCommand(const SuiteFileArgs& args, std::ostream& out, std::ostream& err) {
  const SuiteRunOptions options = suiteRunOptions(args);
  const SuiteFile suite = loadSuiteFile(args.file);
  requireSizeAllowed(suite, args.large);
  checkSuite(suite, &err);
  const SuiteFolderLock lock(options.out, "suite plan " + args.file, true);
  prepareSuiteDir(suite, options);
  for (const std::string& line : planLines(suite, options)) out << line << "\n";
  return 0;
}

// The value after option in a `run` argument list ("" when absent).
std::string argumentAfter(const std::vector<std::string>& args, const std::string& option) {
  for (std::size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == option) return args[i + 1];
  return "";
}

int suiteEpisodeCommand(EpisodeJob job, std::ostream& err) {
  requireEpisodeExecutable(job.executable);
  job.meta.planner = argumentAfter(job.run_args, "--planner");
  job.meta.mode = argumentAfter(job.run_args, "--mode");
  const std::string seed = argumentAfter(job.run_args, "--seed");
  if (job.meta.planner.empty() || job.meta.mode.empty() || seed.empty() ||
      seed.find_first_not_of("0123456789") != std::string::npos)
    throw env::InputError("", 0, "suite episode",
                          "expected run arguments with --planner, --mode and --seed after --");
  job.meta.seed = std::stoull(seed);
  if (job.wall_limit_s < 0.0 || !std::isfinite(job.wall_limit_s))
    throw env::InputError("", 0, "--wall-limit", "expected a finite number of seconds >= 0");
  // Idempotent: a complete folder of the same spec is not run again (resumable under GNU
  // parallel or a resubmitted Slurm array too).
  if (metrics::completedSpecHash(job.out) == job.meta.spec_hash) {
    err << "episode " << job.out.filename().string() << ": already complete, skipped\n";
    return 0;
  }
  const std::string status = runEpisodeJob(job);
  if (status == "ok") return 0;
  err << "episode " << job.out.filename().string() << ": " << status << "\n";
  return 1;
}

// Every episode of dir, or InputError when the folder has none or one fails to read (a
// baseline or a comparison must never pass silently over a broken folder).
std::vector<metrics::SuiteEpisode> allEpisodes(const std::string& dir) {
  std::vector<std::string> problems;
  auto episodes =
      metrics::readSuiteEpisodes(std::filesystem::path(dir) / "episodes", false, problems);
  if (!problems.empty()) throw env::InputError(dir, 0, "episodes", problems.front());
  if (episodes.empty()) throw env::InputError(dir, 0, "episodes", "no episode folders");
  return episodes;
}

int suiteBaselineCommand(const std::string& dir, const std::string& file, std::ostream& out) {
  const auto episodes = allEpisodes(dir);
  metrics::writeFileAtomically(file, metrics::baselineJson(episodes, metrics::currentBuildInfo()));
  out << "baseline: " << file << " (" << episodes.size() << " episodes)\n";
  return 0;
}

int suiteCompareCommand(const std::string& dir, const std::string& file, bool exact,
                        std::ostream& out) {
  const metrics::BaselineComparison c = metrics::compareToBaseline(allEpisodes(dir), file, exact);
  out << c.report;
  return c.regressions == 0 ? 0 : 1;
}

// The host record, and with `probe` the hashes scripts/host_emulation.sh checks.
int hostCommand(bool probe, std::ostream& out) {
  const metrics::HostInfo host = metrics::currentHostInfo();
  out << "cpu_model: " << host.cpu_model << "\nisa_level: " << host.isa_level
      << "\nembree_isa: " << host.embree_isa << "\nglibc_tunables: " << host.glibc_tunables
      << "\nlibm: " << host.libm << "\n";
  if (!probe) return 0;
  out << "embree_native_hash: " << env::embreeNativeHitHash()
      << "\nembree_exact_hash: " << env::exactSceneHitHash()
      << "\nlibm_glibc_hash: " << env::libmProbeHash(env::LibmSource::glibc)
      << "\nlibm_process_hash: " << env::libmProbeHash(env::LibmSource::process) << "\n";
  return 0;
}

int plannersCommand(const std::string& table, std::ostream& out) {
  if (!table.empty()) {
    out << planners::plannerParameterTable(table);
    return 0;
  }
  // The defaults as the readers resolve them: the same declaration a run records.
  for (const std::string& name : planners::plannerNames()) {
    env::YamlFields fields(YAML::Node(YAML::NodeType::Map), "defaults");
    planners::createPlanner(name, fields);
    out << name << ":\n";
    std::istringstream lines(fields.resolvedYaml());
    for (std::string line; std::getline(lines, line);) out << "  " << line << "\n";
  }
  out << "(bounds: docs/bad_input.md \"Limits\"; meanings: docs/planners/)\n";
  return 0;
}

int rankCommand(const std::vector<std::string>& dirs, const std::string& label_list,
                const std::string& out_file, std::ostream& out) {
  std::vector<metrics::EpisodeRow> rows;
  for (const std::string& dir : dirs) {
    const std::vector<metrics::EpisodeRow> more =
        metrics::readEpisodeTableCsv(std::filesystem::path(dir) / "episodes.csv");
    rows.insert(rows.end(), more.begin(), more.end());
  }
  std::vector<std::string> labels;
  std::stringstream items(label_list);
  for (std::string item; std::getline(items, item, ',');)
    if (!item.empty()) labels.push_back(item);
  const metrics::WorldRanking ranking = metrics::rankWorlds(rows, labels);
  if (ranking.cells.empty())
    throw env::InputError(dirs.front(), 0, "--labels",
                          "expected a world where two of the labels flew, found none");
  std::string command = "peacock-bench rank";
  for (const std::string& d : dirs) command += " " + d;
  if (!label_list.empty()) command += " --labels " + label_list;
  command += " --out " + out_file;
  metrics::writeFileAtomically(
      out_file, "# Planners ranked per world and across worlds\n\nMade by `" + command + "`.\n\n" +
                    metrics::worldRankingMarkdown(ranking, dirs));
  out << "rank: " << ranking.planners.size() << " planners over " << ranking.cells.size()
      << " cells -> " << out_file << "\n";
  return 0;
}

int claimsCommand(const std::string& file, const std::string& out_file, std::ostream& out) {
  const std::vector<metrics::Claim> spec = metrics::readClaimsFile(file);
  const std::vector<metrics::ClaimRow> rows = metrics::evaluateClaims(spec);
  metrics::writeFileAtomically(out_file, metrics::claimsMarkdown(spec, rows, file));
  out << "claims: " << spec.size() << " claims, " << rows.size() << " rows -> " << out_file << "\n";
  return 0;
}

// One subcommand: its CLI11 node and what it runs once parsed. Each add*Command declares its
// options into state its action owns.
struct Command {
  CLI::App* app;
  std::function<int()> run;
};
using Commands = std::vector<Command>;

void addFlyCommand(CLI::App& app, Commands& commands, std::ostream& out) {
  struct Args {
    EpisodeArgs episode;
    std::string waypoints;
    double speed = 2.0;
  };
  auto args = std::make_shared<Args>();
  CLI::App* fly = app.add_subcommand("fly", "fly a scripted waypoint path with the camera on");
  addEpisodeOptions(*fly, args->episode);
  fly->add_option("--waypoints", args->waypoints, "CSV of x,y,z waypoints")->required();
  fly->add_option("--speed", args->speed, "cruise speed along the path, m/s")->check(kFiniteNumber);
  commands.push_back(
      {fly, [args, &out] { return flyCommand(args->episode, args->waypoints, args->speed, out); }});
}

void addRunCommand(CLI::App& app, Commands& commands, std::ostream& out, std::ostream& err) {
  struct Args {
    EpisodeArgs episode;
    std::string planner = "peacock";
    std::string params_file;
    std::string params_text;
    double snapshot_at = -1.0;
  };
  auto args = std::make_shared<Args>();
  CLI::App* run = app.add_subcommand("run", "run one exploration episode");
  addEpisodeOptions(*run, args->episode);
  run->add_option("--planner", args->planner, "planner name");
  run->add_option("--planner-params", args->params_file, "planner parameter YAML");
  run->add_option("--planner-params-yaml", args->params_text,
                  "planner parameters as inline YAML (e.g. '{speed: 3}'; what suites pass)");
  run->add_option("--time-limit", args->episode.time_limit,
                  "override the scenario's time_limit (s)")
      ->check(kFiniteNumber)
      ->default_str("the scenario's");
  run->add_option("--start-jitter", args->episode.start_jitter,
                  "override start.jitter_position: start x, y uniform in +-this many m")
      ->check(kFiniteNumber)
      ->default_str("the scenario's");
  run->add_option("--yaw-jitter", args->episode.yaw_jitter,
                  "override start.jitter_yaw_deg: start yaw uniform in +-this many degrees")
      ->check(kFiniteNumber)
      ->default_str("the scenario's");
  run->add_option("--camera-noise", args->episode.camera_noise,
                  "override camera.noise_stddev: depth noise standard deviation (m)")
      ->check(kFiniteNumber)
      ->default_str("the scenario's");
  run->add_option("--snapshot-at", args->snapshot_at,
                  "also save the first planning cycle at or after this episode time (s) as "
                  "snapshot.yaml + snapshot.ot, for benchmarks")
      ->check(kFiniteNumber)
      ->default_str("never");
  commands.push_back({run, [args, &out, &err] {
                        return runCommand(args->episode, args->planner, args->params_file,
                                          args->params_text, args->snapshot_at, out, err);
                      }});
}

void addSuiteFileCommands(CLI::App& suite, Commands& commands, std::ostream& out,
                          std::ostream& err) {
  auto run_args = std::make_shared<SuiteFileArgs>();
  CLI::App* run = suite.add_subcommand(
      "run", "run every episode of a suite file as its own process, resumable; then report");
  run->add_option("file", run_args->file, "suite YAML (e.g. bench/suites/paper.yaml)")->required();
  run->add_option("--out", run_args->out_dir, "results folder")->required();
  run->add_option("-j,--jobs", run_args->jobs, "episode processes at once (default 1)");
  run->add_flag("--overwrite", run_args->overwrite,
                "remove a suite's own files (marker, episodes, report) from an --out folder of "
                "another suite; other files stay");
  run->add_flag("--plots", run_args->plots, "also draw the plots (python3-matplotlib)");
  run->add_flag("--large", run_args->large, "allow a suite of more than 10000 episodes");
  run->add_option("--episode-exe", run_args->episode_exe,
                  "run each episode as '<this> run ...' instead of peacock-bench (a wrapper)");
  commands.push_back(
      {run, [run_args, &out, &err] { return suiteRunCommand(*run_args, out, err); }});

  auto plan_args = std::make_shared<SuiteFileArgs>();
  CLI::App* plan = suite.add_subcommand(
      "plan", "print one self-contained episode command per line (GNU parallel, Slurm arrays)");
  plan->add_option("file", plan_args->file, "suite YAML")->required();
  plan->add_option("--out", plan_args->out_dir, "results folder")->required();
  plan->add_flag("--overwrite", plan_args->overwrite,
                 "remove a suite's own files (marker, episodes, report) from an --out "
                 "folder of another suite; other files stay");
  plan->add_flag("--large", plan_args->large, "allow a suite of more than 10000 episodes");
  plan->add_option("--episode-exe", plan_args->episode_exe,
                   "run each episode as '<this> run ...' instead of peacock-bench");
  commands.push_back(
      {plan, [plan_args, &out, &err] { return suitePlanCommand(*plan_args, out, err); }});
}

void addSuiteResultCommands(CLI::App& suite, Commands& commands, std::ostream& out,
                            std::ostream& err) {
  struct Args {
    std::string report_dir;
    bool report_plots = false;
    std::string baseline_dir, baseline_file;
    std::string compare_dir, compare_file;
    bool compare_exact = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* report = suite.add_subcommand(
      "report", "merge the episode folders of DIR into tables, OMPL logs (and plots)");
  report->add_option("dir", args->report_dir, "results folder")->required();
  report->add_flag("--plots", args->report_plots, "also draw the plots (python3-matplotlib)");
  commands.push_back({report, [args, &out, &err] {
                        const SuiteFolderLock lock(args->report_dir, "suite report", false);
                        writeSuiteReport(args->report_dir, args->report_plots, out, err);
                        return 0;
                      }});

  CLI::App* baseline = suite.add_subcommand(
      "baseline", "write the regression baseline (status and metrics per episode) of DIR");
  baseline->add_option("dir", args->baseline_dir, "results folder")->required();
  baseline->add_option("--out", args->baseline_file, "baseline JSON to write")->required();
  commands.push_back({baseline, [args, &out] {
                        return suiteBaselineCommand(args->baseline_dir, args->baseline_file, out);
                      }});

  CLI::App* compare = suite.add_subcommand(
      "compare", "compare DIR with a baseline: exit 1 on a regression, 2 on bad input");
  compare->add_option("dir", args->compare_dir, "results folder")->required();
  compare->add_option("baseline", args->compare_file, "baseline JSON")->required();
  compare->add_flag("--exact", args->compare_exact,
                    "every difference is a regression: any metric, any map hash");
  commands.push_back({compare, [args, &out] {
                        return suiteCompareCommand(args->compare_dir, args->compare_file,
                                                   args->compare_exact, out);
                      }});
}

void addSuiteEpisodeCommand(CLI::App& suite, Commands& commands, std::ostream& err) {
  struct Args {
    EpisodeJob job;
    std::string out;
  };
  auto args = std::make_shared<Args>();
  EpisodeJob& job = args->job;
  CLI::App* episode = suite.add_subcommand(
      "episode", "run one suite episode as a supervised child (what suite plan prints)");
  episode->add_option("--out", args->out, "the episode's folder")->required();
  episode->add_option("--suite", job.meta.suite, "suite name")->required();
  episode->add_option("--spec-hash", job.meta.spec_hash, "spec hash")->required();
  episode->add_option("--scenario-name", job.meta.scenario, "scenario name")->required();
  episode->add_option("--label", job.meta.label, "planner label")->required();
  episode->add_option("--variant", job.meta.variant, "parameter grid point");
  episode->add_option("--wall-limit", job.wall_limit_s,
                      "kill the episode after this many wall-clock seconds (0: never)");
  episode->add_option("--episode-exe", job.executable,
                      "run '<this> run ...' instead of peacock-bench run");
  episode->add_option("run_args", job.run_args, "peacock-bench run arguments")->required();
  commands.push_back({episode, [args, &err] {
                        args->job.out = args->out;
                        return suiteEpisodeCommand(args->job, err);
                      }});
}

void addResultCommands(CLI::App& app, Commands& commands, std::ostream& out) {
  struct Args {
    std::string claims_file, claims_out;
    std::vector<std::string> rank_dirs;
    std::string rank_labels, rank_out;
  };
  auto args = std::make_shared<Args>();
  CLI::App* claims = app.add_subcommand(
      "claims", "re-test every claim of a claims file on committed results (results/claims.md)");
  claims->add_option("file", args->claims_file, "claims file (results/claims.yaml)")->required();
  claims->add_option("--out", args->claims_out, "Markdown file to write")->required();
  commands.push_back(
      {claims, [args, &out] { return claimsCommand(args->claims_file, args->claims_out, out); }});

  CLI::App* rank = app.add_subcommand(
      "rank", "rank planners per world and across worlds from results folders' episodes.csv");
  rank->add_option("dirs", args->rank_dirs, "results folders (each with episodes.csv)")->required();
  rank->add_option("--labels", args->rank_labels,
                   "planner labels to rank, comma-separated (default: all)");
  rank->add_option("--out", args->rank_out, "Markdown file to write")->required();
  commands.push_back({rank, [args, &out] {
                        return rankCommand(args->rank_dirs, args->rank_labels, args->rank_out, out);
                      }});
}

void addInfoCommands(CLI::App& app, Commands& commands, std::ostream& out) {
  auto table = std::make_shared<std::string>();
  CLI::App* planners_list = app.add_subcommand(
      "planners", "list every planner with each parameter and its default (as a run records it)");
  planners_list->add_option("--table", *table,
                            "print NAME's parameters as a Markdown table (key, default, allowed, "
                            "meaning), as its docs/planners page holds it");
  commands.push_back({planners_list, [table, &out] { return plannersCommand(*table, out); }});

  auto probe = std::make_shared<bool>(false);
  CLI::App* host = app.add_subcommand(
      "host", "print this host's record (CPU, x86-64 level, Embree ISA, libm) as results keep it");
  host->add_flag("--probe", *probe,
                 "also print the ISA probe hashes (scripts/host_emulation.sh reads them)");
  commands.push_back({host, [probe, &out] { return hostCommand(*probe, out); }});
}

}  // namespace

int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{"peacock-bench: a deterministic benchmark harness for UAV exploration planners"};
  app.require_subcommand(1);
  app.option_defaults()->always_capture_default();  // --help shows each option's default
  Commands commands;
  addFlyCommand(app, commands, out);
  addRunCommand(app, commands, out, err);
  CLI::App* suite = app.add_subcommand(
      "suite", "comparison suites: suite run / plan / report / ... (docs/suites.md)");
  suite->require_subcommand(0, 1);
  addSuiteFileCommands(*suite, commands, out, err);
  addSuiteResultCommands(*suite, commands, out, err);
  addResultCommands(app, commands, out);
  addInfoCommands(app, commands, out);
  addSuiteEpisodeCommand(*suite, commands, err);

  // --version: the build an episode.json would record (commit, compiler, libraries).
  if (args.size() == 1 && args.front() == "--version") {
    const metrics::BuildInfo build = metrics::currentBuildInfo();
    out << "peacock-bench " << build.git_commit << " (" << build.compiler << ", "
        << build.build_type << "; " << build.libraries << ")\n";
    return 0;
  }
  // CLI11 reads an unknown first word as an extra argument ("A subcommand is required").
  if (!args.empty() && !args.front().starts_with("-") && args.front() != "fly" &&
      args.front() != "run" && args.front() != "suite" && args.front() != "host" &&
      args.front() != "claims" && args.front() != "rank" && args.front() != "planners") {
    err << "peacock-bench: unknown command '" << args.front()
        << "' (expected fly, run, suite, claims, rank, planners or host; see --help)\n";
    return env::kBadInputExitStatus;
  }
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return 0;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {
      out << app.help();
      return 0;
    }
    err << "peacock-bench: " << e.what() << "\n";
    return env::kBadInputExitStatus;
  }
  try {
    for (const Command& command : commands)
      if (*command.app) return command.run();
    // The in-process form (suite --scenario ... --out) was removed: suite files only.
    throw env::InputError("", 0, "suite",
                          "expected a subcommand: run, plan, report, baseline, compare or "
                          "episode with a suite file (docs/suites.md)");
  } catch (const env::InputError& e) {
    err << "peacock-bench: bad input: " << e.what() << "\n";
    return env::kBadInputExitStatus;
  } catch (const std::exception& e) {
    err << "peacock-bench: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace peacock::bench
