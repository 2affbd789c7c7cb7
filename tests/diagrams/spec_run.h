#pragma once
// SimulatedCsv (tests/diagrams): runs a diagram from a fresh context to `t` (s) and returns the
// CSV its `log` wrote, for tests that compare a wiring's log with another's byte for byte.
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "systems/framework/diagram.h"
#include "systems/framework/log_sink.h"
#include "systems/framework/simulator.h"

namespace braver::test {

inline std::string SimulatedCsv(const Diagram& d, const LogSink& log, double t, const std::string& name) {
  Simulator sim(d);
  sim.AdvanceTo(t);
  const std::string path = ::testing::TempDir() + "/" + name;
  log.WriteCsv(sim.context().Of(log), path);
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace braver::test
