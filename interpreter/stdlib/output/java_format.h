// A subset of Java's String.format, as .printf needs it: %[index$][flags][width][.prec]
// with conversions s S b B c d o x X e E f g G h H n %. Arguments are Jason terms given as
// .printf gives them to Java: numbers as Double (so %d on a number is an error, as in
// Jason), true/false as Boolean, atoms and other terms as their text, strings raw, lists
// as Java lists ("[a, 1]"). Pure functions, thread-safe.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "terms/term.h"
#include "util/expected.h"

namespace teamd::stdlib {

// The formatted text, or an error naming the Java exception Jason would have thrown.
Expected<std::string> java_format(std::string_view format, std::span<const Term> args);

// Java's Double.toString (3.0, 0.1, 1.0E7), as %s shows a number.
std::string java_double_text(double value);

}  // namespace teamd::stdlib
