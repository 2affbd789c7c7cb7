#include "sweeps/outcome_watcher.h"

namespace braver {

OutcomeWatcher::OutcomeWatcher(const std::vector<PointJob>& jobs, const OnPointDone& on_done)
    : jobs_(jobs), on_done_(on_done), seen_(jobs.size(), false), missing_(jobs.size()) {}

size_t OutcomeWatcher::Poll() {
  for (size_t i = 0; i < jobs_.size(); ++i) {
    if (seen_[i]) continue;
    const auto o = PointOutcome::Read(jobs_[i].OutcomePath());
    if (!o || o->key != jobs_[i].key) continue;
    seen_[i] = true;
    --missing_;
    if (on_done_) on_done_(jobs_[i], *o);
  }
  return missing_;
}

void OutcomeWatcher::MarkMissing(const std::string& note) {
  Poll();
  for (size_t i = 0; i < jobs_.size(); ++i) {
    if (seen_[i]) continue;
    PointOutcome o;
    o.key = jobs_[i].key;
    o.note = note;
    o.stderr_tail = "";
    o.Write(jobs_[i].OutcomePath());
    seen_[i] = true;
    --missing_;
    if (on_done_) on_done_(jobs_[i], o);
  }
}

}  // namespace braver
