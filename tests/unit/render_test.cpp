#include "diagnostics/render.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace hal {
namespace {

TEST(Render, TextShowsLocationLineAndUnderline) {
    SourceFile f("w.hal", "hal 1\n  a.rx 0 | B 10f +1\n");
    Diagnostic d{Severity::error, "E099", "something is wrong", {17, 20}, {}};
    std::ostringstream out;
    render_text(out, f, d);
    EXPECT_EQ(out.str(),
              "w.hal:2:12: error[E099]: something is wrong\n"
              " 2 |   a.rx 0 | B 10f +1\n"
              "   |            ^~~\n");
}

TEST(Render, UnderlineKeepsTabsAndCountsCodePoints) {
    SourceFile f("t.hal", "\t\"\xc3\xa9\".rx\tx");
    Diagnostic d{Severity::error, "E001", "m", {9, 10}, {}};
    std::ostringstream out;
    render_text(out, f, d);
    EXPECT_EQ(out.str(),
              "t.hal:1:9: error[E001]: m\n"
              " 1 | \t\"\xc3\xa9\".rx\tx\n"
              "   | \t      \t^\n");
}

TEST(Render, NotesWithAndWithoutPlaces) {
    SourceFile f("n.hal", "ab\ncd\n");
    Diagnostic d{Severity::error, "E030", "dup", {3, 5}, {}};
    d.notes.push_back({"first here", Span{0, 2}});
    d.notes.push_back({"plain", std::nullopt});
    std::ostringstream out;
    render_text(out, f, d);
    EXPECT_EQ(out.str(),
              "n.hal:2:1: error[E030]: dup\n"
              " 2 | cd\n"
              "   | ^~\n"
              "n.hal:1:1: note: first here\n"
              " 1 | ab\n"
              "   | ^~\n"
              "note: plain\n");
}

TEST(Render, EmptySpanGetsOneCaret) {
    SourceFile f("e.hal", "abc");
    Diagnostic d{Severity::error, "E001", "m", {3, 3}, {}};
    std::ostringstream out;
    render_text(out, f, d);
    EXPECT_EQ(out.str(), "e.hal:1:4: error[E001]: m\n 1 | abc\n   |    ^\n");
}

TEST(Render, JsonEscapesAndLocates) {
    SourceFile f("q\"x.hal", "ab\ncd\n");
    Diagnostic d{Severity::error, "E001", "bad \"thing\"\t", {3, 5}, {}};
    d.notes.push_back({"n", Span{0, 1}});
    std::ostringstream out;
    render_json(out, f, d);
    EXPECT_EQ(out.str(),
              "{\"file\":\"q\\\"x.hal\",\"line\":2,\"column\":1,\"end_line\":2,\"end_column\":3,"
              "\"severity\":\"error\",\"code\":\"E001\",\"message\":\"bad \\\"thing\\\"\\t\","
              "\"notes\":[{\"message\":\"n\",\"line\":1,\"column\":1}]}");
    EXPECT_EQ(json_quote(std::string_view("\x01", 1)), "\"\\u0001\"");
}

TEST(Render, JsonReplacesBytesThatAreNotUtf8) {
    SourceFile f("x\xC3.hal", "ab");
    Diagnostic d{Severity::error, "E034", "no joint '\xFF\xFE' (\x08)", {0, 1}, {}};
    std::ostringstream out;
    render_json(out, f, d);
    EXPECT_EQ(out.str(),
              "{\"file\":\"x\xEF\xBF\xBD.hal\",\"line\":1,\"column\":1,\"end_line\":1,\"end_column\":2,"
              "\"severity\":\"error\",\"code\":\"E034\",\"message\":\"no joint '\xEF\xBF\xBD\xEF\xBF\xBD' (\\b)\","
              "\"notes\":[]}");
}

}  // namespace
}  // namespace hal
