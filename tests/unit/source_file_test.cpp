#include "diagnostics/source_file.hpp"

#include <gtest/gtest.h>

namespace hal {
namespace {

TEST(SourceFile, LocatesOffsetsByLineAndCodePoint) {
    SourceFile f("a.hal", "ab\n\xc3\xa9x\r\nz");
    EXPECT_EQ(f.line_count(), 3u);
    EXPECT_EQ(f.locate(0).line, 1u);
    EXPECT_EQ(f.locate(0).column, 1u);
    EXPECT_EQ(f.locate(2).column, 3u);  // the line break itself
    LineColumn x = f.locate(5);         // 'x' after the two-byte e-acute
    EXPECT_EQ(x.line, 2u);
    EXPECT_EQ(x.column, 2u);
    EXPECT_EQ(f.locate(8).line, 3u);
    EXPECT_EQ(f.locate(1000).line, 3u);  // clamped to the end
    EXPECT_EQ(f.locate(1000).column, 2u);
}

TEST(SourceFile, LineTextDropsLineBreaks) {
    SourceFile f("a.hal", "one\r\ntwo\n\nthree");
    EXPECT_EQ(f.line_text(1), "one");
    EXPECT_EQ(f.line_text(2), "two");
    EXPECT_EQ(f.line_text(3), "");
    EXPECT_EQ(f.line_text(4), "three");
    EXPECT_EQ(f.line_text(5), "");
    EXPECT_EQ(f.line_text(0), "");
}

TEST(SourceFile, ByteOrderMarkIsNotPartOfTheFirstLine) {
    SourceFile f("b.hal", "\xEF\xBB\xBFhal 1\nx");
    EXPECT_EQ(f.line_text(1), "hal 1");
    EXPECT_EQ(f.locate(3).column, 1u);
    EXPECT_EQ(f.locate(7).column, 5u);
    EXPECT_EQ(f.locate(0).column, 1u);  // inside the mark: clamped to the start
    EXPECT_EQ(f.line_text(2), "x");
}

TEST(SourceFile, EmptyTextHasOneEmptyLine) {
    SourceFile f("e.hal", "");
    EXPECT_EQ(f.line_count(), 1u);
    EXPECT_EQ(f.locate(0).line, 1u);
    EXPECT_EQ(f.line_text(1), "");
}

TEST(SourceFile, CountsCodePointsOfAnyBytes) {
    EXPECT_EQ(count_code_points(""), 0u);
    EXPECT_EQ(count_code_points("abc"), 3u);
    EXPECT_EQ(count_code_points("\xe2\x86\x92"), 1u);   // U+2192
    EXPECT_EQ(count_code_points("\xff\x80\x80"), 1u);   // invalid UTF-8 still counts
}

}  // namespace
}  // namespace hal
