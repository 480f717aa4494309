// BVH reader: a hand-written scanner over the file's bytes. The HIERARCHY is
// read token by token (it is small); the MOTION section line by line with
// std::from_chars, writing straight into the clip (no per-value allocation).
// Every problem is a diagnostic E1xx (docs/formats.md); the MOTION section is
// checked to the end (up to the error budget, 20), one line at a time, so a line with a
// wrong number of values costs one error, not one per following frame.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <vector>

#include "diagnostics/error_budget.hpp"
#include "diagnostics/source_file.hpp"
#include "runtime/bvh.hpp"
#include "runtime/decimal_scan.hpp"
#include "runtime/huge_pages.hpp"

namespace hal::runtime {
namespace {


constexpr std::string_view channel_names_note =
    "channels are Xposition Yposition Zposition Xrotation Yrotation Zrotation";

// Blanks within a line; '\r' is one, so LF, CRLF and mixed endings read alike.
inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
inline bool is_space(char c) { return is_blank(c) || c == '\n'; }

// A token quoted for a message, cut at 40 bytes (on a code point boundary).
std::string quoted(std::string_view text) {
    if (text.size() <= 40) return fmt::format("'{}'", text);
    std::size_t n = 40;
    while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
    return fmt::format("'{}...'", text.substr(0, n));
}

std::string plural(std::size_t n, std::string_view one, std::string_view many) {
    return fmt::format("{} {}", n, n == 1 ? one : many);
}

std::string not_a_number(std::string_view token) { return fmt::format("{} is not a number", quoted(token)); }
std::string not_finite(std::string_view token) { return fmt::format("{} is not a finite number", quoted(token)); }
std::string out_of_range(std::string_view token) { return fmt::format("{} is out of range", quoted(token)); }

enum class NumberStatus { ok, not_a_number, not_finite, out_of_range };

// One number from [p, end), which must be all of it. Accepts a leading '+',
// which from_chars does not; an underflow reads as zero.
NumberStatus parse_number(const char* p, const char* end, double& value) {
    const char* start = p;
    if (p < end && *p == '+') {
        ++p;
        if (p == end || *p == '-' || *p == '+') return NumberStatus::not_a_number;
    }
    auto r = std::from_chars(p, end, value);
    if (r.ptr != end || r.ptr == p) return NumberStatus::not_a_number;
    if (r.ec == std::errc::result_out_of_range) {
        for (const char* q = start; q + 1 < end; ++q)
            if ((*q == 'e' || *q == 'E') && q[1] == '-') {
                value = *start == '-' ? -0.0 : 0.0;
                return NumberStatus::ok;
            }
        return NumberStatus::out_of_range;
    }
    if (r.ec != std::errc()) return NumberStatus::not_a_number;
    if (!std::isfinite(value)) return NumberStatus::not_finite;
    return NumberStatus::ok;
}

struct Token {
    std::string_view text;
    std::uint32_t begin = 0;

    bool eof() const { return text.empty(); }
    std::uint32_t end() const { return begin + static_cast<std::uint32_t>(text.size()); }
    Span span() const { return {begin, end()}; }
    bool is(std::string_view keyword) const { return equals_ignoring_case(text, keyword); }
};

// Thrown (internally) when the structure of the hierarchy is broken: the
// rest of the file cannot be read without guessing.
struct Stop {};

class Reader {
public:
    Reader(const SourceFile& file, const BvhReadOptions& options, Diagnostics& diagnostics)
        : text_(file.text()), options_(options), budget_(diagnostics) {}

    std::optional<Motion> run() {
        try {
            read_file();
        } catch (const Stop&) {
        }
        if (budget_.count() > 0) return std::nullopt;
        motion_.skeleton.source = Skeleton::Source::bvh;
        return std::move(motion_);
    }

private:
    // ---- diagnostics ---------------------------------------------------------

    // Records an error; past the budget, stops reading.
    Diagnostic& error(std::string_view code, Span span, std::string message) {
        Diagnostic& d = budget_.error(std::string(code), span, std::move(message));
        if (budget_.spent()) throw Stop{};
        return d;
    }

    [[noreturn]] void fail(std::string_view code, Span span, std::string message) {
        error(code, span, std::move(message));
        throw Stop{};
    }

    [[noreturn]] void fail(std::string_view code, Span span, std::string message, Note note) {
        error(code, span, std::move(message)).notes.push_back(std::move(note));
        throw Stop{};
    }

