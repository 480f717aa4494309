// tests/formats/NAME.bvh: a malformed BVH file, and in NAME.expect the exact
// text rendering of every diagnostic read_bvh reports for it (file named by
// its bare name, so lines read "NAME.bvh:L:C: error[E1xx]: ...").
// To add a case: write NAME.bvh, produce NAME.expect from the reader, and
// read it: the golden file is only as right as the reading.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "diagnostics/render.hpp"
#include "runtime/bvh.hpp"
#include "tests/unit/test_support.hpp"

namespace hal::runtime {
namespace {

std::vector<std::filesystem::path> malformed_bvh_files() {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(HAL_FORMATS_DIR))
        if (entry.path().extension() == ".bvh") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

TEST(BvhMalformed, EveryFileGivesItsExpectedDiagnostics) {
    std::vector<std::filesystem::path> files = malformed_bvh_files();
    EXPECT_GE(files.size(), 14u);
    for (const auto& path : files) {
        SCOPED_TRACE(path.filename().string());
        SourceFile file(path.filename().string(), test::read_text(path));
        Diagnostics diagnostics;
        auto motion = read_bvh(file, diagnostics);
        EXPECT_FALSE(motion.has_value());
        EXPECT_GT(diagnostics.size(), 0u);
        std::ostringstream out;
        for (const Diagnostic& d : diagnostics.sorted()) render_text(out, file, d);
        std::filesystem::path expect = path;
        expect.replace_extension(".expect");
        ASSERT_TRUE(std::filesystem::exists(expect)) << expect;
        EXPECT_EQ(out.str(), test::read_text(expect));
    }
}

}  // namespace
}  // namespace hal::runtime
