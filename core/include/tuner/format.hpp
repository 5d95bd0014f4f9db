#pragma once
// Numbers in text: parsing that refuses what is not a number, printing that round-trips.
#include <string>
#include <string_view>
#include <vector>

#include "tuner/export.hpp"

namespace tuner {

// Shortest text that reads back as the same double ("0.1", "1e-06", "nan", "inf").
TUNER_CORE_EXPORT std::string format_number(double value);

// Full precision for data files (17 significant digits).
TUNER_CORE_EXPORT std::string format_exact(double value);

// Parses a whole string as a finite double; throws UsageError "<where>: '<text>' is not a
// number" (or "is not finite") otherwise.
TUNER_CORE_EXPORT double parse_number(std::string_view text, const std::string& where);

// Comma-separated finite numbers ("1,-2.5,3e-1"); empty items are refused.
TUNER_CORE_EXPORT std::vector<double> parse_number_list(std::string_view text,
                                                        const std::string& where);

// Splits "key=value" (throws UsageError if there is no '=' or the key is empty).
TUNER_CORE_EXPORT std::pair<std::string, std::string> split_assignment(std::string_view text,
                                                                       const std::string& where);

}  // namespace tuner
