// The syntax tree of a .hal file, as written (the parser's output).
//
// Every token is an ast::Text: a view into the SourceFile's text, so its
// position *is* its span (SourceFile::offset_of). Contract: a Script never
// outlives the SourceFile it was parsed from. Numbers stay text here; the
// checker gives them values (see checked.hpp).
#pragma once

#include <boost/spirit/home/x3/support/ast/variant.hpp>

#include <optional>
#include <string_view>
#include <variant>
#include <vector>

namespace hal::ast {

namespace x3 = boost::spirit::x3;

using Text = std::string_view;

// A number as written (sign included, if any) and its unit suffix, written
// with no space between them: "12f", "+3.2", "-0.5deg". `unit` is empty when
// there is none.
struct Quantity {
    Text number;
    Text unit;
};

// KINETEME DURATION DISPLACEMENT, e.g. "G 14f +3.2". The kineteme is any
// word here; the checker says whether it is B, G, R or Y. A hold (notation
// 2) is "H DURATION": its displacement's number is empty (the parser also
// takes one after it, so that the checker can say a hold has none).
struct Atom {
    Text kineteme;
    Quantity duration;
    Quantity displacement;
};

// joint.channel; `joint` may be a quoted string (quotes included).
struct TrackName {
    Text joint;
    Text channel;
};

struct ConstantBody {  // "= 1.5"
    Quantity value;
};
struct WordBody {  // ": RYBG"
    Text word;
};
struct AtomsBody {  // "-12.0 | G 14f +3.2 R 31f -21.5"
    Quantity initial;
    std::vector<Atom> atoms;
};
struct TrackBody : x3::variant<ConstantBody, WordBody, AtomsBody> {
    using base_type::base_type;
    using base_type::operator=;
};

// Each line-level node keeps the comment that ends its line ("# ...",
// '#' included; empty when there is none).
struct TrackLine {
    TrackName name;
    TrackBody body;
    Text comment;
};

// "| atoms..." continuing the track above it; or a line holding only a
// comment between continuation lines (atoms empty, comment set).
struct Continuation {
    std::vector<Atom> atoms;
    Text bar;  // the '|'; empty for a comment-only line
    Text comment;
};

struct Track {
    TrackLine head;
    std::vector<Continuation> continuations;
};

struct VersionLine {  // "hal 1"
    Text keyword;
    Quantity version;
    Text comment;
};
struct RateLine {  // "rate 120"
    Text keyword;
    Quantity rate;
    Text comment;
};
struct SkeletonLine {  // skeleton "path/to.bvh"
    Text keyword;
    Text path;  // string literal, quotes included
    Text comment;
};
struct MetaLine {  // meta subject "16"
    Text keyword;
    Text key;
    Text value;  // string literal, quotes included
    Text comment;
};
struct CommentLine {
    Text comment;
};
struct BlankLine {};

// ---- notation 2 ---------------------------------------------------------

struct ImportLine {  // import "moves.hal"
    Text keyword;
    Text path;  // string literal, quotes included
    Text comment;
};
struct PairLine {  // pair LeftHip RightHip
    Text keyword;
    Text left, right;  // joint names (identifier or quoted string)
    Text comment;
};
struct DurationLine {  // duration 2s (inside an action)
    Text keyword;
    Quantity duration;
    Text comment;
};

// A modifier of a played part ("repeat 3", "mirror", "amplitude 1.2 on
// LeftKnee.Xrotation"). Any word is read as a keyword here; the checker says
// which are known. `value.number` is empty when none was written.
struct Modifier {
    Text keyword;
    Quantity value;
    Text on;  // "on", when a list of tracks follows
    std::vector<TrackName> tracks;
};

// "play PART MODIFIER..." starts a layer; "then PART MODIFIER..." plays PART
// after the parts of the layer above it. PART is an action's name, or
// "transition DURATION" or "hold DURATION" (then `duration` is set).
struct PlayLine {
    Text keyword;  // play | then
    Text name;
    Quantity duration;
    std::vector<Modifier> modifiers;
    Text comment;
};

struct ActionLine {  // "action walk"
    Text keyword;
    Text name;  // empty when the line had a syntax error
    Text comment;
};
struct EndLine {
    Text keyword;
    Text comment;
};

using ActionItem = std::variant<Track, CommentLine, BlankLine, DurationLine, PlayLine>;

struct Action {
    ActionLine open;
    std::vector<ActionItem> items;
    std::optional<EndLine> end;  // absent only in a file that failed to parse
    int unparsed_lines = 0;      // lines inside it that had syntax errors
};

using Item = std::variant<VersionLine, RateLine, SkeletonLine, MetaLine, CommentLine, BlankLine, Action,
                          ImportLine, PairLine>;

struct Script {
    std::vector<Item> items;
    // Keywords of header lines already reported (syntax error or misplaced):
    // the checker does not call them missing.
    std::vector<Text> rejected_headers;
};

// The atoms of a track in order: its head line's, then its continuations'.
std::vector<const Atom*> atoms_of(const Track& track);

// The decoded contents of a string literal (quotes removed, \" and \\ undone).
std::string unquote(Text literal);

}  // namespace hal::ast