    // "expected X, found 'y'", or at the end of the file E115.
    [[noreturn]] void expected(std::string_view what, const Token& found) {
        if (found.eof()) fail("E115", found.span(), fmt::format("unexpected end of file: expected {}", what));
        fail("E101", found.span(), fmt::format("expected {}, found {}", what, quoted(found.text)));
    }

    // ---- scanning ------------------------------------------------------------

    Token make(std::size_t begin, std::size_t end) const {
        return {text_.substr(begin, end - begin), static_cast<std::uint32_t>(begin)};
    }

    // The next token: '{', '}', or a run of other non-space bytes.
    Token next() {
        while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
        std::size_t begin = pos_;
        if (pos_ < text_.size() && (text_[pos_] == '{' || text_[pos_] == '}')) return make(begin, ++pos_);
        while (pos_ < text_.size() && !is_space(text_[pos_]) && text_[pos_] != '{' && text_[pos_] != '}') ++pos_;
        return make(begin, pos_);
    }

    Token peek() {
        std::size_t saved = pos_;
        Token t = next();
        pos_ = saved;
        return t;
    }

    // The tokens left on this line, up to a brace or the line break.
    std::vector<Token> line_tokens() {
        std::vector<Token> tokens;
        for (;;) {
            while (pos_ < text_.size() && is_blank(text_[pos_])) ++pos_;
            if (pos_ == text_.size() || text_[pos_] == '\n' || text_[pos_] == '{' || text_[pos_] == '}') return tokens;
            std::size_t begin = pos_;
            while (pos_ < text_.size() && !is_space(text_[pos_]) && text_[pos_] != '{' && text_[pos_] != '}') ++pos_;
            tokens.push_back(make(begin, pos_));
        }
    }

    // A joint's name: the rest of the line up to a '{', blanks trimmed.
    Token name_after(const Token& keyword) {
        while (pos_ < text_.size() && is_blank(text_[pos_])) ++pos_;
        std::size_t begin = pos_, end = pos_;
        while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '{') {
            if (!is_blank(text_[pos_])) end = pos_ + 1;
            ++pos_;
        }
        pos_ = end;
        if (end == begin)
            fail("E101", {keyword.end(), keyword.end()}, fmt::format("expected a joint name after '{}'", keyword.text));
        return make(begin, end);
    }

    // A number token of the hierarchy or header; false (with a diagnostic)
    // when it is not a finite number.
    bool number(const Token& t, double& value) {
        switch (parse_number(t.text.data(), t.text.data() + t.text.size(), value)) {
            case NumberStatus::ok: return true;
            case NumberStatus::not_a_number: error("E112", t.span(), not_a_number(t.text)); break;
            case NumberStatus::not_finite: error("E113", t.span(), not_finite(t.text)); break;
            case NumberStatus::out_of_range: error("E113", t.span(), out_of_range(t.text)); break;
        }
        return false;
    }

    // ---- HIERARCHY -----------------------------------------------------------

    void read_file() {
        if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
        Token t = next();
        if (t.eof()) fail("E115", t.span(), "empty file: a BVH file starts with 'HIERARCHY'");
        if (!t.is("HIERARCHY")) expected("'HIERARCHY'", t);
        t = next();
        if (t.is("MOTION")) fail("E107", t.span(), "empty hierarchy: no ROOT before 'MOTION'");
        if (!t.is("ROOT")) expected("'ROOT'", t);
        read_hierarchy(t);
        t = next();
        if (t.eof()) fail("E115", t.span(), "unexpected end of file: no MOTION section");
        if (t.is("ROOT"))
            fail("E101", t.span(), "expected 'MOTION', found a second 'ROOT'",
                 {"hal reads one skeleton (one ROOT) per file", std::nullopt});
        if (t.text == "}") fail("E102", t.span(), "unmatched '}': no joint is open");
        if (!t.is("MOTION")) expected("'MOTION'", t);
        read_motion();
    }

    // OFFSET and its three numbers.
    Eigen::Vector3d read_offset(std::string_view owner) {
        Token t = next();
        if (!t.is("OFFSET")) expected(fmt::format("'OFFSET' in {}", owner), t);
        std::vector<Token> values = line_tokens();
        if (values.size() != 3)
            fail("E101", t.span(), fmt::format("'OFFSET' needs 3 numbers, found {}", values.size()));
        Eigen::Vector3d offset = Eigen::Vector3d::Zero();
        for (int i = 0; i < 3; ++i) number(values[i], offset[i]);
        return offset;
    }

