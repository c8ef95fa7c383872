// Strict field parsing and formatting shared by both message profiles: decimal numbers as
// the robots print them, unsigned ids, space-separated tokens. Pure functions.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "wire/result.h"

namespace teamd::nxt {

// -?[0-9]{1,7}(\.[0-9]{1,6})? ; nothing else (no '+', exponent, spaces, "nan").
std::optional<double> parse_decimal(std::string_view text);
// [0-9]{1,10} and <= max.
std::optional<std::uint64_t> parse_unsigned(std::string_view text, std::uint64_t max = 0xFFFFFFFFu);
// Integral values print as integers ("20"), others with one decimal ("25.5").
std::string format_decimal(double value);

// Splits at single spaces; empty tokens (double or edge spaces) make it nullopt. At most
// `max_tokens` tokens: the last one keeps the rest of the text (spaces included).
std::optional<std::vector<std::string_view>> split_tokens(std::string_view text,
                                                          std::size_t max_tokens);

// The error both profiles give for a message they cannot read: the text quoted, why, and
// its bytes.
Error malformed_message(std::string_view text, std::string why);

// The LeJOS colour names (Color ids 0..12, as the 2012 robots printed them).
bool is_lejos_colour(std::string_view name);

}  // namespace teamd::nxt
