// Numbers from the command line: what is accepted and what is refused, with its source.
#include "tuner/format.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tuner/error.hpp"

namespace tuner {
namespace {

TEST(Format, ParsesFiniteNumbersWholly) {
  EXPECT_DOUBLE_EQ(parse_number("1e308", "--x"), 1e308);
  EXPECT_DOUBLE_EQ(parse_number("+2.5", "--x"), 2.5);
  EXPECT_TRUE(std::signbit(parse_number("-0", "--x")));
  for (const char* bad : {"", "abc", "1.5x", "0x10", "1e309", "nan", "inf", "-inf", " 1", "1 "})
    EXPECT_THROW(parse_number(bad, "--x"), UsageError) << bad;
}

TEST(Format, ErrorsNameTheValueAndItsSource) {
  try {
    parse_number("1e309", "--dt");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "--dt: '1e309' is not a finite number");
  }
}

TEST(Format, ListsRefuseEmptyItems) {
  EXPECT_EQ(parse_number_list("-1,2.5,3e-1", "--gains"), (std::vector<double>{-1, 2.5, 0.3}));
  EXPECT_THROW(parse_number_list("1,,2", "--gains"), UsageError);
  EXPECT_THROW(parse_number_list("1,2,", "--gains"), UsageError);
}

TEST(Format, ExactFormattingRoundTrips) {
  for (double v : {0.1, 1.0 / 3.0, -2.5e-300, 9.9990000000000006})
    EXPECT_EQ(parse_number(format_exact(v), "x"), v);
}

}  // namespace
}  // namespace tuner