    void read_channels(Joint& joint) {
        Token keyword = next();
        std::vector<Token> tokens = line_tokens();
        unsigned count = 0;
        bool whole = false;
        if (!tokens.empty()) {
            std::string_view c = tokens[0].text;
            auto r = std::from_chars(c.data(), c.data() + c.size(), count);
            whole = r.ec == std::errc() && r.ptr == c.data() + c.size() && count <= 6;
        }
        if (!whole) {
            Span where = tokens.empty() ? Span{keyword.end(), keyword.end()} : tokens[0].span();
            fail("E104", where,
                 tokens.empty() ? std::string("missing channel count after 'CHANNELS'")
                                : fmt::format("channel count must be a whole number from 0 to 6, found {}",
                                              quoted(tokens[0].text)));
        }
        if (tokens.size() - 1 != count)
            fail("E104", tokens[0].span(),
                 fmt::format("'CHANNELS {}' is followed by {}", count,
                             plural(tokens.size() - 1, "channel name", "channel names")));
        std::array<std::optional<Span>, 6> seen;
        std::vector<Axis> rotations;
        for (std::size_t i = 1; i < tokens.size(); ++i) {
            std::optional<ChannelType> type = channel_from_bvh_name(tokens[i].text);
            if (!type) {
                error("E103", tokens[i].span(), fmt::format("unknown channel {}", quoted(tokens[i].text)))
                    .notes.push_back({std::string(channel_names_note), std::nullopt});
                joint.channels.push_back(ChannelType::Xposition);  // keeps the count
                continue;
            }
            auto& first = seen[static_cast<int>(*type)];
            if (first) {
                error("E106", tokens[i].span(), fmt::format("channel '{}' is listed twice", bvh_name(*type)))
                    .notes.push_back({"first listed here", *first});
            } else {
                first = tokens[i].span();
                if (is_rotation(*type)) rotations.push_back(axis_of(*type));
            }
            joint.channels.push_back(*type);
        }
        // Listed order is product order; missing axes follow in X, Y, Z order.
        for (Axis a : {Axis::X, Axis::Y, Axis::Z})
            if (std::find(rotations.begin(), rotations.end(), a) == rotations.end()) rotations.push_back(a);
        joint.rotation_order.axes = {rotations[0], rotations[1], rotations[2]};
    }

    // A joint whose block is open: its index, name and '{'.
    struct OpenJoint {
        int index;
        Token name;
        Span open;
        std::optional<Span> end_site;
    };

    Note opened_here(const OpenJoint& j) const {
        return {fmt::format("joint {} opened here", quoted(j.name.text)), j.open};
    }

    // ROOT or JOINT `keyword`, its name, '{', OFFSET and CHANNELS.
    OpenJoint begin_joint(const Token& keyword, int parent) {
        Token name = name_after(keyword);
        auto [it, inserted] = names_.try_emplace(name.text, name.span());
        if (!inserted)
            error("E105", name.span(), fmt::format("duplicate joint name {}", quoted(name.text)))
                .notes.push_back({"first defined here", it->second});
        Token open = next();
        if (open.eof()) expected("'{'", open);
        if (open.text != "{")
            fail("E102", open.span(),
                 fmt::format("expected '{{' after joint {}, found {}", quoted(name.text), quoted(open.text)));

        const int index = static_cast<int>(motion_.skeleton.joints.size());
        {
            Joint joint;
            joint.name = std::string(name.text);
            joint.parent = parent;
            joint.rotation_order.axes = {Axis::X, Axis::Y, Axis::Z};
            motion_.skeleton.joints.push_back(std::move(joint));
        }
        Eigen::Vector3d offset = read_offset(fmt::format("joint {}", quoted(name.text)));
        motion_.skeleton.joints[index].offset = offset;
        if (peek().is("CHANNELS")) read_channels(motion_.skeleton.joints[index]);
        return {index, name, open.span(), std::nullopt};
    }

