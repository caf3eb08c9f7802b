#ifndef STITCHSIM_VERIFICATION_REPORTS_REPORTS_H_
#define STITCHSIM_VERIFICATION_REPORTS_REPORTS_H_

#include "verification/reports/report_util.h"

namespace stitchsim::reports {

// Each writes ctx.out_dir/<name>.md with its CSV files and PNG plots (see app/report.cc).
void WriteConvergenceReport(const ReportContext& ctx);   // convergence.md
void WriteMassScalingReport(const ReportContext& ctx);   // mass-scaling.md
void WriteSpeedVsErrorReport(const ReportContext& ctx);  // speed-vs-error.md
// verification.md and verification.json: the rows of the default suite (with ctx.quick its
// first cases); returns true when every row passed.
bool WriteVerificationReport(const ReportContext& ctx);
// speed.md and speed_<program>.json: every benchmark program of ctx.bench_dir (with ctx.quick
// the first benchmark of each, briefly).
void WriteSpeedReport(const ReportContext& ctx);

}  // namespace stitchsim::reports

#endif  // STITCHSIM_VERIFICATION_REPORTS_REPORTS_H_
