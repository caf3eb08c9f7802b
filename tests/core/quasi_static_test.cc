#include "core/solver/quasi_static.h"

#include <gtest/gtest.h>

namespace stitchsim {
namespace {

TEST(QuasiStatic, ChecksPassBelowTheThesisLimitsAndWarnAbove) {
  RunResult r;
  r.ledger.internal = 1.0;
  r.ledger.external_work = 2.0;
  r.ledger.viscous = 0.1;               // VD/W = 5 %: pass (limit 10 %)
  r.ledger.contact = 0.08;              // contact/IE = 8 %: warn (limit 5 %)
  r.kinetic_over_internal_late = 0.06;  // warn (limit 5 %)
  const std::vector<QuasiStaticCheck> q = QuasiStaticChecks(r);
  ASSERT_EQ(q.size(), 3u);
  EXPECT_EQ(q[0].name, "KE/IE");
  EXPECT_FALSE(q[0].pass);
  EXPECT_EQ(q[1].name, "VD/W");
  EXPECT_TRUE(q[1].pass);
  EXPECT_DOUBLE_EQ(q[1].value, 0.05);
  EXPECT_EQ(q[2].name, "contact/IE");
  EXPECT_FALSE(q[2].pass);
}

TEST(QuasiStatic, NotApplicableChecksAreLeftOut) {
  RunResult r;  // nothing stored, no work: a free flight
  EXPECT_TRUE(QuasiStaticChecks(r).empty());
}

}  // namespace
}  // namespace stitchsim
