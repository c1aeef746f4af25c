#include "tune/progress_reporter.hpp"

#include <algorithm>

#include <unistd.h>

namespace smctune {
namespace {

std::string clock_text(double seconds) {
  if (!(seconds >= 0.0) || seconds > 360000.0) return "--:--";
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

}  // namespace

ProgressMode default_progress_mode(bool quiet) {
  if (quiet) return ProgressMode::none;
  return ::isatty(STDERR_FILENO) ? ProgressMode::bar : ProgressMode::lines;
}

ProgressReporter::ProgressReporter(ProgressMode mode, double line_period, std::FILE* stream)
    : mode_(mode), line_period_(line_period), stream_(stream), start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void ProgressReporter::update(long evaluations, long budget, double best_cost, int stage, int stages,
                              const std::string& algorithm, bool replayed) {
  if (mode_ == ProgressMode::none) return;
  const auto now = std::chrono::steady_clock::now();
  evaluations_ = evaluations;
  budget_ = budget;
  best_ = best_cost;
  stage_ = stage;
  stages_ = stages;
  algorithm_ = algorithm;
  if (!replayed) {
    if (computed_at_start_ < 0) {
      computed_at_start_ = evaluations - 1;
      first_computed_ = now;
    }
    computed_ = evaluations;
  }
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  const double period = mode_ == ProgressMode::bar ? 0.1 : line_period_;
  if (since >= period || (!drawn_ && mode_ == ProgressMode::bar)) {
    draw(false);
    last_draw_ = now;
  }
}

void ProgressReporter::draw(bool final) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  double eta = -1.0;
  if (computed_at_start_ >= 0 && computed_ > computed_at_start_ + 1) {
    const double rate = static_cast<double>(computed_ - computed_at_start_) /
                        std::max(1e-9, std::chrono::duration<double>(now - first_computed_).count());
    eta = static_cast<double>(std::max(0L, budget_ - evaluations_)) / rate;
  }
  char facts[256];
  std::snprintf(facts, sizeof facts, "%ld/%ld evals  best %.6g  stage %d/%d %s  elapsed %s  ETA %s", evaluations_,
                budget_, best_, stage_ + 1, stages_, algorithm_.c_str(), clock_text(elapsed).c_str(),
                final ? "0:00" : clock_text(eta).c_str());
  if (mode_ == ProgressMode::bar) {
    constexpr int width = 24;
    const double fraction = budget_ > 0 ? std::min(1.0, static_cast<double>(evaluations_) / static_cast<double>(budget_)) : 0.0;
    const int filled = static_cast<int>(fraction * width);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(width - filled), '.');
    std::fprintf(stream_, "\r\033[Ktune [%s] %s", bar.c_str(), facts);
  } else {
    std::fprintf(stream_, "tune: %s\n", facts);
  }
  std::fflush(stream_);
  drawn_ = true;
}

void ProgressReporter::finish(const std::string& message) {
  if (mode_ == ProgressMode::none) return;
  if (mode_ == ProgressMode::bar) {
    if (drawn_) draw(true);
    std::fprintf(stream_, "\n");
  }
  if (!message.empty()) std::fprintf(stream_, "tune: %s\n", message.c_str());
  std::fflush(stream_);
}

}  // namespace smctune
