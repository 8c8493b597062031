#include "bench_command.h"

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "bench_progress.h"
#include "world_options.h"
#include "run_command.h"
#include "fpas/app/sweep/sweep.h"
#include "fpas/app/sweep/suite.h"
#include "fpas/app/sweep/sweep_runner.h"
#include "fpas/app/records/files.h"
#include "fpas/common/error.h"
#include "fpas/planner/registry.h"
#include "fpas/worlds/registry.h"
#include "fpas/app/records/version.h"

namespace fpas::app {

namespace {

int HardwareCores() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

struct BenchArguments {
  std::string worlds = sweep::JoinNames(sweep::DefaultSweepWorlds(), ",");
  std::string suite;  ///< a suite file instead of --worlds
  std::string planners = sweep::JoinNames(sweep::DefaultSweepPlanners(), ",");
  int seeds = 10;
  std::uint64_t world_seed = 1;
  int jobs = HardwareCores();
  std::string shard;
  double timeout_s = 0.0;
  double max_sim_time_s = 0.0;
  std::string run_args;
  std::string out_dir;
};

/// --run-args split on whitespace, each checked by `fpas run`'s own parser now, so a typo fails
/// the sweep before any episode starts instead of failing every episode.
std::vector<std::string> ParseRunArgs(const std::string& text) {
  std::vector<std::string> tokens;
  std::istringstream in(text);
  for (std::string token; in >> token;) tokens.push_back(token);
  for (const std::string& t : tokens) {
    for (const char* reserved : {"--world", "--world-seed", "--seed", "--planner", "--out", "--max-sim-time"}) {
      if (t == reserved || t.rfind(std::string(reserved) + "=", 0) == 0) {
        throw InputError("--run-args '" + text + "': " + reserved + " is set by fpas bench itself");
      }
    }
  }
  CLI::App parser;
  // Kept alive through parse(): CLI11 writes the values into the arguments this Command owns.
  const Command run = AddRunCommand(parser);
  std::vector<std::string> argv = {"run"};
  argv.insert(argv.end(), tokens.begin(), tokens.end());
  std::reverse(argv.begin(), argv.end());  // CLI11 parses a reversed vector
  try {
    parser.parse(argv);
  } catch (const CLI::ParseError& e) {
    throw InputError("--run-args '" + text + "': " + e.what());
  } catch (const InputError& e) {  // a value refused by its option field's check
    throw InputError("--run-args '" + text + "': " + e.what());
  }
  return tokens;
}

/// The "model name" of the first CPU in /proc/cpuinfo ("unknown" where there is none).
std::string CpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) {
      const std::size_t colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  }
  return "unknown";
}

/// The sweep as one reproducible command line (every option explicit).
std::string CommandLine(const BenchArguments& a, const std::vector<std::string>& worlds,
                        const std::vector<std::string>& planners) {
  const std::string world_option = a.suite.empty() ? "--worlds " + sweep::JoinNames(worlds, ",") : "--suite " + a.suite;
  std::string command = "fpas bench " + world_option + " --planners " +
                        sweep::JoinNames(planners, ",") + " --seeds " + std::to_string(a.seeds) + " --world-seed " +
                        std::to_string(a.world_seed) + " --jobs " + std::to_string(a.jobs);
  if (!a.shard.empty()) command += " --shard " + a.shard;
  if (a.timeout_s > 0.0) command += " --timeout " + sweep::NumberArgument(a.timeout_s);
  if (a.max_sim_time_s > 0.0) command += " --max-sim-time " + sweep::NumberArgument(a.max_sim_time_s);
  if (!a.run_args.empty()) command += " --run-args '" + a.run_args + "'";
  return command + " --out " + a.out_dir;
}