    // The root's block and every block in it, with a stack of the open joints
    // (no recursion: a hierarchy may nest as deep as it likes).
    void read_hierarchy(const Token& root) {
        std::vector<OpenJoint> open;
        open.push_back(begin_joint(root, -1));
        while (!open.empty()) {
            Token t = next();
            OpenJoint& top = open.back();
            if (t.eof())
                fail("E115", t.span(),
                     fmt::format("unexpected end of file: joint {} is not closed", quoted(top.name.text)),
                     opened_here(top));
            if (t.text == "}") {
                open.pop_back();
            } else if (t.is("JOINT")) {
                int parent = top.index;
                open.push_back(begin_joint(t, parent));
            } else if (t.is("End")) {
                Token site = next();
                if (!site.is("Site")) expected("'Site' after 'End'", site);
                if (top.end_site)
                    fail("E101", t.span(), fmt::format("a second 'End Site' in joint {}", quoted(top.name.text)),
                         {"first End Site here", *top.end_site});
                top.end_site = Span{t.begin, site.end()};
                read_end_site(top.index);
            } else if (t.is("MOTION") || t.is("ROOT")) {
                fail("E102", t.span(), fmt::format("missing '}}' closing joint {}", quoted(top.name.text)),
                     opened_here(top));
            } else if (t.is("OFFSET") || t.is("CHANNELS")) {
                fail("E101", t.span(),
                     fmt::format("unexpected {}: joint {} has one OFFSET then one CHANNELS line, before its children",
                                 quoted(t.text), quoted(top.name.text)));
            } else {
                expected("'JOINT', 'End Site' or '}'", t);
            }
        }
    }

    void read_end_site(int joint) {
        Token open = next();
        if (open.eof()) expected("'{'", open);
        if (open.text != "{")
            fail("E102", open.span(), fmt::format("expected '{{' after 'End Site', found {}", quoted(open.text)));
        std::string owner = fmt::format("the End Site of {}", quoted(motion_.skeleton.joints[joint].name));
        motion_.skeleton.joints[joint].end_site = read_offset(owner);
        Token close = next();
        if (close.text == "}") return;
        if (close.eof())
            fail("E115", close.span(), "unexpected end of file: End Site is not closed",
                 {"End Site opened here", open.span()});
        if (close.is("JOINT") || close.is("End") || close.is("MOTION") || close.is("ROOT"))
            fail("E102", close.span(), "missing '}' closing 'End Site'", {"End Site opened here", open.span()});
        expected("'}' closing 'End Site'", close);
    }

    // ---- MOTION --------------------------------------------------------------

    // "Keyword:" alone, or with its value glued on ("Frames:317"): the glued
    // value, if any, in `rest`.
    static bool keyword_colon(const Token& t, std::string_view keyword, Token& rest) {
        std::size_t n = keyword.size() + 1;
        if (t.text.size() < n || t.text[n - 1] != ':' || !equals_ignoring_case(t.text.substr(0, n - 1), keyword))
            return false;
        rest = {t.text.substr(n), t.begin + static_cast<std::uint32_t>(n)};
        return true;
    }

    void read_motion() {
        Token t = next(), value;
        if (!keyword_colon(t, "Frames", value)) expected("'Frames:'", t);
        if (value.eof()) value = next();
        if (value.eof()) expected("a frame count after 'Frames:'", value);
        std::uint64_t declared = 0;
        {
            auto r = std::from_chars(value.text.data(), value.text.data() + value.text.size(), declared);
            if (r.ec != std::errc() || r.ptr != value.text.data() + value.text.size())
                fail("E101", value.span(),
                     fmt::format("expected a whole frame count after 'Frames:', found {}", quoted(value.text)));
        }
        Token count_token = value;

        t = next();
        Token time_value;
        if (t.is("Frame")) {
            t = next();
            if (!keyword_colon(t, "Time", time_value)) expected("'Time:' after 'Frame'", t);
        } else if (t.eof()) {
            expected("'Frame Time:'", t);
        } else {
            fail("E114", t.span(), "missing 'Frame Time:' line after 'Frames:'");
        }
        std::uint32_t time_end = t.end();
        std::vector<Token> rest = line_tokens();
        if (time_value.eof()) {
            if (rest.empty()) {
                error("E114", {time_end, time_end}, "missing frame time after 'Frame Time:'");
            } else {
                time_value = rest.front();
                rest.erase(rest.begin());
            }
        }
        double frame_time = 0;
        bool rate_given = options_.rate && *options_.rate > 0 && std::isfinite(*options_.rate);
        if (!time_value.eof() && number(time_value, frame_time) && !(frame_time > 0) && !rate_given)
            error("E114", time_value.span(),
                  fmt::format("frame time must be positive, found {}", quoted(time_value.text)));
        if (!rest.empty())
            error("E101", rest.front().span(),
                  fmt::format("unexpected {} after the frame time", quoted(rest.front().text)));
        // The frame data start on the next line.
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
        if (pos_ < text_.size()) ++pos_;

        Clip& clip = motion_.clip;
        clip.frame_time = rate_given ? 1.0 / *options_.rate : frame_time;
        clip.channels = motion_.skeleton.channel_count();
        std::size_t lines = read_frames(declared);
        if (clip.channels > 0 && lines != declared)
            error("E110", count_token.span(),
                  fmt::format("frame count is {} but {} follow{}", declared, plural(lines, "frame line", "frame lines"),
                              lines == 1 ? "s" : ""));
        clip.frames = clip.channels > 0 ? lines : static_cast<std::size_t>(declared);
    }

