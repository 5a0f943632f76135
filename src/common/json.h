// JSON text for the few files hrisim writes as JSON (reproduction.json, the results browser's
// data): a string literal with every character JSON and JavaScript must escape escaped.
#pragma once

#include <string>

namespace hrisim {

// "s" with " \ and control characters escaped. `<` becomes \u003c, so the literal can sit in
// an HTML <script> element without closing it.
std::string JsonString(const std::string& s);

// A finite number in the shortest form that reads back the same ("null" for NaN and ±inf).
std::string JsonNumber(double v);

}  // namespace hrisim
