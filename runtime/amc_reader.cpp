// Acclaim AMC → Clip over an ASF skeleton. One pass over the bytes with a
// hand-written scanner: std::from_chars for the values, bone names looked up
// first at the position they had in the previous frame (real files repeat one
// order), then in a hash table built once; no allocation per line or value.
// Problems are diagnostics E300–E311 (docs/formats.md), at most 20 per file;
// a frame with a problem is not also checked for missing bones.
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "diagnostics/error_budget.hpp"
#include "diagnostics/source_file.hpp"
#include "runtime/acclaim.hpp"
#include "runtime/decimal_scan.hpp"

namespace hal::runtime {
namespace {

constexpr double degrees_per_radian = 180.0 / 3.14159265358979323846;

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
inline bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::string plural(std::size_t n, std::string_view one, std::string_view many) {
    return fmt::format("{} {}", n, n == 1 ? one : many);
}

struct Bone {
    std::string_view name;
    std::uint32_t count = 0;   // values per line
    std::uint32_t offset = 0;  // first channel in a frame
};

class AmcReader {
public:
    AmcReader(const SourceFile& file, const Skeleton& skeleton, Diagnostics& diagnostics, const AmcReadOptions& options)
        : file_(file), skeleton_(skeleton), diag_(diagnostics), options_(options) {
        std::vector<std::size_t> offsets = skeleton.channel_offsets();
        bones_.reserve(skeleton.joints.size());
        for (std::size_t i = 0; i < skeleton.joints.size(); ++i) {
            const Joint& j = skeleton.joints[i];
            bones_.push_back(
                {j.name, static_cast<std::uint32_t>(j.channels.size()), static_cast<std::uint32_t>(offsets[i])});
            by_name_.emplace(j.name, static_cast<int>(i));
            if (!j.channels.empty()) ++required_;
        }
        channels_ = skeleton.channel_count();
        seen_.assign(bones_.size(), 0);
        seen_at_.assign(bones_.size(), 0);
    }

    std::optional<Clip> read() {
        std::string_view text = file_.text();
        begin_ = text.data();
        p_ = begin_;
        end_ = begin_ + text.size();
        while (p_ < end_ && !budget_.spent()) {
            while (p_ < end_ && is_blank(*p_)) ++p_;
            if (p_ == end_) break;
            char c = *p_;
            if (c == '\n') {
                ++p_;
            } else if (c == '#') {
                skip_line();
            } else if (c == ':') {
                header_line();
            } else if (is_digit(c) && frame_line()) {
                // read
            } else if (frames_ == 0) {
                if (!before_first_reported_) {
                    std::string_view word = word_at(p_);
                    error("E309", word, fmt::format("expected a frame number, found '{}'", word))
                        .notes.push_back({"a frame starts with a line holding only its number, from 1", std::nullopt});
                    before_first_reported_ = true;
                }
                skip_line();
            } else {
                bone_line();
            }
        }
        if (budget_.spent()) return std::nullopt;
        finish_frame(true);
        if (frames_ == 0) error("E308", Span{file_size(), file_size()}, "no frames");
        if (budget_.count() > 0 || budget_.spent()) return std::nullopt;

        Clip clip;
        clip.frame_time = 1.0 / options_.rate;
        clip.frames = frames_;
        clip.channels = channels_;
        if (!options_.keep_values) return clip;  // checked, not kept: no values
        values_.resize(frames_ * channels_);
        clip.values = std::move(values_);
        if (radians_) {
            std::vector<std::size_t> rotations;
            std::vector<std::size_t> offsets = skeleton_.channel_offsets();
            for (std::size_t j = 0; j < skeleton_.joints.size(); ++j)
                for (std::size_t k = 0; k < skeleton_.joints[j].channels.size(); ++k)
                    if (is_rotation(skeleton_.joints[j].channels[k])) rotations.push_back(offsets[j] + k);
            for (std::size_t f = 0; f < clip.frames; ++f)
                for (std::size_t c : rotations) clip.at(f, c) *= degrees_per_radian;
        }
        return clip;
    }

private:
    const SourceFile& file_;
    const Skeleton& skeleton_;
    Diagnostics& diag_;
    AmcReadOptions options_;

    std::vector<Bone> bones_;
    std::unordered_map<std::string_view, int> by_name_;
    std::size_t required_ = 0;  // bones with dof: one line each per frame
    std::size_t channels_ = 0;

    const char* begin_ = nullptr;
    const char* p_ = nullptr;
    const char* end_ = nullptr;

    ErrorBudget budget_{diag_};

    bool radians_ = false;
    std::string_view angle_unit_;  // the first :DEGREES or :RADIANS line
    bool before_first_reported_ = false;

