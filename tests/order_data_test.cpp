// Measured order data: every malformed file is refused at its file, line and column, naming the
// column, before any fit starts.
#include "torsion/order_data.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "test_models.hpp"

namespace torsion {
namespace {

struct Case {
  const char* name;
  const char* text;
  const char* error;  // the start of the message after the path: "line:col: column: …"
};

const Case kCases[] = {
    {"MissingColumn", "speed_rpm,signal,order\n1000,g.torque,3\n",
     "1:1: missing column 'amplitude'"},
    {"UnknownColumn", "speed_rpm,signal,order,amplitude,sigms\n",
     "1:34: unknown column 'sigms' (did you mean 'sigma'?)"},
    {"ColumnTwice", "speed_rpm,signal,order,amplitude,order\n", "1:34: column 'order' appears"},
    {"UnknownSignal", "speed_rpm,signal,order,amplitude\n1000,g.torq,3,12\n",
     "2:6: signal: unknown signal 'g.torq' (did you mean 'g.torque'?)"},
    {"NotANumber", "speed_rpm,signal,order,amplitude\n1000,g.torque,3,12x\n",
     "2:17: amplitude: '12x' is not a finite number"},
    {"NaN", "speed_rpm, signal, order, amplitude\n1000, g.torque, 3, nan\n",
     "2:20: amplitude: 'nan' is not a finite number"},
    {"Empty", "", " the data file is empty"},
    {"OnlyComments", "# measured on the bench\n\n", " the data file is empty"},
    {"HeaderOnly", "speed_rpm,signal,order,amplitude\n", "1:1: the data file has no rows"},
    {"DuplicateRow",
     "speed_rpm,signal,order,amplitude\n1000,g.torque,3,12\n1010,g.torque,3,13\n"
     "1000,g.torque,3,14\n",
     "4:1: a second row for g.torque order 3 at 1000 rpm (the first: line 2"},
    {"OrderNotExcited", "speed_rpm,signal,order,amplitude\n1000,g.torque,4.5,12\n",
     "2:15: order: no torque of the model excites order 4.5 (its orders: 3)"},
    {"SpeedOutsideTheModel", "speed_rpm,signal,order,amplitude\n50,g.torque,3,12\n",
     "2:1: speed_rpm: 50 rpm lies outside the model's speeds (600 to 2000 rpm)"},
    {"NegativeAmplitude", "speed_rpm,signal,order,amplitude\n1000,g.torque,3,-1\n",
     "2:17: amplitude: an amplitude is >= 0"},
    {"SigmaNotPositive", "speed_rpm,signal,order,amplitude,sigma\n1000,g.torque,3,12,0\n",
     "2:20: sigma: a standard deviation is > 0"},
    {"MissingCell", "speed_rpm,signal,order,amplitude\n1000,g.torque,3\n",
     "2:1: 3 cells where the header has 4"},
    // A spreadsheet's byte order mark is read past, and its columns are the editor's.
    {"ByteOrderMarkThenAnUnknownColumn", "\xEF\xBB\xBFspeed_rpm,signal,order,amplitud\n",
     "1:24: unknown column 'amplitud' (did you mean 'amplitude'?)"},
};

class OrderData : public ::testing::TestWithParam<Case> {};

std::string Write(const std::string& text, const std::string& name) {
  const std::string path = ::testing::TempDir() + name + ".csv";
  std::ofstream(path) << text;
  return path;
}

TEST_P(OrderData, AMalformedFileIsRefusedAtItsPlace) {
  const auto model = testing::ShippedModel("psptsTMF");
  const std::string path = Write(GetParam().text, GetParam().name);
  try {
    ReadOrderData(path, *model, model->NominalParameters());
    FAIL() << "accepted";
  } catch (const ModelError& e) {
    const std::string expected = path + ":" + GetParam().error;
    const std::string what = e.what();
    EXPECT_EQ(what.substr(0, expected.size()), expected) << what;
  }
  std::remove(path.c_str());
}

INSTANTIATE_TEST_SUITE_P(Cases, OrderData, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(OrderDataRows, AWellFormedFileIsReadAndARowOfAnEarlierFileIsADuplicate) {
  const auto model = testing::ShippedModel("psptsTMF");
  const std::string a = Write(
      "\xEF\xBB\xBF# bench run 3\nsigma, order, speed_rpm, signal, amplitude, phase\n"
      "0.5, 3, 1000, g.torque, 120.5, -1.25\n0.5, 3, 1200, ps.torque, 80,\n",
      "good");
  const auto points = ReadOrderData(a, *model, model->NominalParameters());
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].speed_rpm, 1000);
  EXPECT_EQ(points[0].signal, model->FindSignal("g.torque"));
  EXPECT_EQ(points[0].amplitude, 120.5);
  EXPECT_TRUE(points[0].has_phase && points[0].has_sigma);
  EXPECT_EQ(points[0].phase, -1.25);
  EXPECT_FALSE(points[1].has_phase);  // an empty phase cell: amplitude only
  EXPECT_EQ(points[1].mark.line, 4);
  const std::string b =
      Write("speed_rpm,signal,order,amplitude,sigma\n1000,g.torque,3,121,0.5\n", "again");
  try {
    ReadOrderData(b, *model, model->NominalParameters(), points);
    FAIL() << "accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(b +
                                         ":2:1: a second row for g.torque order 3 at 1000 "
                                         "rpm (the first: line 3 of " +
                                         a + ")"),
              std::string::npos)
        << e.what();
  }
  std::remove(a.c_str()), std::remove(b.c_str());
}

}  // namespace
}  // namespace torsion
