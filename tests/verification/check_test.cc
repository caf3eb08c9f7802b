#include "verification/check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "io/json.h"

namespace stitchsim {
namespace {

TEST(Check, RelativeErrorAndTolerance) {
  const CheckRow r = MakeRow("c", "q", 100.0, 100.5, 1e-2, 0.0);
  EXPECT_DOUBLE_EQ(r.rel_error, 0.005);
  EXPECT_TRUE(r.pass);
  EXPECT_FALSE(MakeRow("c", "q", 100.0, 102.0, 1e-2, 0.0).pass);
}

TEST(Check, NanAndInfAlwaysFail) {
  EXPECT_FALSE(MakeRow("c", "q", 1.0, NAN, 1e9, 0.0).pass);
  EXPECT_FALSE(MakeRow("c", "q", INFINITY, 1.0, 1e9, 0.0).pass);
  EXPECT_FALSE(MakeAtLeastRow("c", "q", 1.9, NAN, 0.0, RowKind::kBound, "").pass);
}

TEST(Check, ZeroExpectedUsesTheGivenScale) {
  const CheckRow r = MakeRow("c", "balance", 0.0, 3e-7, 1e-6, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(r.rel_error, 3e-7);
  EXPECT_TRUE(r.pass);
}

TEST(Check, JsonHasTheDocumentedKeys) {
  const std::string j = RowsToJson({MakeRow("c", "q\"x", 1.0, 1.0, 0.1, 0.5)});
  for (const char* key :
       {"\"case\":", "\"quantity\":", "\"expected\":", "\"got\":", "\"rel_error\":",
        "\"tolerance\":", "\"pass\":true", "\"wall_s\":", "\"kind\":\"oracle\"", "\"basis\":"})
    EXPECT_NE(j.find(key), std::string::npos) << key;
  EXPECT_NE(j.find("q\\\"x"), std::string::npos);
}

TEST(Check, TableEndsWithTheCounts) {
  const std::string t =
      FormatTable({MakeRow("c", "q", 1.0, 1.0, 0.1, 0.0), MakeRow("c", "q2", 1.0, 2.0, 0.1, 0.0)});
  EXPECT_NE(t.find("2 checks: 1 passed, 1 failed"), std::string::npos);
  EXPECT_NE(t.find("FAIL"), std::string::npos);
}

// An informational row shows its difference, is labelled INFO, and fails only on no value.
TEST(Check, InformationalRowsAreLabelledAndFailOnlyWithoutAValue) {
  const CheckRow r = MakeInfoRow("c", "peak vs experiment", 60.0, 30.0, 0.0);
  EXPECT_TRUE(r.pass);
  EXPECT_TRUE(r.informational);
  EXPECT_DOUBLE_EQ(r.rel_error, 0.5);
  EXPECT_FALSE(MakeInfoRow("c", "q", 60.0, NAN, 0.0).pass);
  const std::string t = FormatTable({r, MakeRow("c", "q2", 1.0, 1.0, 0.1, 0.0)});
  EXPECT_NE(t.find("INFO"), std::string::npos);
  EXPECT_NE(t.find("2 checks: 2 passed, 0 failed (1 of the passed informational"),
            std::string::npos);
  EXPECT_NE(RowsToJson({r}).find("\"informational\":true"), std::string::npos);
}

// Every row says what its tolerance rests on: the kind is a column of the table and of the JSON,
// the table counts the kinds, and a criterion without a source is refused.
TEST(Check, RowsCarryTheirKind) {
  const CheckRow oracle = MakeRow("c", "q", 1.0, 1.0, 0.1, 0.0);
  const CheckRow bound = MakeBoundRow("c", "b", 1.0, 1.05, 0.1, 0.0, "a regression bound");
  const CheckRow crit = MakeCriterionRow("c", "KE/IE", 0.03, 0.05, "thesis: 5 %", 0.0);
  const CheckRow order = MakeAtLeastRow("c", "order", 1.9, 2.0, 0.0, RowKind::kBound, "order 2");
  const CheckRow info = MakeInfoRow("c", "i", 60.0, 30.0, 0.0);
  EXPECT_EQ(oracle.kind, RowKind::kOracle);
  EXPECT_EQ(bound.kind, RowKind::kBound);
  EXPECT_TRUE(bound.pass);
  EXPECT_EQ(crit.kind, RowKind::kCriterion);
  EXPECT_TRUE(crit.pass);
  EXPECT_FALSE(MakeCriterionRow("c", "KE/IE", 0.06, 0.05, "thesis: 5 %", 0.0).pass);
  EXPECT_FALSE(MakeCriterionRow("c", "KE/IE", NAN, 0.05, "thesis: 5 %", 0.0).pass);
  EXPECT_EQ(order.kind, RowKind::kBound);
  EXPECT_EQ(info.kind, RowKind::kInfo);
  EXPECT_THROW(MakeCriterionRow("c", "KE/IE", 0.03, 0.05, "", 0.0), std::invalid_argument);
  EXPECT_THROW(MakeAtLeastRow("c", "o", 1.0, 2.0, 0.0, RowKind::kCriterion, ""),
               std::invalid_argument);
  EXPECT_THROW(MakeAtLeastRow("c", "o", 1.0, 2.0, 0.0, RowKind::kOracle, "x"),
               std::invalid_argument);
  const std::string t = FormatTable({oracle, bound, crit, order, info});
  EXPECT_NE(t.find("criterion"), std::string::npos);
  EXPECT_NE(
      t.find("kinds: 1 oracle (0 with a stated error estimate), 1 criterion, 2 bound, 1 info"),
      std::string::npos);
  const std::string j = RowsToJson({crit});
  EXPECT_NE(j.find("\"kind\":\"criterion\""), std::string::npos);
  EXPECT_NE(j.find("\"basis\":\"thesis: 5 %\""), std::string::npos);
}

// A row that states its error estimate: tolerance kEstimateMargin x it, kept in the row and the
// JSON, counted under the table; no estimate (NaN or 0) fails.
TEST(Check, EstimatedRowsKeepTheirEstimate) {
  const CheckRow r = MakeEstimatedRow("c", "q", 1.0, 1.0 + 2e-6, 1e-6, 0.0);
  EXPECT_DOUBLE_EQ(r.tolerance, kEstimateMargin * 1e-6);
  EXPECT_DOUBLE_EQ(r.estimate, 1e-6);
  EXPECT_TRUE(r.pass);
  EXPECT_FALSE(MakeEstimatedRow("c", "q", 1.0, 1.0 + 4e-6, 1e-6, 0.0).pass);
  EXPECT_FALSE(MakeEstimatedRow("c", "q", 1.0, 1.0, NAN, 0.0).pass);
  EXPECT_FALSE(MakeEstimatedRow("c", "q", 1.0, 1.0, 0.0, 0.0).pass);
  EXPECT_EQ(Json::parse(RowsToJson({r}))[0]["estimate"].get<double>(), 1e-6) << RowsToJson({r});
  EXPECT_NE(RowsToJson({MakeRow("c", "q", 1.0, 1.0, 0.1, 0.0)}).find("\"estimate\":null"),
            std::string::npos);
  const std::string t = FormatTable({r, MakeRow("c", "q2", 1.0, 1.0, 0.1, 0.0)});
  EXPECT_NE(t.find("kinds: 2 oracle (1 with a stated error estimate)"), std::string::npos) << t;
}

TEST(Check, PrintedValueRowsAllowHalfTheLastDigit) {
  // 503.24 printed to 0.01: the true value lies within 503.235 .. 503.245.
  const CheckRow r = MakePrintedValueRow("c", "q", 503.24, 503.2449, 0.01, 0.0);
  EXPECT_TRUE(r.pass);
  EXPECT_NEAR(r.estimate, 0.005 / 503.24, 1e-12);
  EXPECT_DOUBLE_EQ(r.tolerance, r.estimate);
  EXPECT_EQ(r.kind, RowKind::kOracle);
  EXPECT_FALSE(MakePrintedValueRow("c", "q", 503.24, 503.2451, 0.01, 0.0).pass);
  EXPECT_FALSE(MakePrintedValueRow("c", "q", 503.24, 503.24, 0.0, 0.0).pass);
}

// A passing oracle row without an estimate fails; the other kinds, failed rows and rows with
// an estimate are left alone.
TEST(Check, OracleRowsMustStateAnEstimate) {
  std::vector<CheckRow> rows = {
      MakeRow("c", "bare", 1.0, 1.0, 0.1, 0.0),
      MakeRow("c", "failed", 1.0, NAN, 0.1, 0.0),
      MakeEstimatedRow("c", "estimated", 1.0, 1.0, 0.1, 0.0),
      MakeExactRow("c", "count", 2.0, 2.0, 0.0),
      MakeBoundRow("c", "bound", 1.0, 1.0, 0.1, 0.0, "what it bounds"),
      MakeInfoRow("c", "info", 1.0, 1.1, 0.0),
  };
  EXPECT_EQ(RequireEstimates(rows), 1);
  EXPECT_FALSE(rows[0].pass);
  EXPECT_NE(rows[0].quantity.find("without an error estimate"), std::string::npos);
  EXPECT_FALSE(rows[1].pass);
  for (std::size_t k = 2; k < rows.size(); ++k) EXPECT_TRUE(rows[k].pass) << rows[k].quantity;
}

// A strict bound is the estimate and the tolerance; an exact row allows no difference; the
// round-off estimate is terms x amplification x epsilon.
TEST(Check, BoundedErrorExactAndRoundoffRows) {
  const CheckRow b = MakeBoundedErrorRow("c", "q", 2.0, 2.0 + 2e-3, 1e-3, 0.0);
  EXPECT_TRUE(b.pass);
  EXPECT_DOUBLE_EQ(b.estimate, 1e-3);
  EXPECT_DOUBLE_EQ(b.tolerance, 1e-3);
  EXPECT_FALSE(MakeBoundedErrorRow("c", "q", 2.0, 2.0 + 2.1e-3, 1e-3, 0.0).pass);
  EXPECT_FALSE(MakeBoundedErrorRow("c", "q", 2.0, 2.0, 0.0, 0.0).pass);
  EXPECT_FALSE(MakeBoundedErrorRow("c", "q", 2.0, 2.0, NAN, 0.0).pass);
  const CheckRow e = MakeExactRow("c", "q", 7.0, 7.0, 0.0);
  EXPECT_TRUE(e.pass);
  EXPECT_EQ(e.estimate, 0.0);
  EXPECT_EQ(e.kind, RowKind::kOracle);
  EXPECT_FALSE(MakeExactRow("c", "q", 7.0, 7.0 + 1e-15, 0.0).pass);
  EXPECT_FALSE(MakeExactRow("c", "q", 7.0, NAN, 0.0).pass);
  EXPECT_DOUBLE_EQ(RoundoffEstimate(8.0, 10.0), 80.0 * std::numeric_limits<double>::epsilon());
}

}  // namespace
}  // namespace stitchsim
