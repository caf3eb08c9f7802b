// The verification report: the rows of `stitchsim verify`, case by case, as a generated page.
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "verification/check.h"
#include "verification/reports/reports.h"
#include "verification/suite.h"

namespace stitchsim::reports {

namespace {

// The cases --quick runs: the two first of the suite (seconds), enough to test that the page is
// made.
constexpr std::size_t kQuickCases = 2;

// A markdown table cell: '|' escaped, so that quantities such as max |s/oracle - 1| stay in
// their column.
std::string Cell(const std::string& text) {
  std::string s;
  for (char c : text) s += c == '|' ? std::string("\\|") : std::string(1, c);
  return s;
}

std::string Result(const CheckRow& r) {
  return !r.pass ? "**FAIL**" : r.informational ? "INFO" : "PASS";
}

// Counts of one case's (or the suite's) rows.
struct Tally {
  int rows = 0, failed = 0, oracle = 0, criterion = 0, bound = 0, info = 0;
  double wall_s = 0.0;
  void Add(const CheckRow& r) {
    ++rows;
    failed += !r.pass;
    oracle += r.kind == RowKind::kOracle;
    criterion += r.kind == RowKind::kCriterion;
    bound += r.kind == RowKind::kBound;
    info += r.kind == RowKind::kInfo;
    wall_s += r.wall_s;
  }
};

// The summary: the counts by kind, then one line per case with its counts.
std::string SummarySection(const std::vector<VerificationCase>& cases,
                           const std::map<std::string, Tally>& by_case, const Tally& all) {
  std::string s = "## Summary\n\n";
  s += std::to_string(all.rows) + " checks: " + std::to_string(all.rows - all.failed) +
       " passed, " + std::to_string(all.failed) +
       " failed. Kinds (what a tolerance rests on): " + std::to_string(all.oracle) +
       " oracle (derived from an error estimate of that quantity), " +
       std::to_string(all.criterion) + " criterion (a threshold a user or the thesis sets), " +
       std::to_string(all.bound) + " bound (a regression bound), " + std::to_string(all.info) +
       " info (no tolerance: data that is not an oracle; fails only when missing).\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const VerificationCase& c : cases) {
    const auto it = by_case.find(c.name);
    if (it == by_case.end()) continue;
    const Tally& t = it->second;
    rows.push_back({"[" + c.name + "](#" + c.name + ")", Cell(c.summary), std::to_string(t.rows),
                    std::to_string(t.oracle), std::to_string(t.criterion), std::to_string(t.bound),
                    std::to_string(t.info), t.failed ? "**" + std::to_string(t.failed) + "**" : "0",
                    Num(t.wall_s, 3)});
  }
  s += MdTable({"case", "what it checks", "rows", "oracle", "criterion", "bound", "info", "failed",
                "wall [s]"},
               rows);
  return s + "\n";
}

// One case: its rows with expected, got, error, tolerance, estimate, kind and result.
std::string CaseSection(const VerificationCase& c, const std::vector<CheckRow>& rows) {
  std::string s = "## " + c.name + "\n\n" + c.summary + "\n\n";
  std::vector<std::vector<std::string>> table;
  for (const CheckRow& r : rows) {
    if (r.case_name != c.name) continue;
    std::string kind = ToString(r.kind);
    if (!r.basis.empty()) kind += ": " + Cell(r.basis);
    table.push_back({Cell(r.quantity), Num(r.expected, 10), Num(r.got, 10), Num(r.rel_error, 3),
                     r.informational ? "" : Num(r.tolerance, 3),
                     std::isnan(r.estimate) ? "" : Num(r.estimate, 3), kind, Result(r)});
  }
  s += MdTable(
      {"quantity", "expected", "got", "rel. error", "tolerance", "estimate", "kind", "result"},
      table);
  return s + "\n";
}

}  // namespace

bool WriteVerificationReport(const ReportContext& ctx) {
  const Timer timer;
  const std::vector<VerificationCase>& suite = DefaultSuite();
  std::vector<std::string> only;
  if (ctx.quick)
    for (std::size_t i = 0; i < kQuickCases && i < suite.size(); ++i) only.push_back(suite[i].name);
  std::vector<CheckRow> rows = RunCases(
      only, [&ctx](const std::string& name) { ctx.Progress("verification: " + name); },
      [&ctx](const std::string& name, const std::string& what) {
        ctx.Progress("verification: " + name + " stopped: " + what);
      });
  RequireEstimates(rows);

  std::map<std::string, Tally> by_case;
  Tally all;
  for (const CheckRow& r : rows) {
    by_case[r.case_name].Add(r);
    all.Add(r);
  }
  std::string cases_line = "cases: ";
  if (ctx.quick) {
    cases_line += "the first " + std::to_string(only.size()) + " of the suite (--quick)";
  } else {
    cases_line += "all " + std::to_string(suite.size()) + " of the default suite";
  }
  std::string md = ReportHeader(
      ctx, "Verification",
      {cases_line + ", one after another (each row's wall time is its own)",
       "the same rows as `stitchsim verify` (its --json: verification.json beside this page); "
       "each case's source file, verification/cases/*.cc, states its scene, its oracle and why "
       "each tolerance is what it is"});
  md += SummarySection(suite, by_case, all);
  for (const VerificationCase& c : suite)
    if (by_case.count(c.name)) md += CaseSection(c, rows);
  md += "Report run time: " + Num(timer.Seconds(), 3) + " s.\n";
  WriteReportFile(ctx, "verification.json", RowsToJson(rows));
  WriteReportFile(ctx, "verification.md", md);
  return all.failed == 0;
}

}  // namespace stitchsim::reports
