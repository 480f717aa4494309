// tests/formats/NAME.asf and NAME.amc: malformed Acclaim files, and in
// NAME.expect the exact text rendering of every diagnostic the reader reports
// (the file named by its bare name: "NAME.amc:L:C: error[E3xx]: ..."). An AMC
// case reads over NAME.asf if there is one, else over good.asf (a valid
// skeleton, no case of its own). To add a case: write the file (a first
// comment line says what it tests), produce NAME.expect from the reader, and
// read it: the golden file is only as right as the reading.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "diagnostics/render.hpp"
#include "runtime/acclaim.hpp"
#include "tests/unit/test_support.hpp"

namespace hal::runtime {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> files_with(const std::string& extension) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(HAL_FORMATS_DIR))
        if (entry.path().extension() == extension) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

fs::path with_extension(fs::path p, const char* extension) { return p.replace_extension(extension); }

std::string rendered(const SourceFile& file, const Diagnostics& d) {
    std::ostringstream out;
    for (const Diagnostic& x : d.sorted()) render_text(out, file, x);
    return out.str();
}

void expect_golden(const fs::path& path, const SourceFile& file, const Diagnostics& d) {
    EXPECT_GT(d.size(), 0u);
    fs::path expect = with_extension(path, ".expect");
    ASSERT_TRUE(fs::exists(expect)) << expect;
    EXPECT_EQ(rendered(file, d), test::read_text(expect));
}

std::optional<Skeleton> read_skeleton(const fs::path& path) {
    SourceFile file(path.filename().string(), test::read_text(path));
    Diagnostics d;
    std::optional<Skeleton> s = read_asf(file, d);
    EXPECT_EQ(rendered(file, d), "") << path;
    return s;
}

TEST(AcclaimMalformed, EveryAsfGivesItsExpectedDiagnostics) {
    std::size_t cases = 0;
    for (const fs::path& path : files_with(".asf")) {
        if (path.filename() == "good.asf" || fs::exists(with_extension(path, ".amc"))) continue;
        SCOPED_TRACE(path.filename().string());
        ++cases;
        SourceFile file(path.filename().string(), test::read_text(path));
        Diagnostics diagnostics;
        EXPECT_FALSE(read_asf(file, diagnostics));
        expect_golden(path, file, diagnostics);
    }
    EXPECT_GE(cases, 12u);
}

TEST(AcclaimMalformed, GoodAsfIsValid) { EXPECT_TRUE(read_skeleton(fs::path(HAL_FORMATS_DIR) / "good.asf")); }

TEST(AcclaimMalformed, EveryAmcGivesItsExpectedDiagnostics) {
    std::size_t cases = 0;
    for (const fs::path& path : files_with(".amc")) {
        SCOPED_TRACE(path.filename().string());
        ++cases;
        fs::path asf = with_extension(path, ".asf");
        if (!fs::exists(asf)) asf = fs::path(HAL_FORMATS_DIR) / "good.asf";
        std::optional<Skeleton> skeleton = read_skeleton(asf);
        ASSERT_TRUE(skeleton);
        SourceFile file(path.filename().string(), test::read_text(path));
        Diagnostics diagnostics;
        EXPECT_FALSE(read_amc(file, *skeleton, diagnostics));
        expect_golden(path, file, diagnostics);
    }
    EXPECT_GE(cases, 10u);
}

}  // namespace
}  // namespace hal::runtime