    // The frame lines from pos_ to the end: returns how many there are
    // (blank lines aside). Values go into the clip for up to `declared` frames.
    std::size_t read_frames(std::uint64_t declared) {
        Clip& clip = motion_.clip;
        const std::size_t channels = clip.channels;
        const char* const base = text_.data();
        const char* p = base + pos_;
        const char* const end = base + text_.size();

        // A frame line of n values takes at least 2n - 1 bytes, which bounds
        // how many frames can follow whatever `declared` says.
        std::size_t storable = 0;
        if (channels > 0) {
            std::size_t possible = static_cast<std::size_t>(end - p) / (2 * channels) + 1;
            storable = static_cast<std::size_t>(std::min<std::uint64_t>(declared, possible));
        }
        // Kept values are reserved once and written once, frame by frame
        // (no zero fill first); unkept ones go to one frame's scratch row.
        std::vector<double> scratch;
        if (options_.keep_values) reserve_large(clip.values, storable * channels);
        else scratch.resize(channels);

        std::size_t frame = 0;
        while (p < end) {
            double* out = nullptr;
            if (!options_.keep_values) {
                out = scratch.data();
            } else if (frame < storable) {
                clip.values.resize((frame + 1) * channels);  // within the reserve: no reallocation
                out = clip.values.data() + frame * channels;
            }
            std::size_t count = 0;
            const char* extra = nullptr;  // first value beyond `channels`
            const char* last_end = p;     // end of the last value read
            for (;;) {
                while (p < end && is_blank(*p)) ++p;
                if (p == end || *p == '\n') break;
                const char* start = p;
                if (count == channels && !extra) extra = start;
                double v;
                if (const char* stop = scan_plain_decimal(p, end, v); stop && (stop == end || is_space(*stop))) {
                    if (out && count < channels) out[count] = v;  // the common case, as from_chars reads it
                    p = stop;
                    last_end = p;
                    ++count;
                    continue;
                }
                const char* q = *p == '+' ? p + 1 : p;
                auto r = std::from_chars(q, end, v);
                if (r.ec == std::errc() && (r.ptr == end || is_space(*r.ptr)) && std::isfinite(v) &&
                    (q == p || (*q != '-' && *q != '+'))) {
                    if (out && count < channels) out[count] = v;
                    p = r.ptr;
                } else {
                    while (p < end && !is_space(*p)) ++p;
                    NumberStatus s = parse_number(start, p, v);
                    Span span{static_cast<std::uint32_t>(start - base), static_cast<std::uint32_t>(p - base)};
                    std::string_view token(start, static_cast<std::size_t>(p - start));
                    if (s == NumberStatus::ok) {  // an underflow
                        if (out && count < channels) out[count] = v;
                    } else if (s == NumberStatus::not_a_number) {
                        error("E112", span, not_a_number(token));
                    } else if (s == NumberStatus::not_finite) {
                        error("E113", span, not_finite(token));
                    } else {
                        error("E113", span, out_of_range(token));
                    }
                }
                last_end = p;
                ++count;
            }
            if (count > 0) {
                if (count != channels) {
                    std::uint32_t at = static_cast<std::uint32_t>((extra ? extra : last_end) - base);
                    std::uint32_t to = at;
                    if (extra)
                        while (to < text_.size() && !is_space(text_[to])) ++to;
                    error("E111", {at, to},
                          fmt::format("frame {} has {}, expected {}", frame + 1, plural(count, "value", "values"),
                                      channels));
                }
                ++frame;
            }
            if (p < end) ++p;  // the line break
        }
        pos_ = text_.size();
        if (options_.keep_values) clip.values.resize(std::min(frame, storable) * channels);  // a blank last line
        return frame;
    }

    std::string_view text_;
    const BvhReadOptions& options_;
    std::size_t pos_ = 0;
    ErrorBudget budget_;
    std::unordered_map<std::string_view, Span> names_;
    Motion motion_;
};

}  // namespace

std::optional<Motion> read_bvh(const SourceFile& file, Diagnostics& diagnostics, const BvhReadOptions& options) {
    return Reader(file, options, diagnostics).run();
}

}  // namespace hal::runtime
