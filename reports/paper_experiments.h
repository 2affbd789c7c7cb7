#pragma once
// RegisterPaperExperiments: the paper's experiments (Sec. IV and V) as entries of the experiment
// registry (experiment_registry.h), in the report's order, each with its parts
// (reproduce_parts.h), its section rule (paper_sections.h) and its figure (scripts/report_figures.py):
//   fig5    Sec. IV-A, Fig. 5    parts fig5-force, fig5-torque          figure fig5
//   fig6    Sec. IV-B, Fig. 6    part fig6                              figure fig6
//   table1  Sec. IV-C, Table I   parts table1-a, table1-b (seeds 1-5, 6-10)  figure fig7
//   fig8    Sec. V-A, Fig. 8     part drag                              figure fig8
//   fig10   Sec. V-B, Fig. 10    part box                               figure fig10
//   fig12   Sec. V-C, Fig. 12    part push                              figure fig12
#include "reports/experiment_registry.h"

namespace braver {

void RegisterPaperExperiments(ExperimentRegistry& registry);

}  // namespace braver