    std::vector<double> values_;
    std::size_t frames_ = 0;
    std::uint64_t frame_number_ = 0;  // as written, of the current frame
    std::string_view frame_word_;     // its number
    std::uint32_t serial_ = 0;        // 1 for the first frame read
    std::size_t seen_count_ = 0;      // bones with dof given in this frame
    bool frame_bad_ = false;          // a problem in this frame: no missing-bone check
    std::size_t line_in_frame_ = 0;
    std::vector<std::uint32_t> seen_;     // serial of the frame a bone was last given in
    std::vector<std::uint32_t> seen_at_;  // offset of its name there
    std::vector<int> order_;              // bones in the order of the previous frame

    std::uint32_t file_size() const { return static_cast<std::uint32_t>(end_ - begin_); }
    std::uint32_t at(const char* q) const { return static_cast<std::uint32_t>(q - begin_); }
    Span span(std::string_view piece) const { return {at(piece.data()), at(piece.data() + piece.size())}; }

    Diagnostic& error(const char* code, std::string_view where, std::string message) {
        return error(code, span(where), std::move(message));
    }
    Diagnostic& error(const char* code, Span where, std::string message) {
        frame_bad_ = true;
        return budget_.error(code, where, std::move(message));
    }

    void skip_line() {
        const void* nl = std::memchr(p_, '\n', static_cast<std::size_t>(end_ - p_));
        p_ = nl ? static_cast<const char*>(nl) + 1 : end_;
    }

    // The word starting at q (up to a blank or the line's end).
    std::string_view word_at(const char* q) const {
        const char* e = q;
        while (e < end_ && !is_blank(*e) && *e != '\n') ++e;
        return {q, static_cast<std::size_t>(e - q)};
    }

    // Skips blanks; true if the line goes on (p_ at a word).
    bool more_on_line() {
        while (p_ < end_ && is_blank(*p_)) ++p_;
        return p_ < end_ && *p_ != '\n';
    }

    // Reports words left on the line (after `what`) and skips the line.
    void no_more(std::string_view what) {
        if (more_on_line()) {
            std::string_view word = word_at(p_);
            error("E311", word, fmt::format("unexpected '{}' after {}", word, what));
        }
        skip_line();
    }

    // ---- header ---------------------------------------------------------------

    void header_line() {
        std::string_view word = word_at(p_);
        p_ += word.size();
        if (frames_ > 0) {
            error("E310", word, fmt::format("header line '{}' after the first frame", word));
            skip_line();
            return;
        }
        bool degrees = equals_ignoring_case(word, ":DEGREES");
        if (degrees || equals_ignoring_case(word, ":RADIANS")) {
            if (!angle_unit_.empty() && (degrees == radians_)) {
                error("E310", word, fmt::format("'{}' conflicts with '{}'", word, angle_unit_))
                    .notes.push_back({"angle unit given here", span(angle_unit_)});
            } else if (angle_unit_.empty()) {
                angle_unit_ = word;
                radians_ = !degrees;
            }
        } else if (!equals_ignoring_case(word, ":FULLY-SPECIFIED")) {
            error("E310", word, fmt::format("unknown header line '{}'", word))
                .notes.push_back({"header lines are :FULLY-SPECIFIED, :DEGREES and :RADIANS", std::nullopt});
            skip_line();
            return;
        }
        no_more(fmt::format("'{}'", word));
    }

    // ---- frames ---------------------------------------------------------------

    // A line holding only a whole number starts a frame; false (nothing read)
    // if the first word is not all digits.
    bool frame_line() {
        std::string_view word = word_at(p_);
        for (char c : word)
            if (!is_digit(c)) return false;
        finish_frame(false);
        std::uint64_t n = 0;
        auto [e, ec] = std::from_chars(word.data(), word.data() + word.size(), n);
        (void)e;
        ++frames_;
        ++serial_;
        values_.resize(options_.keep_values ? frames_ * channels_ : channels_);
        frame_word_ = word;
        seen_count_ = 0;
        line_in_frame_ = 0;
        frame_bad_ = false;
        std::uint64_t expected = frames_ == 1 ? 1 : frame_number_ + 1;
        if (ec != std::errc()) {
            error("E302", word, fmt::format("bad frame number '{}'", word));
            n = expected;
        } else if (n != expected) {
            error("E304", word, fmt::format("frame {} out of sequence: expected {}", n, expected))
                .notes.push_back({"frames are numbered 1, 2, 3, ...", std::nullopt});
        }
        frame_number_ = n;
        p_ += word.size();
        no_more("the frame number");
        return true;
    }

    // The end of a frame: every bone with dof must have had its line.
    void finish_frame(bool last) {
        if (frames_ == 0 || frame_bad_ || seen_count_ >= required_) return;
        std::size_t missing = 0;
        std::string_view first;
        for (std::size_t i = 0; i < bones_.size(); ++i)
            if (bones_[i].count > 0 && seen_[i] != serial_) {
                if (missing++ == 0) first = bones_[i].name;
            }
        std::string more = missing > 1 ? fmt::format(" (and {} more)", missing - 1) : "";
        if (last)
            error("E307", frame_word_,
                  fmt::format("last frame {} is incomplete: no line for bone '{}'{}", frame_number_, first, more))
                .notes.push_back({"the file may be truncated", std::nullopt});
        else
            error("E306", frame_word_, fmt::format("frame {} has no line for bone '{}'{}", frame_number_, first, more))
                .notes.push_back({"every bone with dof has one line in every frame", std::nullopt});
    }