/// bench.json, or bench.shard-<i>-of-<N>.json for a shard, so shards sharing a folder on a cluster
/// file system never overwrite each other's record.
std::filesystem::path RecordFile(const BenchArguments& a, const sweep::Shard& shard) {
  if (a.shard.empty()) return std::filesystem::path(a.out_dir) / "bench.json";
  return std::filesystem::path(a.out_dir) /
         ("bench.shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".json");
}

/// The options and their defaults, as `fpas bench --help` lists them.
void AddBenchOptions(CLI::App& cmd, BenchArguments& args) {
  CLI::Option* worlds =
      cmd.add_option("--worlds", args.worlds, "Comma-separated built-in worlds and world files")->capture_default_str();
  cmd.add_option("--suite", args.suite,
                 "A suite file (YAML: world files, importer options, scenario indices) instead of --worlds")
      ->excludes(worlds);
  cmd.add_option("--planners", args.planners, "Comma-separated planners")->capture_default_str();
  // Ranges: a nonsense value is refused here, never passed on to fail in every episode.
  AddRangedOption(cmd, "--seeds", FieldInfo{"seeds", "", 1, 100000}, args.seeds, "Seeds 1..N per world and planner");
  AddSeedOption(cmd, "--world-seed", args.world_seed, "Seed of the procedural worlds (the same for every episode)");
  // More processes than a few per core only thrash; each episode keeps about one core busy.
  AddRangedOption(cmd, "--jobs", FieldInfo{"jobs", "", 1, 8.0 * HardwareCores()}, args.jobs,
                  "Episodes run in parallel (default: hardware cores)");
  cmd.add_option("--shard", args.shard,
                 "Run only slice i of N (0-based): the episodes at positions k with k % N == i");
  AddRangedOption(cmd, "--timeout", FieldInfo{"timeout_s", "", 0.0, 1e7}, args.timeout_s,
                  "Wall-clock limit per episode in seconds; the episode is killed and recorded failed (0: none)");
  AddRangedOption(cmd, "--max-sim-time", FieldInfo{"max_sim_time_s", "", 0.0, 1e7}, args.max_sim_time_s,
                  "Sim-time budget per episode, passed to run (0: run's default)");
  cmd.add_option("--run-args", args.run_args,
                 "Extra fpas run options for every episode, e.g. '--stage-margin favour-reactive' (an A/B of a parameter)");
  cmd.add_option("--out", args.out_dir, "Sweep folder: <world>/<planner>/seed-<S>/ per episode, bench.json")
      ->required();
}

/// What the arguments ask for, fully checked: the episodes of this shard and how to run them.
struct BenchPlan {
  std::vector<sweep::SweepWorld> sweep_worlds;  ///< labels and the world files to write
  std::vector<std::string> worlds;              ///< the labels
  std::vector<std::string> planners;
  sweep::Shard shard;
  std::size_t episodes_in_sweep = 0;  ///< before the shard is cut out
  std::vector<sweep::SweepEpisode> episodes;
  sweep::SweepOptions options;
};

/// Every input check, in the order the user meets them; throws InputError before anything is
/// written, so a bad command line never leaves a half-made sweep folder.
BenchPlan PlanBench(const BenchArguments& args) {
  BenchPlan plan;
  std::vector<std::string> world_names;
  for (const worlds::BuiltinWorldInfo& w : worlds::BuiltinWorlds()) world_names.push_back(w.name);
  plan.sweep_worlds = args.suite.empty() ? sweep::ParseWorldList(args.worlds, world_names)
                                         : sweep::LoadSuite(args.suite, world_names);
  plan.worlds = sweep::Labels(plan.sweep_worlds);
  plan.planners = sweep::ParseNameList("--planners", args.planners, planner::PlannerNames());
  plan.shard = args.shard.empty() ? sweep::Shard{} : sweep::ParseShard(args.shard);
  const std::vector<sweep::SweepEpisode> all = sweep::MakeEpisodeList(plan.worlds, plan.planners, args.seeds);
  plan.episodes_in_sweep = all.size();
  plan.episodes = sweep::SelectShard(all, plan.shard);

  plan.options.sweep_dir = args.out_dir;
  plan.options.world_seed = args.world_seed;
  plan.options.jobs = args.jobs;
  plan.options.timeout_s = args.timeout_s;
  plan.options.max_sim_time_s = args.max_sim_time_s;
  plan.options.extra_run_args = ParseRunArgs(args.run_args);
  for (const sweep::SweepWorld& w : plan.sweep_worlds) {
    if (!w.base.empty()) plan.options.world_files[w.label] = sweep::WorldArgument(args.out_dir, w);
  }
  sweep::PlanSweep(plan.episodes, plan.options);
  return plan;
}

/// The record's "arguments": every option as it took effect, the lists parsed.
nlohmann::ordered_json ArgumentsRecord(const BenchArguments& args, const BenchPlan& plan) {
  nlohmann::ordered_json world_files = nlohmann::ordered_json::object();
  for (const sweep::SweepWorld& w : plan.sweep_worlds) {
    if (!w.base.empty()) world_files[w.label] = plan.options.world_files.at(w.label);
  }
  return {{"worlds", plan.worlds},
          {"suite", args.suite.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(args.suite)},
          {"world_files", world_files},
          {"planners", plan.planners},
          {"seeds", args.seeds},
          {"world_seed", args.world_seed},
          {"jobs", args.jobs},
          {"shard", args.shard.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(args.shard)},
          {"timeout_s", args.timeout_s},
          {"max_sim_time_s", args.max_sim_time_s},
          {"run_args", plan.options.extra_run_args},
          {"out", args.out_dir}};
}

/// bench.json as written before the first episode: how the sweep was asked for and where it ran.
nlohmann::ordered_json StartRecord(const BenchArguments& args, const BenchPlan& plan) {
  return {{"schema", "fpas.bench/1"},
          {"command", CommandLine(args, plan.worlds, plan.planners)},
          {"arguments", ArgumentsRecord(args, plan)},
          {"episodes", plan.episodes.size()},
          {"episodes_in_sweep", plan.episodes_in_sweep},
          {"machine", {{"cpu_model", CpuModel()}, {"cores", HardwareCores()}}},
          {"fpas_version", records::FpasVersion()},
          {"date_utc", sweep::UtcTimestamp()}};
}

/// The record's "result", added once the sweep has ended or been interrupted.
nlohmann::ordered_json ResultRecord(const sweep::SweepSummary& summary) {
  const sweep::SweepProgress& p = summary.progress;
  return {{"completed", p.completed},
          {"failed", p.failed},
          {"skipped", p.skipped},
          {"interrupted_by",
           summary.interrupt_signal == 0
               ? nlohmann::ordered_json(nullptr)
               : nlohmann::ordered_json(std::string("SIG") + sigabbrev_np(summary.interrupt_signal))},
          {"wall_time_s", summary.wall_time_s},
          {"finished_utc", sweep::UtcTimestamp()}};
}

/// The closing lines and the exit code: 128 + the signal when interrupted (the shell's
/// convention), else 1 when any episode failed.
int FinishBench(const sweep::SweepSummary& summary, const std::filesystem::path& record_file,
                const std::string& out_dir) {
  const sweep::SweepProgress& p = summary.progress;
  std::printf("fpas bench: %zu episodes: %zu skipped (already complete), %zu completed, %zu failed; wall time %s\n",
              p.total, p.skipped, p.completed, p.failed, FormatDuration(summary.wall_time_s).c_str());
  if (summary.interrupt_signal != 0) {
    std::printf("fpas bench: stopped by SIG%s; rerun the same command to resume\n",
                sigabbrev_np(summary.interrupt_signal));
    return 128 + summary.interrupt_signal;
  }
  std::printf("fpas bench: wrote %s; tables: fpas report %s\n", record_file.c_str(), out_dir.c_str());
  return p.failed > 0 ? 1 : 0;
}

/// DIR/worlds/<label>.yaml for every file world (the same text on every resume and shard).
void WriteWorldFiles(const BenchArguments& args, const BenchPlan& plan) {
  for (const sweep::SweepWorld& w : plan.sweep_worlds) {
    if (w.base.empty()) continue;
    const std::filesystem::path file = sweep::WorldArgument(args.out_dir, w);
    PrepareOutputDirectory(file.parent_path());
    WriteFileAtomically(file, sweep::SweepWorldFileText(w));
  }
}

/// The record is written twice: before the run (so an interrupted sweep still says what it was)
/// and after it, with the result.
int RunBench(const BenchArguments& args) {
  const BenchPlan plan = PlanBench(args);  // every input error before anything is written
  PrepareOutputDirectory(plan.options.sweep_dir);
  WriteWorldFiles(args, plan);
  nlohmann::ordered_json record = StartRecord(args, plan);
  const std::filesystem::path record_file = RecordFile(args, plan.shard);
  WriteFileAtomically(record_file, record.dump(2) + "\n");

  const bool terminal = isatty(STDERR_FILENO) == 1;
  std::unique_ptr<sweep::SweepObserver> observer = terminal ? MakeProgressBar(stderr) : MakeProgressLog(stdout);
  const sweep::SweepSummary summary = sweep::RunSweep(plan.episodes, plan.options, observer.get());
  observer.reset();  // ends the progress line

  record["result"] = ResultRecord(summary);
  WriteFileAtomically(record_file, record.dump(2) + "\n");
  return FinishBench(summary, record_file, args.out_dir);
}

}  // namespace

Command AddBenchCommand(CLI::App& app) {
  auto args = std::make_shared<BenchArguments>();
  CLI::App* cmd =
      app.add_subcommand("bench", "Run every (world, planner, seed) episode as its own process: the paper's benchmark");
  AddBenchOptions(*cmd, *args);
  return {cmd, [args]() { return RunBench(*args); }};
}

}  // namespace fpas::app
