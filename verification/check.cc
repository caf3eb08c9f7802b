#include "verification/check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "io/json.h"

namespace stitchsim {

const char* ToString(RowKind kind) {
  switch (kind) {
    case RowKind::kOracle:
      return "oracle";
    case RowKind::kCriterion:
      return "criterion";
    case RowKind::kBound:
      return "bound";
    case RowKind::kInfo:
      return "info";
  }
  return "?";
}

namespace {

// The row's identity and numbers; rel_error, pass and kind are the caller's.
CheckRow Row(const std::string& case_name, const std::string& quantity, double expected, double got,
             double tolerance, double wall_s) {
  CheckRow r;
  r.case_name = case_name;
  r.quantity = quantity;
  r.expected = expected;
  r.got = got;
  r.tolerance = tolerance;
  r.wall_s = wall_s;
  return r;
}

}  // namespace

CheckRow MakeRow(const std::string& case_name, const std::string& quantity, double expected,
                 double got, double tolerance, double wall_s, double scale) {
  CheckRow r = Row(case_name, quantity, expected, got, tolerance, wall_s);
  const double s = scale > 0.0 ? scale : std::abs(expected);
  r.rel_error = s > 0.0 ? std::abs(got - expected) / s : std::abs(got - expected);
  r.pass = std::isfinite(expected) && std::isfinite(got) && std::isfinite(r.rel_error) &&
           r.rel_error <= tolerance;
  return r;
}

CheckRow MakeEstimatedRow(const std::string& case_name, const std::string& quantity,
                          double expected, double got, double estimate, double wall_s,
                          double scale) {
  CheckRow r =
      MakeRow(case_name, quantity, expected, got, kEstimateMargin * estimate, wall_s, scale);
  r.estimate = estimate;
  r.pass = r.pass && std::isfinite(estimate) && estimate > 0.0;
  return r;
}

CheckRow MakePrintedValueRow(const std::string& case_name, const std::string& quantity,
                             double printed, double got, double unit, double wall_s) {
  CheckRow r = MakeBoundedErrorRow(case_name, quantity, printed, got,
                                   0.5 * unit / std::abs(printed) + 1e-12, wall_s);
  r.pass = r.pass && unit > 0.0;
  return r;
}

CheckRow MakeBoundedErrorRow(const std::string& case_name, const std::string& quantity,
                             double expected, double got, double bound, double wall_s,
                             double scale) {
  CheckRow r = MakeRow(case_name, quantity, expected, got, bound, wall_s, scale);
  r.estimate = bound;
  r.pass = r.pass && std::isfinite(bound) && bound > 0.0;
  return r;
}

CheckRow MakeExactRow(const std::string& case_name, const std::string& quantity, double expected,
                      double got, double wall_s) {
  CheckRow r = MakeRow(case_name, quantity, expected, got, 0.0, wall_s, 1.0);
  r.estimate = 0.0;
  r.pass = r.pass && got == expected;
  return r;
}

int RequireEstimates(std::vector<CheckRow>& rows) {
  int failed = 0;
  for (CheckRow& r : rows) {
    if (r.kind != RowKind::kOracle || r.informational || !r.pass || std::isfinite(r.estimate))
      continue;
    r.pass = false;
    r.quantity += " [oracle without an error estimate]";
    ++failed;
  }
  return failed;
}

double RoundoffEstimate(double terms, double amplification) {
  return terms * amplification * std::numeric_limits<double>::epsilon();
}

CheckRow MakeBoundRow(const std::string& case_name, const std::string& quantity, double expected,
                      double got, double tolerance, double wall_s, const std::string& basis,
                      double scale) {
  CheckRow r = MakeRow(case_name, quantity, expected, got, tolerance, wall_s, scale);
  r.kind = RowKind::kBound;
  r.basis = basis;
  return r;
}

CheckRow MakeCriterionRow(const std::string& case_name, const std::string& quantity, double got,
                          double limit, const std::string& source, double wall_s) {
  if (source.empty())
    throw std::invalid_argument("criterion row '" + quantity + "': no source for its limit");
  CheckRow r = MakeRow(case_name, quantity, 0.0, got, limit, wall_s, 1.0);
  r.kind = RowKind::kCriterion;
  r.basis = source;
  return r;
}

CheckRow MakeAtLeastRow(const std::string& case_name, const std::string& quantity, double minimum,
                        double got, double wall_s, RowKind kind, const std::string& basis) {
  if (kind != RowKind::kBound && kind != RowKind::kCriterion)
    throw std::invalid_argument("at-least row '" + quantity + "': kind must be bound or criterion");
  if (kind == RowKind::kCriterion && basis.empty())
    throw std::invalid_argument("criterion row '" + quantity + "': no source for its limit");
  CheckRow r = Row(case_name, quantity, minimum, got, 0.0, wall_s);
  r.rel_error = std::max(0.0, (minimum - got) / std::abs(minimum));
  r.pass = std::isfinite(got) && got >= minimum;
  r.kind = kind;
  r.basis = basis;
  return r;
}

CheckRow MakeInfoRow(const std::string& case_name, const std::string& quantity, double reference,
                     double got, double wall_s) {
  CheckRow r = Row(case_name, quantity, reference, got, NAN, wall_s);
  r.rel_error = std::abs(got - reference) / std::abs(reference);
  r.pass = std::isfinite(got);
  r.informational = true;
  r.kind = RowKind::kInfo;
  return r;
}

std::string FormatTable(const std::vector<CheckRow>& rows) {
  std::size_t wc = 4, wq = 8;
  for (const CheckRow& r : rows) {
    wc = std::max(wc, r.case_name.size());
    wq = std::max(wq, r.quantity.size());
  }
  std::string out;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%-*s  %-*s  %16s  %16s  %9s  %9s  %8s  %-9s  %s\n",
                static_cast<int>(wc), "case", static_cast<int>(wq), "quantity", "expected", "got",
                "rel_err", "tol", "wall_s", "kind", "result");
  out += buf;
  int failed = 0, info = 0;
  int kinds[4] = {0, 0, 0, 0};
  int estimated = 0;
  for (const CheckRow& r : rows) {
    info += r.informational ? 1 : 0;
    estimated += r.kind == RowKind::kOracle && std::isfinite(r.estimate) ? 1 : 0;
    ++kinds[static_cast<int>(r.kind)];
    std::snprintf(buf, sizeof buf, "%-*s  %-*s  %16.10g  %16.10g  %9.2e  %9.2e  %8.3f  %-9s  %s\n",
                  static_cast<int>(wc), r.case_name.c_str(), static_cast<int>(wq),
                  r.quantity.c_str(), r.expected, r.got, r.rel_error, r.tolerance, r.wall_s,
                  ToString(r.kind),
                  !r.pass           ? "FAIL"
                  : r.informational ? "INFO"
                                    : "PASS");
    out += buf;
    failed += r.pass ? 0 : 1;
  }
  std::snprintf(buf, sizeof buf, "%d checks: %d passed, %d failed", static_cast<int>(rows.size()),
                static_cast<int>(rows.size()) - failed, failed);
  out += buf;
  if (info > 0) {
    std::snprintf(buf, sizeof buf, " (%d of the passed informational: not oracles)", info);
    out += buf;
  }
  std::snprintf(buf, sizeof buf,
                "; kinds: %d oracle (%d with a stated error estimate), %d criterion, %d bound, %d "
                "info",
                kinds[static_cast<int>(RowKind::kOracle)], estimated,
                kinds[static_cast<int>(RowKind::kCriterion)],
                kinds[static_cast<int>(RowKind::kBound)], kinds[static_cast<int>(RowKind::kInfo)]);
  out += buf;
  out += "\n";
  return out;
}

std::string RowsToJson(const std::vector<CheckRow>& rows) {
  Json j = Json::array();
  for (const CheckRow& r : rows) {
    j.push_back({{"case", r.case_name},
                 {"quantity", r.quantity},
                 {"expected", r.expected},
                 {"got", r.got},
                 {"rel_error", r.rel_error},
                 {"tolerance", r.tolerance},
                 {"pass", r.pass},
                 {"informational", r.informational},
                 {"kind", ToString(r.kind)},
                 {"basis", r.basis},
                 {"estimate", r.estimate},
                 {"wall_s", r.wall_s}});
  }
  return DumpJson(j) + "\n";
}

}  // namespace stitchsim