    // The span from `from` to the last word of the line.
    Span rest_of_line(const char* from) const {
        const char* nl = static_cast<const char*>(std::memchr(from, '\n', static_cast<std::size_t>(end_ - from)));
        const char* e = nl ? nl : end_;
        while (e > from && is_blank(e[-1])) --e;
        return {at(from), at(e)};
    }

    std::size_t words_left() {
        std::size_t n = 0;
        while (more_on_line()) {
            ++n;
            p_ += word_at(p_).size();
        }
        return n;
    }

    void bone_line() {
        const char* name_begin = p_;
        while (p_ < end_ && !is_blank(*p_) && *p_ != '\n') ++p_;
        std::string_view name(name_begin, static_cast<std::size_t>(p_ - name_begin));

        int index = -1;
        if (line_in_frame_ < order_.size()) {
            int guess = order_[line_in_frame_];
            if (bones_[guess].name == name) index = guess;
        }
        if (index < 0) {
            auto it = by_name_.find(name);
            if (it == by_name_.end()) {
                error("E300", name, fmt::format("bone '{}' is not in the skeleton", name));
                skip_line();
                return;
            }
            index = it->second;
        }
        if (seen_[index] == serial_) {
            error("E305", name, fmt::format("bone '{}' given twice in frame {}", name, frame_number_))
                .notes.push_back({"first given here",
                                  Span{seen_at_[index], seen_at_[index] + static_cast<std::uint32_t>(name.size())}});
            skip_line();
            return;
        }
        seen_[index] = serial_;
        seen_at_[index] = at(name_begin);
        if (line_in_frame_ < order_.size()) order_[line_in_frame_] = index;
        else order_.push_back(index);
        ++line_in_frame_;

        const Bone& bone = bones_[index];
        if (bone.count > 0) ++seen_count_;
        double* out = values_.data() + (options_.keep_values ? (frames_ - 1) * channels_ : 0) + bone.offset;
        for (std::uint32_t i = 0; i < bone.count; ++i) {
            while (p_ < end_ && is_blank(*p_)) ++p_;
            if (p_ == end_) {  // the file ends inside the line
                error("E307", rest_of_line(name_begin),
                      fmt::format("the file ends inside frame {}: bone '{}' has {} of {}", frame_number_, name, i,
                                  plural(bone.count, "value", "values")))
                    .notes.push_back({"the file may be truncated", std::nullopt});
                return;
            }
            if (p_ == end_ || *p_ == '\n') {
                error("E301", rest_of_line(name_begin),
                      fmt::format("bone '{}' takes {}, found {}", name, plural(bone.count, "value", "values"), i));
                return;
            }
            double v;
            if (const char* stop = scan_plain_decimal(p_, end_, v);
                stop && (stop == end_ || is_blank(*stop) || *stop == '\n')) {
                out[i] = v;  // the common case, as from_chars reads it
                p_ = stop;
                continue;
            }
            auto [e, ec] = std::from_chars(p_, end_, v);
            if (ec == std::errc() && (e == end_ || is_blank(*e) || *e == '\n') && std::isfinite(v)) {
                out[i] = v;
                p_ = e;
                continue;
            }
            if (!value_slow(out[i])) {
                skip_line();
                return;
            }
        }
        if (more_on_line()) {
            std::size_t found = bone.count + words_left();
            error("E301", rest_of_line(name_begin),
                  fmt::format("bone '{}' takes {}, found {}", name, plural(bone.count, "value", "values"), found));
        }
        skip_line();
    }

    // A value from_chars did not take as it stands: '+' signs, non-numbers,
    // nan and inf. False after reporting it.
    bool value_slow(double& out) {
        std::string_view word = word_at(p_);
        std::string_view digits = word;
        if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-' && digits[1] != '+') digits.remove_prefix(1);
        double v = 0;
        auto [e, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
        if (e != digits.data() + digits.size() || (ec != std::errc() && ec != std::errc::result_out_of_range)) {
            error("E302", word, fmt::format("bad number '{}'", word));
            return false;
        }
        if (ec == std::errc::result_out_of_range) {
            error("E303", word, fmt::format("value out of range: '{}'", word));
            return false;
        }
        if (!std::isfinite(v)) {
            error("E303", word, fmt::format("value is not finite: '{}'", word));
            return false;
        }
        out = v;
        p_ += word.size();
        return true;
    }
};

}  // namespace

std::optional<Clip> read_amc(const SourceFile& file, const Skeleton& skeleton, Diagnostics& diagnostics,
                             const AmcReadOptions& options) {
    return AmcReader(file, skeleton, diagnostics, options).read();
}

}  // namespace hal::runtime
