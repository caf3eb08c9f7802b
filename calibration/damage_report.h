#ifndef STITCHSIM_CALIBRATION_DAMAGE_REPORT_H_
#define STITCHSIM_CALIBRATION_DAMAGE_REPORT_H_

#include <string>
#include <vector>

#include "calibration/damage_fit.h"

namespace stitchsim::calibration {

// What a profile says of its parameter, in words: determined (with its bracket), bounded on one
// side only, or not determined (damage_fit.h, DamageProfile).
std::string ProfileVerdict(const DamageProfile& profile, const FitParameter& parameter);

// When the profiles found a point the curve tells from the fit (DamageFitResult::fit_is_local):
// what to say, with the --params to refit from it; empty otherwise.
std::string LocalMinimumWarning(const DamageFitResult& r);

// The damage fit's sections of reports/calibration.md after the common part (report.h): the
// derived G_f, the noise probe, the bootstrap (with the round trip against `truth` when
// have_truth), the coarse scan, the slices and the profiles.
std::string DamageReportSections(const DamageFitResult& r, const std::vector<FitParameter>& truth,
                                 bool have_truth);

}  // namespace stitchsim::calibration

#endif  // STITCHSIM_CALIBRATION_DAMAGE_REPORT_H_
