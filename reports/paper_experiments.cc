#include "reports/paper_experiments.h"

#include "reports/paper_sections.h"

namespace braver {

void RegisterPaperExperiments(ExperimentRegistry& r) {
  // Costs order the pool: the longest first, so that a pool of two finishes together.
  r.Add({.name = "fig5",
         .summary = "Sec. IV-A, Fig. 5: a lateral force and a roll torque sine, each estimate against the truth",
         .parts = {{"fig5-force", [](const std::string& d, const PartOptions& o) { RunFig5Part("force:y:sine:amp=10:period=2", d, o); }, 3},
                   {"fig5-torque", [](const std::string& d, const PartOptions& o) { RunFig5Part(kRollSinePart, d, o); }, 3}},
         .section = [](const std::vector<Metrics>& m, const PaperResults& p) { return Fig5Section(m[0], m[1], p); },
         .figure = "fig5"});
  r.Add({.name = "fig6",
         .summary = "Sec. IV-B, Fig. 6: the roll sine without noise, the proposed estimator beside GM observers at five cut-offs",
         .parts = {{"fig6", RunFig6Part, 4}},
         .section = [](const std::vector<Metrics>& m, const PaperResults& p) { return Fig6Section(m[0], p); },
         .figure = "fig6"});
  r.Add({.name = "table1",
         .summary = "Sec. IV-C, Table I, Fig. 7: the roll sine under eq. 32 gyro noise, MSE per observer over 10 seeds",
         .parts = {{"table1-a", [](const std::string& d, const PartOptions& o) { RunTable1Part(1, d, o); }, 8},
                   {"table1-b", [](const std::string& d, const PartOptions& o) { RunTable1Part(6, d, o); }, 8}},
         .section = [](const std::vector<Metrics>& m, const PaperResults& p) { return Table1Section(m, p); },
         .figure = "fig7"});
  r.Add({.name = "fig8",
         .summary = "Sec. V-A, Fig. 8: dragging a 7 kg cart, compensation off / GM / proposed / low-lag",
         .parts = {{"drag", [](const std::string& d, const PartOptions& o) { RunLoadPart("cart", 0.1, d, o); }, 7}},
         .section = [](const std::vector<Metrics>& m, const PaperResults& p) { return DragSection(m[0], p); },
         .figure = "fig8"});
  r.Add({.name = "fig10",
         .summary = "Sec. V-B, Fig. 10: a 2 kg box on the torso for 10 s, compensation off / GM / proposed / low-lag",
         .parts = {{"box", [](const std::string& d, const PartOptions& o) { RunLoadPart("box", 0.05, d, o); }, 6}},
         .section = [](const std::vector<Metrics>& m, const PaperResults& p) { return BoxSection(m[0], p); },
         .figure = "fig10"});
  r.Add({.name = "fig12",
         .summary = "Sec. V-C, Fig. 12: a 75 N, 0.1 s forward push while walking: speed change, pitch shift, recovery",
         .parts = {{"push", RunPushPart, 2}},
         .section = [](const std::vector<Metrics>& m, const PaperResults& p) { return PushSection(m[0], p); },
         .figure = "fig12"});
}

}  // namespace braver
