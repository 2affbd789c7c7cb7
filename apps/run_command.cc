#include "apps/run_command.h"

#include <iostream>

#include "apps/cli.h"
#include "apps/output_folder.h"
#include "apps/plot.h"
#include "diagrams/filter_demo.h"
#include "systems/framework/simulator.h"

namespace braver {

int RunFilterDemo(const std::vector<std::string>& args, const std::string& default_out) {
  CLI::App app("The filter demo: a 0.5 Hz sine with seeded Gaussian noise through the paper's low-pass "
               "(eq. 4) and moving-average (eq. 18) filters, logged at 500 Hz.", "run filter-demo");
  std::string out = default_out;
  FilterDemoOptions o;
  app.add_option("--out", out, "output folder")->capture_default_str();
  app.add_option("--seed", o.seed, "noise seed (same seed, same log)")->capture_default_str();
  app.add_option("--duration", o.duration_s, "simulated time, s")->capture_default_str()->check(CLI::Range(0.01, 3600.0));
  app.add_option("--cutoff", o.cutoff_hz, "low-pass cut-off, Hz")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--window", o.window, "moving-average window, samples at 500 Hz")->capture_default_str()->check(CLI::Range(1, 100000));
  if (int rc = Parse(app, args); rc >= 0) return rc;
  PrepareOutputFolder(out);
  FilterDemo demo = BuildFilterDemo(o);
  Simulator sim(*demo.diagram);
  sim.AdvanceTo(o.duration_s);
  const std::string log = out + "/log.csv";
  demo.log->WriteCsv(sim.context().Of(*demo.log), log);
  std::cout << "wrote " << log << " (" << demo.log->num_rows(sim.context().Of(*demo.log)) << " rows, seed "
            << o.seed << ")\n";
  if (Plot(log, out + "/filters.png", {"noisy,clean", "clean,lowpass,moving_average"}, "filter demo"))
    std::cout << "wrote " << out << "/filters.png\n";
  return 0;
}

}  // namespace braver
