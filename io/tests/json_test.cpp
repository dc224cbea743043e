// io::json_text: every JSON file's layout, escapes, numbers and non-finite values.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

#include "strapbench/io/json.hpp"

namespace strapbench::io {
namespace {

std::uint64_t bits(double x) {
  return std::bit_cast<std::uint64_t>(x);
}

TEST(JsonText, NonFiniteIsNullWithItsReasonAndTheTextParses) {
  const double inf = std::numeric_limits<double>::infinity();
  Json j;
  j["a"] = 1.5;
  j["b"] = inf;
  j["c"] = -inf;
  j["d"] = std::nan("");
  j["e"] = Json::array({1.0, Json::array({2.0, std::nan("")}), inf});
  j["f"] = "x";
  const Json back = Json::parse(json_text(j));
  EXPECT_TRUE(back["b"].is_null());
  EXPECT_EQ(back["b_null_reason"], "non-finite (inf)");
  EXPECT_EQ(back["c_null_reason"], "non-finite (-inf)");
  EXPECT_EQ(back["d_null_reason"], "non-finite (nan)");
  EXPECT_TRUE(back["e"][1][1].is_null());
  EXPECT_EQ(back["e_null_reason"], "non-finite (nan) at [1][1], 2 of 4 values");
  EXPECT_FALSE(back.contains("a_null_reason"));
  EXPECT_FALSE(back.contains("f_null_reason"));
  // The reason follows its member; every other member keeps its place.
  std::vector<std::string> keys;
  for (auto it = back.begin(); it != back.end(); ++it)
    keys.push_back(it.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"a", "b", "b_null_reason", "c", "c_null_reason", "d",
                                            "d_null_reason", "e", "e_null_reason", "f"}));
}

TEST(JsonText, StringsWithQuotesBackslashesAndControlCharactersReadBackUnchanged) {
  const std::string cpu = "Intel(R) \"Xeon\" C:\\cpu\t\x01\x1f\n end \xc3\xa9";
  Json j;
  j[cpu] = cpu;
  const std::string text = json_text(j);
  EXPECT_EQ(text.find('\t'), std::string::npos) << text;  // control characters escaped, not raw
  EXPECT_NE(text.find("\\u0001"), std::string::npos) << text;
  const Json back = Json::parse(text);
  EXPECT_EQ(back[cpu].get<std::string>(), cpu);
}

TEST(JsonText, InvalidUtf8IsReplacedNotThrown) {
  Json j;
  j["s"] = std::string(
      "a\xff"
      "b");
  const Json back = Json::parse(json_text(j));
  EXPECT_EQ(back["s"].get<std::string>(),
            "a\xef\xbf\xbd"
            "b");
}

TEST(JsonText, NumbersRoundTripBitExactly) {
  const double values[] = {0.1 + 0.2,
                           1e-310,
                           4.9406564584124654e-324,
                           1e308,
                           -0.0,
                           100.0,
                           -3.0,
                           9007199254740991.0,
                           9007199254740992.0,
                           1e20,
                           1.0 / 3.0,
                           std::numeric_limits<double>::max(),
                           2.2250738585072014e-308};
  Json j = Json::array();
  for (double x : values)
    j.push_back(x);
  const Json back = Json::parse(json_text(j));
  ASSERT_EQ(back.size(), std::size(values));
  for (std::size_t i = 0; i < back.size(); ++i)
    EXPECT_EQ(bits(back[i].get<double>()), bits(values[i])) << i << ": " << json_text(j);
}

TEST(JsonText, TheTextsOf17DigitFilesReadAsTheSameDoubles) {
  // Files written before (%.17g) read back as the doubles that the shortest text gives.
  for (const double x : {0.1 + 0.2, 1e-310, 1.2955866436981043e-07, 4.4408920985006262e-13, 1.0 / 3.0}) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", x);
    EXPECT_EQ(bits(Json::parse(b).get<double>()), bits(x)) << b;
    EXPECT_EQ(bits(Json::parse(json_text(Json(x))).get<double>()), bits(x));
  }
}

TEST(JsonText, IntegersAsIntegersAndTheShortestTextOtherwise) {
  const Json j = {{"v", {100.0, -3.0, 0.0, 0.1, -0.0, 1e20, 1e-310, 0.1 + 0.2}}};
  EXPECT_EQ(json_text(j), "{\n  \"v\": [100, -3, 0, 0.1, -0.0, 1e+20, 1e-310, 0.30000000000000004]\n}\n");
}

TEST(JsonText, LayoutOneMemberALineDownToExpand) {
  Json row;
  row["kernel"] = "seed";
  row["v"] = Json::array({1, 2});
  Json j;
  j["format"] = "f";
  j["rows"] = Json::array({row, row});
  j["pair"] = {{"week", 2200}, {"sow", 0.0}};
  EXPECT_EQ(json_text(j, 2),
            "{\n  \"format\": \"f\",\n  \"rows\": [\n    {\"kernel\": \"seed\", \"v\": [1, 2]},\n"
            "    {\"kernel\": \"seed\", \"v\": [1, 2]}\n  ],\n  \"pair\": {\"week\": 2200, \"sow\": 0}\n}\n");
  EXPECT_EQ(json_text(j, 1),
            "{\n  \"format\": \"f\",\n  \"rows\": [{\"kernel\": \"seed\", \"v\": [1, 2]}, "
            "{\"kernel\": \"seed\", \"v\": [1, 2]}],\n  \"pair\": {\"week\": 2200, \"sow\": 0}\n}\n");
  EXPECT_EQ(json_text(Json::object()), "{}\n");
}

}  // namespace
}  // namespace strapbench::io
