// JSON text for the few files hrisim writes as JSON (reproduction.json, the results browser's
// data): a string literal with every character JSON and JavaScript must escape escaped.
#pragma once

#include <string>

namespace hrisim {

// `s` with every byte that is not part of a well-formed UTF-8 sequence (RFC 3629: no overlong
// forms, surrogates or code points above U+10FFFF) replaced by U+FFFD, so a planner's raw
// bytes cannot make trials.csv or a JSON file unreadable to a UTF-8 reader.
std::string ValidUtf8(const std::string& s);

// "s" (as ValidUtf8) with " \ and control characters escaped. `<` becomes \u003c, so the literal can sit in
// an HTML <script> element without closing it.
std::string JsonString(const std::string& s);

// A finite number in the shortest form that reads back the same ("null" for NaN and ±inf).
std::string JsonNumber(double v);

}  // namespace hrisim
