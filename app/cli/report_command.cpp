#include "report_command.h"

#include <iostream>
#include <memory>

#include "fpas/app/sweep/report.h"
#include "fpas/app/records/files.h"
#include "fpas/common/error.h"
#include "fpas/common/output_file.h"

namespace fpas::app {

namespace {

struct ReportArguments {
  std::string sweep_dir;
  std::string format = "md";
  std::string out_file;
};

}  // namespace

Command AddReportCommand(CLI::App& app) {
  auto args = std::make_shared<ReportArguments>();
  CLI::App* cmd = app.add_subcommand("report", "Merge a sweep folder (fpas bench --out DIR) into the paper's tables");
  cmd->add_option("dir", args->sweep_dir, "Sweep folder")->required();
  cmd->add_option("--format", args->format, "md (Markdown tables) or csv (one number per row)")->capture_default_str();
  cmd->add_option("--out", args->out_file, "Write the report here (default: standard output)");

  return {cmd, [args]() {
            if (args->format != "md" && args->format != "csv") {
              throw InputError("--format '" + args->format + "': use md or csv");
            }
            // The target is checked before any work: a device or a folder is never replaced.
            if (!args->out_file.empty()) CheckOutputFile(std::filesystem::absolute(args->out_file), "--out");
            const sweep::BenchFolder folder = sweep::LoadBenchFolder(args->sweep_dir);
            const std::filesystem::path dir(args->sweep_dir);
            // Say which files were left out and why, then report the rest.
            for (const sweep::FolderProblem& p : folder.problems) {
              std::cerr << "fpas report: warning: " << (dir / p.path).string() << " " << p.why << "; left out\n";
            }
            for (const sweep::EpisodeEntry& e : folder.episodes) {
              if (e.status) {
                std::cerr << "fpas report: note: "
                          << (dir / e.world / e.planner / ("seed-" + std::to_string(e.seed))).string()
                          << ": the episode failed (" << e.status->reason << "); counted as unsuccessful\n";
              }
            }
            const sweep::Report report = sweep::BuildReport(folder);
            const std::string text = args->format == "csv" ? sweep::FormatCsv(report) : sweep::FormatMarkdown(report);
            if (args->out_file.empty()) {
              std::cout << text;
            } else {
              const std::filesystem::path out = std::filesystem::absolute(args->out_file);
              PrepareOutputDirectory(out.parent_path());
              WriteFileAtomically(out, text, "--out");
              std::cerr << "fpas report: wrote " << out.string() << "\n";
            }
            return 0;
          }};
}

}  // namespace fpas::app
