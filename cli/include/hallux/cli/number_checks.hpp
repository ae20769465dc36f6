#pragma once
// CLI11 validators for numbers, shared by every program.  CLI11's own
// Range lets NaN through (every comparison with NaN is false) and nothing
// of CLI11's rejects inf; a NaN duration or timeout made loops that never
// end.  Each check parses the text itself and accepts only finite values.
//
//   app.add_option("--duration", d, "...")->check(hallux::cli::NonNegative);
//
// A check's message names the accepted set; CLI11 prefixes the option.

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

namespace hallux::cli {
namespace detail {

// The value of `text` when it is a whole finite number.
inline bool finite_number(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' && std::isfinite(value) && errno != ERANGE;
}

inline std::string text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

template <class Accept>
CLI::Validator number_check(Accept accept, const std::string& description) {
  return CLI::Validator(
      [accept, description](std::string& input) -> std::string {
        double v = 0.0;
        if (!finite_number(input, v)) return "'" + input + "' is not a finite number (needs " + description + ")";
        if (!accept(v)) return "'" + input + "' is not " + description;
        return {};
      },
      description);
}

}  // namespace detail

// Finite (no NaN, no inf).
inline const CLI::Validator Finite = detail::number_check([](double) { return true; }, "a finite number");
// Finite and > 0.
inline const CLI::Validator Positive = detail::number_check([](double v) { return v > 0.0; }, "a number > 0");
// Finite and >= 0.
inline const CLI::Validator NonNegative = detail::number_check([](double v) { return v >= 0.0; }, "a number >= 0");

// Finite and lo <= x <= hi.
inline CLI::Validator InRange(double lo, double hi) {
  return detail::number_check([lo, hi](double v) { return v >= lo && v <= hi; },
                              "a number in [" + detail::text(lo) + ", " + detail::text(hi) + "]");
}
// 0 (a documented "off" or "automatic"), or finite and lo <= x <= hi.
inline CLI::Validator ZeroOrInRange(double lo, double hi) {
  return detail::number_check([lo, hi](double v) { return v == 0.0 || (v >= lo && v <= hi); },
                              "0 or a number in [" + detail::text(lo) + ", " + detail::text(hi) + "]");
}
// A whole number lo <= n <= hi (for int options: CLI11 would wrap or reject
// 1e10 with its own words).
inline CLI::Validator WholeInRange(long long lo, long long hi) {
  return detail::number_check(
      [lo, hi](double v) { return v == std::floor(v) && v >= static_cast<double>(lo) && v <= static_cast<double>(hi); },
      "a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

// Parses the command line like CLI11_PARSE, but a bad command line exits
// with code 1 like every other bad input (CLI11's own codes are 100 and up);
// --help still exits 0.
#define HALLUX_CLI_PARSE(app, argc, argv) \
  try {                                   \
    (app).parse((argc), (argv));          \
  } catch (const CLI::ParseError& e) {    \
    return (app).exit(e) == 0 ? 0 : 1;    \
  }

}  // namespace hallux::cli
