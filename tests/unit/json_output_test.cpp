// cli/json_output.hpp: every command's --format=json document, written as
// the hand-written fmt output wrote it, and cli/problems.hpp's objects.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "cli/json_output.hpp"
#include "cli/problems.hpp"

namespace hal::cli {
namespace {

TEST(JsonOutput, NumbersAsFmtWritesThem) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    Json doc = {{"whole", 175.0},  {"fraction", 0.1},     {"small", 1e-05},  {"big", 2.5e20},
                {"nan", nan},      {"inf", INFINITY},     {"count", 3},      {"negative", -2.0},
                {"nested", {1.0, 1.5, Json{{"x", 40.0}}}}, {"zero", -0.0}};
    // fmt::format("{}", v) for each: 175, 0.1, 1e-05, 2.5e+20, (no NaN in JSON: null), 3, -2;
    // -0.0 is 0 (fmt wrote -0)
    EXPECT_EQ(json_text(doc),
              "{\"whole\":175,\"fraction\":0.1,\"small\":1e-05,\"big\":2.5e+20,\"nan\":null,\"inf\":null,\"count\":3,"
              "\"negative\":-2,\"nested\":[1,1.5,{\"x\":40}],\"zero\":0}\n");
}

TEST(JsonOutput, RatesKeepTheirDigits) {
    // a BVH's frame time 0.0083333 s gives a rate that is not whole: all its digits, as fmt's "{}" wrote them
    EXPECT_EQ(json_text(Json{{"rate", 1 / 0.0083333}}), "{\"rate\":120.00048000192001}\n");
}

TEST(JsonOutput, FileProblems) {
    std::ostringstream text;
    Problems problems(text, true);
    problems.error("cannot read 'x.bvh': No such file or directory", "x.bvh");
    problems.error("--jobs must be at least 1");
    EXPECT_EQ(text.str(), "hal: error: cannot read 'x.bvh': No such file or directory\nhal: error: --jobs must be at least 1\n");
    EXPECT_EQ(problems.count(), 2u);
    EXPECT_EQ(json_text(file_problems_json("x.bvh", problems.objects())),
              "{\"file\":\"x.bvh\",\"errors\":2,\"diagnostics\":[{\"file\":\"x.bvh\",\"severity\":\"error\",\"message\":"
              "\"cannot read 'x.bvh': No such file or directory\"},{\"severity\":\"error\",\"message\":\"--jobs must "
              "be at least 1\"}]}\n");
}

TEST(JsonOutput, TextOnlyWithoutJson) {
    std::ostringstream text;
    Problems problems(text);
    problems.error("bad", "x");
    EXPECT_TRUE(problems.objects().empty());
    EXPECT_EQ(problems.count(), 1u);
    EXPECT_EQ(text.str(), "hal: error: bad\n");
}

TEST(JsonOutput, ProblemsAfterAReport) {
    Json report = {{"clips", Json::array()}};
    add_problems(report, {Json{{"severity", "error"}, {"message", "m"}}});
    EXPECT_EQ(json_text(report), "{\"clips\":[],\"errors\":1,\"diagnostics\":[{\"severity\":\"error\",\"message\":\"m\"}]}\n");
}

}  // namespace
}  // namespace hal::cli
