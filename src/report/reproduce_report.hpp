#pragma once
// Files written by `gts reproduce` (results/paper/): Figs 1–9 redrawn (PNG + .gp, from the
// CSVs fig1_deadzone.csv, fig2_4_step.csv, fig5_6_pd_step.csv, fig7_9_square.csv), the ϱ sweep
// (rho_sweep.csv/png), runs.json (every run's metrics) and README.md: the verdict per statement
// of the paper, the runs' table and the sweeps. Formats analysis/paper_reproduction.hpp only.
#include <string>

#include "analysis/paper_reproduction.hpp"

namespace gts {

// Writes everything into `dir` (created).
void write_reproduction(const std::string& dir, const PaperReproduction& rep);

}  // namespace gts
