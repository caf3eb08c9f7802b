#ifndef STITCHSIM_VERIFICATION_CASES_IMPLICIT_IDA_H_
#define STITCHSIM_VERIFICATION_CASES_IMPLICIT_IDA_H_

// Internal to the implicit_ida verification case: implicit_ida.cc (the case, the frictional
// die) and implicit_ida_disc.cc (the foam discs, held and free) share the row helpers.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "verification/check.h"
#include "verification/implicit/ida_quasistatic.h"

namespace stitchsim::cases::implicit_ida {

inline constexpr char kName[] = "implicit_ida";

// IDA's problem size and work, for a row's quantity.
inline std::string Stats(const IdaResult& r) {
  char buf[200];
  std::snprintf(buf, sizeof buf, " [%d unknowns, band %d, %ld steps, %ld f-evals, %ld J]",
                r.unknowns, r.bandwidth, r.steps, r.residual_evaluations, r.jacobian_evaluations);
  return buf;
}

inline std::string Walls(double ida, double explicit_s) {
  char buf[120];
  std::snprintf(buf, sizeof buf, " (wall: IDA %.3g s, explicit %.3g s)", ida, explicit_s);
  return buf;
}

// A row that fails with the solver's message as its quantity (an IDA Error is a failed check).
inline CheckRow FailedRow(const std::string& what, const std::string& message) {
  return MakeRow(kName, what + ": " + message, 0.0, NAN, 0.0, 0.0);
}

// The rows of the frictional die (implicit_ida.cc) and of the foam discs (implicit_ida_disc.cc).
void DieRows(std::vector<CheckRow>* rows);
void DiscRows(std::vector<CheckRow>* rows);

}  // namespace stitchsim::cases::implicit_ida

#endif  // STITCHSIM_VERIFICATION_CASES_IMPLICIT_IDA_H_
