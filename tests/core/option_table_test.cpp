// One table per options struct (tuner/option_table.hpp): parameters(), from_values and values
// read from it, one range check and one message.
#include "tuner/option_table.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tuner {
namespace {

struct Example {
  double mass = 2.5;
  double count = 3;
  double low = 0.2;
  double high = 0.8;
  static const OptionTable<Example>& table() {
    static const OptionTable<Example> t{
        {{"mass", &Example::mass, 0.0, 10.0, "kg", "a mass"},
         {"count", &Example::count, 1.0, 5.0, "", "a whole count", OptionKind::integer},
         {"low", &Example::low, 0.0, 1.0, "", "at most high"},
         {"high", &Example::high, 0.0, 1.0, "", "at least low", OptionKind::real,
          ParameterScale::log}},
        {{&Example::low, &Example::high}}};
    return t;
  }
};

TEST(OptionTable, ParametersComeFromTheTableWithTheMembersDefaults) {
  const ParameterList specs = Example::table().parameters();
  ASSERT_EQ(specs.size(), 4u);
  EXPECT_EQ(specs[0].name, "mass");
  EXPECT_EQ(specs[0].default_value, 2.5);
  EXPECT_EQ(specs[0].unit, "kg");
  EXPECT_EQ(specs[1].default_value, 3);
  EXPECT_EQ(specs[1].upper, 5.0);
  EXPECT_EQ(specs[3].scale, ParameterScale::log);
  EXPECT_EQ(specs[3].description, "at least low");
}

TEST(OptionTable, FromValuesAndValuesAreInverse) {
  const Example e = Example::table().from_values(std::vector<double>{1, 2, 0.3, 0.4});
  EXPECT_EQ(e.mass, 1);
  EXPECT_EQ(e.count, 2);
  EXPECT_EQ(e.high, 0.4);
  EXPECT_EQ(Example::table().values(e), (std::vector<double>{1, 2, 0.3, 0.4}));
}

TEST(OptionTable, OneCheckNamesTheOptionRangeWholeNumberAndOrder) {
  std::string why;
  EXPECT_TRUE(Example::table().is_valid(Example{}, &why)) << why;
  EXPECT_FALSE(Example::table().is_valid({.mass = 11}, &why));
  EXPECT_EQ(why, "mass = 11 is outside its range [0, 10] kg");
  EXPECT_FALSE(Example::table().is_valid({.count = 2.5}, &why));
  EXPECT_EQ(why, "count = 2.5 must be an integer");
  EXPECT_FALSE(Example::table().is_valid({.low = 0.9}, &why));
  EXPECT_EQ(why, "low must not exceed high (0.9 > 0.8)");
  EXPECT_FALSE(Example::table().is_valid({.mass = std::nan("")}, &why));
  EXPECT_THROW(Example::table().validate({.count = 0}, "example"), UsageError);
}

TEST(OptionTable, CheckedValuesRefuseAWrongCountWithTheNames) {
  try {
    Example::table().from_checked_values(std::vector<double>{1, 2}, "example");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "example: expected 4 values (mass, count, low, high), got 2");
  }
}

TEST(OptionTable, TheOneMessageAlsoServesThePlantRangeCheck) {
  const ParameterList specs = Example::table().parameters();
  try {
    check_in_range(specs, std::vector<double>{20, 3, 0.2, 0.8}, "--set mass=20");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "--set mass=20: mass = 20 is outside its range [0, 10] kg");
  }
}

}  // namespace
}  // namespace tuner
