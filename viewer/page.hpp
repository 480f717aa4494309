// hal view's page: motions -> one self-contained HTML file (docs/view.md).
//
// The page is the template viewer/view.html with viewer/view.css,
// viewer/view.js and three.js (the npm package, pinned by .ci/install-deps)
// inlined: all four are embedded into the library at build time
// (viewer/CMakeLists.txt), so a page needs nothing but itself, and hal view
// nothing but the binary. The motions go in as JSON (page_data below): the
// skeleton, each channel's values as base64 little-endian float32 (frame
// major), the script's atoms, and the figures shown beside them; the page
// computes the joint positions itself (forward kinematics in view.js, the
// model of runtime/skeleton.hpp).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/checked.hpp"
#include "metrics/motion_error.hpp"
#include "runtime/clip.hpp"

namespace hal::viewer {

enum class Role { script, capture, reconstruction };
std::string_view role_name(Role role);  // "script", "capture", "reconstruction"

struct ViewMotion {
    std::string name;                          // shown: the file's name
    std::string path;                          // as given on the command line
    Role role = Role::capture;
    runtime::Motion motion;
    std::optional<checked::Script> script;     // its atoms (a script's, or a capture's analysis), for the timeline
    int reference = -1;                        // the motion holding the original capture's curves (a round trip's)
    std::optional<metrics::MotionError> error; // a round trip's errors against `reference`
    std::string method;                        // a compiled motion's synthesis ("smooth", "paper"); empty for a capture
};

enum class Up { y, z };
enum class Layout { side, overlay };

struct PageOptions {
    std::string title;                 // empty: the motions' names
    Up up = Up::y;
    Layout layout = Layout::side;
};

// True when three.js was found at configure time and is embedded; without
// it render_page cannot make a page.
bool has_three();
std::string_view three_version();  // "0.187.0", empty without three

// The page's data: the JSON object view.js reads (docs/view.md, "The page's
// data"). Strings are escaped so that the text can stand inside a <script>
// element ('<', '>' and '&' as \u escapes).
std::string page_data(const std::vector<ViewMotion>& motions, const PageOptions& options);

// The whole page. Contract: has_three(), at least one motion.
std::string render_page(const std::vector<ViewMotion>& motions, const PageOptions& options);

// Base64 (RFC 4648, with padding) and a JSON string literal safe inside a
// <script> element: the page's encodings, exposed for the tests.
std::string base64(std::string_view bytes);
std::string script_safe_json_string(std::string_view text);

}  // namespace hal::viewer
