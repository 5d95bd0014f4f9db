#pragma once
// A check for a plugin's option table (tuner/option_table.hpp): each row names a member of its
// own, so values(from_values(v)) gives back v for n different values (a row pointing at another
// row's member would lose one), and the list has a row per value.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tuner/option_table.hpp"

namespace tuner::testing {

template <class Options>
void expect_one_member_per_row(const OptionTable<Options>& table, const std::string& what) {
  std::vector<double> v(table.size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = 1.0 + static_cast<double>(i);
  EXPECT_EQ(table.values(table.from_values(v)), v) << what;
  EXPECT_EQ(table.parameters().size(), v.size()) << what;
}

}  // namespace tuner::testing
