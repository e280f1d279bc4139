#pragma once
// Files written by `gts verify`: README.md (the verdict table), verification.json (status and
// every check, the design's bound, every scenario), one CSV per data table and the plots
// (.gp beside each .png, drawn from those CSVs).
#include <string>

#include "analysis/verification_run.hpp"

namespace gts {

struct VerifyReportInfo {
  std::string problem_name;
  std::string problem_source;
  std::string design_source;  // "" when the problem's controller is the design
  std::string command;        // the command line that produced the report
  bool plots = true;
};

// Writes everything into `dir` (created); returns the file names written.
std::vector<std::string> write_verification_report(const std::string& dir,
                                                   const VerificationReport& rep,
                                                   const VerifyInputs& in,
                                                   const VerifyReportInfo& info);

}  // namespace gts
