#include "calibration/force_curve.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "core/base/error.h"

namespace stitchsim::calibration {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string Rows(int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += std::to_string(i) + "," + std::to_string(2 * i) + "\n";
  return s;
}

std::string ErrorOf(const std::string& path) {
  try {
    ReadForceCurve(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(ForceCurve, ReadsMillimetresCommentsAndExtraColumns) {
  const std::string p = Write("ok.csv",
                              "# source: test\n# seed 3\nforce_N,note,displacement_mm\n"
                              "0,a,0\n1.5,b,0.5\n3,c,1\n4.5,d,1.5\n6,e,2\n");
  const ForceCurve c = ReadForceCurve(p);
  ASSERT_EQ(c.displacement.size(), 5u);
  EXPECT_DOUBLE_EQ(c.displacement[1], 0.5e-3);
  EXPECT_DOUBLE_EQ(c.force[4], 6.0);
  ASSERT_EQ(c.comments.size(), 2u);
  EXPECT_EQ(c.comments[0], " source: test");
}

TEST(ForceCurve, MetresAndRoundTrip) {
  std::string rows;  // 0 .. 5 mm, in metres
  for (int k = 0; k < 6; ++k) rows += std::to_string(0.001 * k) + "," + std::to_string(k) + "\n";
  const ForceCurve c = ReadForceCurve(Write("m.csv", "displacement_m,force_N\n" + rows));
  EXPECT_DOUBLE_EQ(c.displacement[5], 0.005);
  const std::string out = ::testing::TempDir() + "/rt.csv";
  WriteForceCurve(out, c);
  const ForceCurve back = ReadForceCurve(out);
  ASSERT_EQ(back.displacement.size(), c.displacement.size());
  for (std::size_t i = 0; i < c.displacement.size(); ++i) {
    EXPECT_DOUBLE_EQ(back.displacement[i], c.displacement[i]);
    EXPECT_DOUBLE_EQ(back.force[i], c.force[i]);
  }
}

TEST(ForceCurve, ImplausibleValuesExtraFieldsAndBinaryBytesAreRefused) {
  EXPECT_THAT(ErrorOf(Write("far.csv", "displacement_mm,force_N\n0,0\n1e300,1\n")),
              AllOf(HasSubstr("far.csv:3"), HasSubstr("plausible range |d| <= 1 m")));
  EXPECT_THAT(ErrorOf(Write("big.csv", "displacement_mm,force_N\n0,0\n1,1e9\n")),
              HasSubstr("plausible range |F| <= 1e6 N"));
  EXPECT_THAT(ErrorOf(Write("extra.csv", "displacement_mm,force_N\n0,0,7\n")),
              HasSubstr("extra.csv:2: 3 fields, the header has 2"));
  const std::string bin = ErrorOf(Write("bin.csv", std::string("\x01\xff,\x80\n0,0\n")));
  EXPECT_THAT(bin, HasSubstr("\\x01\\xFF"));
  for (const unsigned char ch : bin) EXPECT_TRUE(ch >= 0x20 && ch < 0x7f) << bin;
  EXPECT_THAT(ErrorOf(::testing::TempDir()), HasSubstr("not a regular file"));
}

TEST(ForceCurve, MissingFile) {
  EXPECT_THAT(ErrorOf("/nonexistent/curve.csv"),
              AllOf(HasSubstr("/nonexistent/curve.csv"), HasSubstr("cannot open")));
}

TEST(ForceCurve, MisnamedColumnNamesWhatWasFoundAndWhatIsAllowed) {
  const std::string p = Write("bad_col.csv", "displacement_mm,force_kN\n" + Rows(6));
  EXPECT_THAT(ErrorOf(p), AllOf(HasSubstr("bad_col.csv:1"), HasSubstr("'force_kN'"),
                                HasSubstr("needed: 'force_N'")));
  const std::string q = Write("no_d.csv", "depth,force_N\n" + Rows(6));
  EXPECT_THAT(ErrorOf(q), AllOf(HasSubstr("'depth'"), HasSubstr("'displacement_mm'")));
}

TEST(ForceCurve, NotANumber) {
  const std::string p = Write("nan.csv", "displacement_mm,force_N\n0,0\n1,nan\n2,2\n3,3\n4,4\n");
  EXPECT_THAT(ErrorOf(p), AllOf(HasSubstr("nan.csv:3"), HasSubstr("column 'force_N'"),
                                HasSubstr("'nan' is not a finite number")));
  const std::string q = Write("txt.csv", "displacement_mm,force_N\n0,0\n1x,1\n2,2\n3,3\n4,4\n");
  EXPECT_THAT(ErrorOf(q), AllOf(HasSubstr("txt.csv:3"), HasSubstr("'displacement_mm'")));
  const std::string e = Write("empty.csv", "displacement_mm,force_N\n0,0\n1,\n2,2\n3,3\n4,4\n");
  EXPECT_THAT(ErrorOf(e), HasSubstr("empty.csv:3"));
}

TEST(ForceCurve, DisplacementMustIncrease) {
  const std::string p =
      Write("mono.csv", "displacement_mm,force_N\n0,0\n1,1\n3,2\n2,3\n4,4\n5,5\n");
  EXPECT_THAT(ErrorOf(p), AllOf(HasSubstr("mono.csv:5"), HasSubstr("value 2 does not increase"),
                                HasSubstr("has 3")));
  const std::string q = Write("same.csv", "displacement_mm,force_N\n0,0\n1,1\n1,2\n2,3\n4,4\n");
  EXPECT_THAT(ErrorOf(q), HasSubstr("same.csv:4"));
}

TEST(ForceCurve, TooFewPointsAndShortRows) {
  EXPECT_THAT(ErrorOf(Write("few.csv", "displacement_mm,force_N\n" + Rows(kMinPoints - 1))),
              AllOf(HasSubstr("4 data rows"), HasSubstr("at least 5")));
  EXPECT_THAT(ErrorOf(Write("short.csv", "displacement_mm,force_N\n0,0\n1\n")),
              AllOf(HasSubstr("short.csv:3"), HasSubstr("1 fields")));
  EXPECT_THAT(ErrorOf(Write("nothing.csv", "# only a comment\n")), HasSubstr("no header"));
}

}  // namespace
}  // namespace stitchsim::calibration
