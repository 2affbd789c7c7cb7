#pragma once
// Progress: the sweep's progress on stderr. On a terminal one line redrawn in place,
//   [##########----------] 12/40  falls 2  failed 0  ETA 1m05s
// otherwise (a log file, CI) one line each time another ~5 % of the points is done.
// The ETA assumes the remaining points take as long as the finished ones (wall time so far).
#include <chrono>
#include <ostream>
#include <string>

#include "sweeps/point_outcome.h"

namespace braver {

class Progress {
 public:
  Progress(std::ostream& out, bool terminal, int total);
  void Add(const PointOutcome& o);
  void Finish();
  int done() const { return done_; }
  int falls() const { return falls_; }
  int failures() const { return failed_; }

 private:
  void Print();

  std::ostream& out_;
  bool terminal_;
  int total_, done_ = 0, falls_ = 0, failed_ = 0, next_step_ = 1;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace braver
