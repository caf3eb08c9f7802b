#ifndef STITCHSIM_VERIFICATION_CHECK_H_
#define STITCHSIM_VERIFICATION_CHECK_H_

#include <cmath>
#include <string>
#include <vector>

namespace stitchsim {

// What a row's tolerance rests on.
enum class RowKind {
  kOracle,     // an oracle or cited value; the tolerance derived from an error estimate of
               // that quantity (a mesh order with its constant, round-off, the quasi-static
               // error an implicit twin measures)
  kCriterion,  // a threshold a user or the thesis sets (KE/IE < 5 %, say); basis: its source
  kBound,      // a regression bound: it guards against a change, proves nothing (an observed
               // order at least p_min, a tolerance not yet derived); basis: what it bounds
  kInfo,       // informational: no tolerance (see CheckRow::informational)
};
const char* ToString(RowKind kind);  // "oracle", "criterion", "bound", "info"

// One verification row: a quantity computed by stitchsim (got) against an oracle or cited
// value (expected). rel_error = |got - expected| / scale, scale = |expected| unless given
// (a quantity whose expected value is 0, like a balance error already relative to the largest
// energy, uses scale 1). pass = every number finite and rel_error <= tolerance; NaN or Inf fails.
struct CheckRow {
  std::string case_name;
  std::string quantity;
  double expected = 0.0;
  double got = 0.0;
  double rel_error = 0.0;
  double tolerance = 0.0;
  double wall_s = 0.0;
  bool pass = false;
  // Informational: a comparison with data that is not an oracle (an experiment the model is
  // not calibrated to, say). Printed as INFO with its relative difference and no tolerance;
  // it fails only when the value is not finite (a run that produced nothing).
  bool informational = false;
  RowKind kind = RowKind::kOracle;
  std::string basis;  // a criterion's source, what a bound bounds (may be empty otherwise)
  // The error estimate of an oracle row's quantity that its tolerance derives from (relative,
  // as rel_error); NaN when the row does not state one.
  double estimate = NAN;
};

// Tolerance over error estimate of the rows that state one (MakeEstimatedRow): a margin for the
// estimate's own uncertainty. With it a row fails when its error exceeds 3 x its estimate, so
// no passing row's estimate is more than 3 times below its error, and no tolerance is more
// than 3 times its estimate.
constexpr double kEstimateMargin = 3.0;

// An oracle row with a tolerance and no error estimate: for a computation that failed (NaN);
// `stitchsim verify` fails a passing one (RequireEstimates).
CheckRow MakeRow(const std::string& case_name, const std::string& quantity, double expected,
                 double got, double tolerance, double wall_s, double scale = 0.0);

// An oracle row whose tolerance is kEstimateMargin x the error estimate of its quantity
// (relative, as rel_error; see MakeRow for scale), which the row keeps.
CheckRow MakeEstimatedRow(const std::string& case_name, const std::string& quantity,
                          double expected, double got, double estimate, double wall_s,
                          double scale = 0.0);

// An oracle row against a printed (cited) value: its error estimate is the printing's rounding,
// half a unit of the last printed digit (`unit`, in the value's unit), a strict bound, so the
// tolerance is that estimate with no margin (plus 1e-12 relative for the computation's own
// round-off).
CheckRow MakePrintedValueRow(const std::string& case_name, const std::string& quantity,
                             double printed, double got, double unit, double wall_s);

// An oracle row whose error has a computed strict bound (one step's increment of a sampled
// quantity, a solver's stopping tolerance, a printed value's rounding): the estimate is that
// bound, relative as rel_error, and the tolerance equals it (no margin: the error cannot exceed
// it). Fails when the bound is not finite or not positive.
CheckRow MakeBoundedErrorRow(const std::string& case_name, const std::string& quantity,
                             double expected, double got, double bound, double wall_s,
                             double scale = 0.0);

// An oracle row for an exact quantity (a count, a status): it must equal expected; estimate 0,
// tolerance 0.
CheckRow MakeExactRow(const std::string& case_name, const std::string& quantity, double expected,
                      double got, double wall_s);

// The round-off estimate of a relative quantity that is exactly zero in exact arithmetic and is
// formed from `terms` rounded operations on numbers `amplification` times its own scale (a
// difference of positions 100 times larger than the displacement, say): terms x amplification
// x the double's epsilon.
double RoundoffEstimate(double terms, double amplification = 1.0);

// A bound row: as MakeRow, of kind kBound; basis says what it bounds.
CheckRow MakeBoundRow(const std::string& case_name, const std::string& quantity, double expected,
                      double got, double tolerance, double wall_s, const std::string& basis,
                      double scale = 0.0);

// A criterion row: passes when |got| <= limit (expected 0, rel_error |got|, tolerance limit).
// Throws std::invalid_argument when source (who sets the limit) is empty.
CheckRow MakeCriterionRow(const std::string& case_name, const std::string& quantity, double got,
                          double limit, const std::string& source, double wall_s);

// A row that passes when got >= minimum (an observed convergence order, say); rel_error is
// reported as (minimum - got) / |minimum| clipped at 0. kind kBound or kCriterion (basis: what
// it bounds, or the criterion's source, which must not be empty); std::invalid_argument
// otherwise.
CheckRow MakeAtLeastRow(const std::string& case_name, const std::string& quantity, double minimum,
                        double got, double wall_s, RowKind kind, const std::string& basis);

// An informational row (see CheckRow::informational).
CheckRow MakeInfoRow(const std::string& case_name, const std::string& quantity, double reference,
                     double got, double wall_s);

// Fails every passing oracle row that states no error estimate (a tolerance must rest on one;
// MakeRow's rows are for computations that failed), marking its quantity
// " [oracle without an error estimate]". Returns how many it failed.
int RequireEstimates(std::vector<CheckRow>& rows);

// The table `stitchsim verify` prints, one line per row with its kind, ending with the counts
// (passed, failed, of each kind, and the oracle rows that state an error estimate), and its JSON
// form (an array of objects with keys case, quantity, expected, got, rel_error, tolerance, pass,
// informational, kind, basis, estimate, wall_s).
std::string FormatTable(const std::vector<CheckRow>& rows);
std::string RowsToJson(const std::vector<CheckRow>& rows);

}  // namespace stitchsim

#endif  // STITCHSIM_VERIFICATION_CHECK_H_
