// Every numeric flag of the four programs reads its value as a model file reads a number: a
// finite decimal. NaN, infinities, hexadecimal, overflow and text are refused at parse time
// with exit 2 and the flag named, before any model is read; a good value passes the flag.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "run_command.hpp"

namespace {

using ::testing::HasSubstr;
using torsion::testing::RunCommand;

struct Flag {
  std::string program, flag, good;
};

std::vector<Flag> NumericFlags() {
  const std::string sim = TORSION_SIM, opt = TORSION_OPT, gsa = TORSION_GSA, fit = TORSION_FIT;
  return {{sim, "--time", "1000"},     {sim, "--end", "2"},
          {sim, "--step", "1e-3"},     {sim, "--speed", "1200"},
          {sim, "--duration", "5"},    {sim, "--tolerance", "1e-9"},
          {opt, "--time-rpm", "1200"}, {opt, "--checkpoint-every", "0.5"},
          {gsa, "--cov", "0.1"},       {gsa, "--tolerance", "1e-8"},
          {fit, "--time", "1000"},     {fit, "--starts", "4"}};
}

const std::vector<std::string> kBadValues = {"nan",  "NaN",   "-nan", "inf",   "-inf",
                                             "0x10", "1e999", "abc",  "1.5.2", "''"};

TEST(FlagValues, NonFiniteOrNonDecimalValuesAreRefusedNamingTheFlag) {
  for (const Flag& f : NumericFlags()) {
    for (const std::string& value : kBadValues) {
      const auto run = RunCommand(f.program + " " + f.flag + " " + value);
      EXPECT_EQ(run.status, 2) << f.flag << " " << value;
      EXPECT_THAT(run.err, HasSubstr(f.flag)) << f.flag << " " << value;
      EXPECT_THAT(run.err, HasSubstr("expected a finite number")) << f.flag << " " << value;
    }
  }
}

TEST(FlagValues, AGoodValuePassesTheFlag) {
  // Without a model the run still stops (exit 2), but at the missing model, not at the value.
  for (const Flag& f : NumericFlags()) {
    const auto run = RunCommand(f.program + " " + f.flag + " " + f.good);
    EXPECT_EQ(run.status, 2) << f.flag;
    EXPECT_THAT(run.err, ::testing::Not(HasSubstr("expected a finite number"))) << f.flag;
    EXPECT_THAT(run.err, HasSubstr("MODEL")) << f.flag << ": " << run.err;
  }
}

// Generated values, from a fixed seed: NaN and infinities in several spellings, negative,
// zero, tiny and huge numbers, integers and fractions, hexadecimal, empty and non-numeric text.
std::vector<std::string> GeneratedValues(int count) {
  std::mt19937_64 random(20261223);
  const std::vector<std::string> special = {"nan",   "-inf", "+inf",   "Infinity", "",
                                            " ",     "-",    "1e",     "0x1p3",    "1,5",
                                            "1_000", "٣",    "1e-400", "-0",       "+7"};
  std::vector<std::string> values = special;
  std::uniform_int_distribution<int> exponent(-330, 330), kind(0, 3);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  while (static_cast<int>(values.size()) < count) {
    const double x = mantissa(random) * std::pow(10.0, exponent(random) / 10.0);
    switch (kind(random)) {
      case 0: values.push_back(std::to_string(static_cast<long long>(x))); break;  // integer
      case 1: values.push_back(std::to_string(x)); break;                          // fixed
      case 2: {
        char text[64];
        std::snprintf(text, sizeof text, "%.17g", x);  // scientific when large or small
        values.push_back(text);
        break;
      }
      default: values.push_back(std::to_string(static_cast<int>(x)) + "abc");  // trailing text
    }
  }
  return values;
}

// A flag's domain as its declaration states it (NaN bounds: only finiteness is checked at the
// flag, the rest once the model is read).
struct Domain {
  std::string program, flag;
  double low, high;
  bool integer;
};

std::vector<Domain> Domains() {
  const std::string sim = TORSION_SIM, opt = TORSION_OPT, gsa = TORSION_GSA, fit = TORSION_FIT;
  const double any = std::numeric_limits<double>::quiet_NaN();
  return {{sim, "--time", 1e-3, 1e5, false},      {sim, "--end", 1e-6, 1e4, false},
          {sim, "--step", 1e-7, 10, false},       {sim, "--speed", 1e-3, 1e5, false},
          {sim, "--duration", any, any, false},   {sim, "--tolerance", any, any, false},
          {opt, "--time-rpm", 1, 1e5, false},     {opt, "--checkpoint-every", 0, 86400, false},
          {opt, "--population", 4, 1e5, true},    {opt, "--generations", 0, 1e6, true},
          {opt, "--seed", 0, 2147483647.0, true}, {gsa, "--cov", 0, 1, false},
          {gsa, "--points", 1, 64, true},         {gsa, "--samples", 16, 4194304, true},
          {gsa, "--bootstrap", 0, 1e5, true},     {gsa, "--tolerance", any, any, false},
          {fit, "--time", 1e-3, 1e6, false},      {fit, "--starts", 1, 1e4, true},
          {fit, "--max-iterations", 1, 1e5, true}};
}

// How many values: 60, or TORSION_GENERATED_FLAG_VALUES (CI's sanitizer build sets 16: there
// each of the 19 flags' runs costs a quarter of a second, 101 s for 20 values).
int GeneratedCount() {
  const char* given = std::getenv("TORSION_GENERATED_FLAG_VALUES");
  return given ? std::max(16, std::atoi(given)) : 60;
}

// Property: whatever the value, the program ends with exit 2 (no model given) and no crash:
// refused at the flag, named, or let through to the missing MODEL — and only a finite decimal
// inside the flag's domain (a whole number for counts) is let through.
TEST(FlagValues, GeneratedValuesAreRefusedAtTheFlagOrAreInItsDomain) {
  const std::vector<std::string> values = GeneratedValues(GeneratedCount());
  int refused = 0, passed = 0;
  for (const Domain& d : Domains()) {
    for (const std::string& value : values) {
      const auto run = RunCommand(d.program + " " + d.flag + "='" + value + "'");
      ASSERT_EQ(run.status, 2) << d.flag << "=" << value << ": " << run.err;
      const bool at_flag = run.err.find(d.flag) != std::string::npos;
      EXPECT_TRUE(at_flag || run.err.find("MODEL") != std::string::npos)
          << d.flag << "=" << value << ": " << run.err;
      if (at_flag) {
        ++refused;
        continue;
      }
      ++passed;
      char* end = nullptr;
      const double x = std::strtod(value.c_str(), &end);
      EXPECT_TRUE(!value.empty() && *end == '\0' && std::isfinite(x)) << d.flag << "=" << value;
      if (!std::isnan(d.low)) EXPECT_TRUE(x >= d.low && x <= d.high) << d.flag << "=" << value;
      if (d.integer) EXPECT_EQ(x, std::floor(x)) << d.flag << "=" << value;
    }
  }
  std::cout << "[ generated flag values ] " << refused << " refused at the flag, " << passed
            << " in the domain\n";
  EXPECT_GT(refused, 0);
  EXPECT_GT(passed, 0);
}

TEST(FlagValues, SetValuesFollowTheSameRule) {
  const std::string model = std::string(TORSION_MODELS_DIR) + "/DMF.yaml";
  for (const std::string value : {"nan", "inf", "0x10", "1e999", "2.3abc"}) {
    const auto run = RunCommand(std::string(TORSION_SIM) + " " + model + " --set J_p=" + value);
    EXPECT_EQ(run.status, 2) << value;
    EXPECT_THAT(run.err, HasSubstr("--set J_p: expected a finite number, found '" + value + "'"));
  }
}

}  // namespace
