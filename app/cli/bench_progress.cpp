#include "bench_progress.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace fpas::app {

namespace {

using sweep::EpisodeOutcome;
using sweep::EpisodeStatusRecord;
using sweep::SweepEpisode;
using sweep::SweepProgress;

std::string Eta(const SweepProgress& p) { return p.eta_s < 0.0 ? "ETA --" : "ETA " + FormatDuration(p.eta_s); }

class ProgressBar : public sweep::SweepObserver {
 public:
  explicit ProgressBar(std::FILE* out) : out_(out) {}
  ~ProgressBar() override {
    if (drawn_) std::fputc('\n', out_);
  }
  void OnSweepStart(const SweepProgress& p) override { Draw(p); }
  void OnEpisodeStart(const SweepEpisode&, const SweepProgress& p) override { Draw(p); }
  void OnEpisodeEnd(const SweepEpisode& e, const EpisodeStatusRecord& s, const SweepProgress& p) override {
    if (s.outcome != EpisodeOutcome::kCompleted) {
      std::fprintf(out_, "\r\033[K%s %s: %s\n", s.outcome == EpisodeOutcome::kFailed ? "FAILED" : "interrupted",
                   sweep::EpisodeLabel(e).c_str(), s.reason.c_str());
      last_line_.clear();
    }
    Draw(p);
  }
  void OnTick(const SweepProgress& p) override { Draw(p); }

 private:
  void Draw(const SweepProgress& p) {
    constexpr int kWidth = 30;
    const double fraction = p.total == 0 ? 1.0 : static_cast<double>(p.done()) / static_cast<double>(p.total);
    const int filled = static_cast<int>(std::lround(fraction * kWidth));
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(kWidth - filled), '.');
    char line[256];
    std::snprintf(line, sizeof line, "[%s] %zu/%zu done, %zu failed, %zu running, %s elapsed, %s", bar.c_str(),
                  p.done(), p.total, p.failed, p.running, FormatDuration(p.elapsed_s).c_str(), Eta(p).c_str());
    if (drawn_ && line == last_line_) return;  // the tick comes 4 times a second; redraw on change only
    std::fprintf(out_, "\r\033[K%s", line);
    std::fflush(out_);
    last_line_ = line;
    drawn_ = true;
  }
  std::FILE* out_;
  bool drawn_ = false;
  std::string last_line_;
};

class ProgressLog : public sweep::SweepObserver {
 public:
  explicit ProgressLog(std::FILE* out) : out_(out) {}
  void OnSweepStart(const SweepProgress& p) override {
    std::fprintf(out_, "fpas bench: %zu episodes, %zu already complete (skipped), %zu to run\n", p.total, p.skipped,
                 p.total - p.skipped);
    std::fflush(out_);
  }
  void OnEpisodeStart(const SweepEpisode& e, const SweepProgress&) override {
    std::fprintf(out_, "fpas bench: start %s\n", sweep::EpisodeLabel(e).c_str());
    std::fflush(out_);
  }
  void OnEpisodeEnd(const SweepEpisode& e, const EpisodeStatusRecord& s, const SweepProgress& p) override {
    const char* verdict = s.outcome == EpisodeOutcome::kCompleted ? "completed"
                          : s.outcome == EpisodeOutcome::kFailed  ? "FAILED"
                                                                  : "interrupted";
    std::fprintf(out_, "fpas bench: [%zu/%zu] %s %s in %.1f s: %s (%zu failed, %s)\n", p.done(), p.total,
                 sweep::EpisodeLabel(e).c_str(), verdict, s.wall_time_s, s.reason.c_str(), p.failed, Eta(p).c_str());
    std::fflush(out_);
  }

 private:
  std::FILE* out_;
};

}  // namespace

std::string FormatDuration(double seconds) {
  const long total = std::lround(std::max(0.0, seconds));
  char text[32];
  if (total >= 3600) {
    std::snprintf(text, sizeof text, "%ldh%02ldm", total / 3600, (total % 3600) / 60);
  } else if (total >= 60) {
    std::snprintf(text, sizeof text, "%ldm%02lds", total / 60, total % 60);
  } else {
    std::snprintf(text, sizeof text, "%lds", total);
  }
  return text;
}

std::unique_ptr<sweep::SweepObserver> MakeProgressBar(std::FILE* terminal) {
  return std::make_unique<ProgressBar>(terminal);
}

std::unique_ptr<sweep::SweepObserver> MakeProgressLog(std::FILE* log) { return std::make_unique<ProgressLog>(log); }

}  // namespace fpas::app
