// The benchmarks' command line. They print tables rather than outputs, but take input like the
// apps do, so they keep the same policy (STYLE.md):
//   - bad input is one line, "<program>: <what> (usage: ...)", and exit 2;
//   - an unknown flag is bad input, not a size or a run on defaults;
//   - numbers are plain decimals (no spaces, '+', hexadecimal or "inf"), read whole, in range;
//   - --help prints the usage and exits 0.
// Run() wraps a benchmark's body: a common::InputError from a loader (a world, a scenario) is one
// line and exit 2, any other exception "internal error" and exit 3 (apps/common/app_main.h).
#pragma once

#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <functional>
#include <optional>
#include <string>

#include "common/errors.h"

namespace bench {

class Args {
 public:
  // `usage`: the synopsis after the program's name, e.g. "[--probes P] [SIZES...]".
  Args(const char* program, std::string usage) : program_(program), usage_(std::move(usage)) {}

  // --help or -h anywhere: the usage on stdout, exit 0.
  void HelpIfAsked(int argc, char** argv) const {
    for (int i = 1; i < argc; ++i) {
      if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
        std::printf("usage: %s %s\n", program_, usage_.c_str());
        std::exit(0);
      }
    }
  }

  [[noreturn]] void Fail(const std::string& what) const {
    std::fprintf(stderr, "%s: %s (usage: %s %s)\n", program_, what.c_str(), program_, usage_.c_str());
    std::exit(2);
  }

  // argv[i + 1] as `flag`'s value (i advanced), or Fail.
  const char* Value(int argc, char** argv, int* i) const {
    if (*i + 1 >= argc) Fail(std::string(argv[*i]) + ": needs a value");
    return argv[++*i];
  }

  // Whether `text` is written as a plain decimal number: digits, one leading '-', and for a
  // real number '.', 'e' and an exponent's sign (strtol and strtod would also take leading
  // spaces, '+', hexadecimal and "inf").
  static bool Plain(const char* text, bool real) {
    if (*text == '-') ++text;
    if (!std::isdigit(static_cast<unsigned char>(*text)) && !(real && *text == '.')) return false;
    for (const char* c = text; *c; ++c) {
      const bool ok = std::isdigit(static_cast<unsigned char>(*c)) ||
                      (real && (*c == '.' || *c == 'e' || *c == 'E' ||
                                ((*c == '-' || *c == '+') && (c[-1] == 'e' || c[-1] == 'E'))));
      if (!ok) return false;
    }
    return true;
  }

  // `text` as a whole number in [least, most], or Fail naming `name` and the text.
  long Whole(const std::string& name, const char* text, long least, long most) const {
    const std::optional<long> v = ParseWhole(text);
    if (!v || *v < least || *v > most) {
      Fail(name + " = '" + text + "': not a whole number in [" + std::to_string(least) + ", " + std::to_string(most) +
           "]");
    }
    return *v;
  }

  // `text` as an int whose range the caller checks (an Options struct's Validate).
  int Whole(const std::string& name, const char* text) const {
    const std::optional<long> v = ParseWhole(text);
    if (!v || *v < INT_MIN || *v > INT_MAX) Fail(name + " = '" + text + "': not a whole number");
    return static_cast<int>(*v);
  }

  // `text` as a finite real number whose range the caller checks.
  double Real(const std::string& name, const char* text) const {
    const std::optional<double> v = ParseReal(text);
    if (!v) Fail(name + " = '" + text + "': not a number");
    return *v;
  }

  // `text` as a finite real number in [least, most], or Fail.
  double Real(const std::string& name, const char* text, double least, double most) const {
    const std::optional<double> v = ParseReal(text);
    if (!v || *v < least || *v > most) {
      char range[96];
      std::snprintf(range, sizeof range, "[%g, %g]", least, most);
      Fail(name + " = '" + text + "': not a number in " + range);
    }
    return *v;
  }

  // An argument that is neither a known flag nor a positional value.
  [[noreturn]] void Unknown(const char* arg) const { Fail(std::string("unknown argument '") + arg + "'"); }

 private:
  // A plain decimal read whole, within long's range; nullopt otherwise.
  static std::optional<long> ParseWhole(const char* text) {
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(text, &end, 10);
    if (!Plain(text, false) || end == text || *end != '\0' || errno != 0) return std::nullopt;
    return v;
  }
  // A plain decimal read whole, finite; nullopt otherwise.
  static std::optional<double> ParseReal(const char* text) {
    char* end = nullptr;
    const double v = std::strtod(text, &end);
    if (!Plain(text, true) || end == text || *end != '\0' || !std::isfinite(v)) return std::nullopt;
    return v;
  }

  const char* program_;
  std::string usage_;
};

// Runs a benchmark's body with the apps' error policy.
inline int Run(const char* program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const common::InputError& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", program, e.what());
    return 3;
  }
}

}  // namespace bench
