#include "sweeps/progress.h"

#include <cstdio>

namespace braver {

Progress::Progress(std::ostream& out, bool terminal, int total)
    : out_(out), terminal_(terminal), total_(total), start_(std::chrono::steady_clock::now()) {}

void Progress::Add(const PointOutcome& o) {
  ++done_;
  if (o.status() == PointOutcome::Status::kFell) ++falls_;
  if (o.status() == PointOutcome::Status::kFailed) ++failed_;
  if (terminal_) {
    Print();
  } else if (20L * done_ >= static_cast<long>(next_step_) * total_) {
    Print();
    while (20L * done_ >= static_cast<long>(next_step_) * total_ && next_step_ <= 20) ++next_step_;
  }
}

void Progress::Print() {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = done_ > 0 ? elapsed / done_ * (total_ - done_) : 0.0;
  char line[200];
  const int width = 20, filled = total_ > 0 ? width * done_ / total_ : width;
  std::string bar(static_cast<size_t>(filled), '#');
  bar += std::string(static_cast<size_t>(width - filled), '-');
  std::snprintf(line, sizeof line, "[%s] %d/%d  falls %d  failed %d  ETA %dm%02ds", bar.c_str(), done_, total_, falls_,
                failed_, static_cast<int>(eta) / 60, static_cast<int>(eta) % 60);
  if (terminal_) out_ << "\r" << line << std::flush;
  else out_ << "braver sweep: " << line << "\n" << std::flush;
}

void Progress::Finish() {
  if (terminal_ && done_ > 0) out_ << "\n" << std::flush;
}

}  // namespace braver
