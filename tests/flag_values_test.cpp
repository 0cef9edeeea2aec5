// Every numeric flag of the three programs reads its value as a model file reads a number: a
// finite decimal. NaN, infinities, hexadecimal, overflow and text are refused at parse time
// with exit 2 and the flag named, before any model is read; a good value passes the flag.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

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
  const std::string sim = TORSION_SIM, opt = TORSION_OPT, gsa = TORSION_GSA;
  return {{sim, "--time", "1000"},     {sim, "--end", "2"},
          {sim, "--step", "1e-3"},     {sim, "--speed", "1200"},
          {sim, "--duration", "5"},    {sim, "--tolerance", "1e-9"},
          {opt, "--time-rpm", "1200"}, {opt, "--checkpoint-every", "0.5"},
          {gsa, "--cov", "0.1"},       {gsa, "--tolerance", "1e-8"}};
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

TEST(FlagValues, SetValuesFollowTheSameRule) {
  const std::string model = std::string(TORSION_MODELS_DIR) + "/DMF.yaml";
  for (const std::string value : {"nan", "inf", "0x10", "1e999", "2.3abc"}) {
    const auto run = RunCommand(std::string(TORSION_SIM) + " " + model + " --set J_p=" + value);
    EXPECT_EQ(run.status, 2) << value;
    EXPECT_THAT(run.err, HasSubstr("--set J_p: expected a finite number, found '" + value + "'"));
  }
}

}  // namespace
