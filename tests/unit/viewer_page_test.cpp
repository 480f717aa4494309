// hal view's page (viewer/page.hpp): its encodings and the data view.js
// reads. What the page does with them is checked in a browser
// (tests/browser/, label browser).
#include "viewer/page.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <string>

#include "diagnostics/diagnostic.hpp"
#include "diagnostics/source_file.hpp"
#include "runtime/bvh.hpp"

namespace hal::viewer {
namespace {

TEST(ViewerPage, Base64IsRfc4648) {
    // RFC 4648, section 10
    EXPECT_EQ(base64(""), "");
    EXPECT_EQ(base64("f"), "Zg==");
    EXPECT_EQ(base64("fo"), "Zm8=");
    EXPECT_EQ(base64("foo"), "Zm9v");
    EXPECT_EQ(base64("foob"), "Zm9vYg==");
    EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
    EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
    EXPECT_EQ(base64(std::string("\xff\xfe\x00", 3)), "//4A");
}

TEST(ViewerPage, StringsCannotCloseTheScriptElement) {
    EXPECT_EQ(script_safe_json_string("</script><!--&"), "\"\\u003c/script\\u003e\\u003c!--\\u0026\"");
    EXPECT_EQ(script_safe_json_string("a\"b\\c\nd\te\x01"), "\"a\\\"b\\\\c\\nd\\te\\u0001\"");
    EXPECT_EQ(script_safe_json_string("d\xc3\xa9j\xc3\xa0"), "\"d\xc3\xa9j\xc3\xa0\"");  // UTF-8 as it is
}

// A two-joint BVH: the root and one child, 2 frames.
runtime::Motion tiny_motion() {
    const SourceFile file("tiny.bvh",
                          "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                          "  JOINT Knee\n  {\n    OFFSET 0 -10 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
                          "    End Site\n    {\n      OFFSET 0 -5 0\n    }\n  }\n}\n"
                          "MOTION\nFrames: 2\nFrame Time: 0.5\n0 15 0 0 0 0 0 0 0\n1 15 0 0 0 0 0 0 2.5\n");
    Diagnostics diagnostics;
    std::optional<runtime::Motion> motion = runtime::read_bvh(file, diagnostics);
    EXPECT_TRUE(motion.has_value());
    return *motion;
}

TEST(ViewerPage, DataHoldsTheSkeletonTheBoundsAndTheValuesAsFloat32) {
    ViewMotion m;
    m.name = "tiny.bvh";
    m.path = "dir/<tiny>.bvh";
    m.motion = tiny_motion();
    PageOptions options;
    options.title = "t";
    const std::string data = page_data({m}, options);
    EXPECT_EQ(data.find('<'), std::string::npos);
    EXPECT_NE(data.find("\"title\":\"t\",\"up\":\"y\",\"layout\":\"side\",\"motions\":[{\"name\":\"tiny.bvh\","
                        "\"path\":\"dir/\\u003ctiny\\u003e.bvh\",\"role\":\"capture\",\"method\":\"\",\"rate\":2,"
                        "\"frames\":2,\"channels\":9,"),
              std::string::npos)
        << data.substr(0, 400);
    EXPECT_NE(data.find("{\"name\":\"Knee\",\"parent\":0,\"offset\":[0,-10,0],\"channels\":["), std::string::npos);
    EXPECT_NE(data.find("\"end\":[0,-5,0]}"), std::string::npos);
    // the root at x = 0, then 1; the end site 15 below it (a turn about the vertical moves it not)
    EXPECT_NE(data.find("\"bounds\":{\"min\":[0,0,0],\"max\":[1,15,0]}"), std::string::npos) << data;
    EXPECT_NE(data.find("\"script\":null,\"reference\":-1,\"error\":null"), std::string::npos);

    // the values: 18 float32, little-endian, frame-major
    const std::size_t at = data.find("\"values\":\"") + 10;
    const std::string encoded = data.substr(at, data.find('"', at) - at);
    std::string bytes;
    for (float v : {0.f, 15.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 1.f, 15.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 2.5f}) {
        const auto u = std::bit_cast<std::uint32_t>(v);
        for (int k = 0; k < 4; ++k) bytes += static_cast<char>((u >> (8 * k)) & 0xff);
    }
    EXPECT_EQ(encoded, base64(bytes));
}

TEST(ViewerPage, APageIsOneFileWithNothingToFetch) {
    if (!has_three()) GTEST_SKIP() << "built without three.js (HAL_THREE_DIR): hal view cannot make pages";
    ViewMotion m;
    m.name = "tiny.bvh";
    m.path = "tiny.bvh";
    m.motion = tiny_motion();
    const std::string page = render_page({m}, {});
    EXPECT_EQ(page.rfind("<!doctype html>", 0), 0u);
    EXPECT_NE(page.find("<title>tiny.bvh - hal view</title>"), std::string::npos);
    // three.js comes as data: URLs in the import map; no other place is named
    EXPECT_NE(page.find("\"three\":\"data:text/javascript;base64,"), std::string::npos);
    EXPECT_EQ(page.find("src=\"http"), std::string::npos);
    EXPECT_EQ(page.find("href=\"http"), std::string::npos);
    EXPECT_EQ(page.find("@HAL_"), std::string::npos);
}

}  // namespace
}  // namespace hal::viewer
