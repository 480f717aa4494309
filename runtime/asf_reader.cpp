// Acclaim ASF → Skeleton. The file is read line by line (LF, CRLF or mixed;
// any bytes, UTF-8 not required); every problem is a diagnostic E200–E224
// (docs/formats.md), at most 20 per file. The model mapping (bone → joint,
// axis → pre, units) is described in skeleton.hpp and docs/formats.md.
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "diagnostics/error_budget.hpp"
#include "runtime/acclaim.hpp"

namespace hal::runtime {
namespace {

constexpr double degrees_per_radian = 180.0 / 3.14159265358979323846;

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// The words of a line, split at blanks.
std::vector<std::string_view> split_words(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && is_blank(line[i])) ++i;
        std::size_t start = i;
        while (i < line.size() && !is_blank(line[i])) ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

// Limits text: blanks separate words, and '(' and ')' are words of their own.
std::vector<std::string_view> split_limit_words(std::string_view text) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < text.size()) {
        char c = text[i];
        if (is_blank(c)) {
            ++i;
        } else if (c == '(' || c == ')') {
            out.push_back(text.substr(i, 1));
            ++i;
        } else {
            std::size_t start = i;
            while (i < text.size() && !is_blank(text[i]) && text[i] != '(' && text[i] != ')') ++i;
            out.push_back(text.substr(start, i - start));
        }
    }
    return out;
}

enum class NumberRead { ok, bad, infinite };

// A decimal number with an optional sign ('+' too) and exponent; inf and
// -inf are read (and reported as `infinite`), nan is bad.
NumberRead read_double(std::string_view word, double& value) {
    std::string_view digits = word;
    if (!digits.empty() && digits[0] == '+') {
        digits.remove_prefix(1);
        if (!digits.empty() && digits[0] == '-') return NumberRead::bad;
    }
    if (digits.empty()) return NumberRead::bad;
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec != std::errc() || end != digits.data() + digits.size()) return NumberRead::bad;
    if (std::isnan(value)) return NumberRead::bad;
    if (std::isinf(value)) return NumberRead::infinite;
    return NumberRead::ok;
}

std::string plural(std::size_t n, std::string_view one, std::string_view many) {
    return fmt::format("{} {}", n, n == 1 ? one : many);
}

enum class Section { none, version, name, units, documentation, root, bonedata, hierarchy, skin, unknown };

struct SectionName {
    std::string_view keyword;
    Section section;
};
constexpr SectionName section_names[] = {
    {":version", Section::version},     {":name", Section::name},
    {":units", Section::units},         {":documentation", Section::documentation},
    {":root", Section::root},           {":bonedata", Section::bonedata},
    {":hierarchy", Section::hierarchy}, {":skin", Section::skin},
};

// One bone as written, before the hierarchy is known. A field that was
// present but wrong has its `*_seen` set and no value: no "missing" error.
struct BoneDraft {
    std::string_view begin;  // the 'begin' word
    std::string_view name;
    int id = 0;
    Eigen::Vector3d direction = Eigen::Vector3d::Zero();
    double length = 0;
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    std::string_view axis_order = "XYZ";
    std::vector<ChannelType> dof;
    std::vector<std::pair<double, double>> limits;
    std::map<std::string_view, std::string_view> fields;  // field name → its first word
    std::string_view dof_word, limits_word;
    bool dof_ok = true, limits_ok = true;
    bool has_limits = false;

    // limits being read: 0 expects '(', 1 the lower, 2 the upper, 3 ')'
    int limit_state = 0;
    double limit_lo = 0;
    std::string_view last_limit_word;
};

struct HierarchyLine {
    std::string_view parent;
    std::vector<std::string_view> children;
};

class AsfReader {
public:
    AsfReader(const SourceFile& file, Diagnostics& diagnostics) : file_(file), diag_(diagnostics) {}

    std::optional<Skeleton> read() {
        std::string_view text = file_.text();
        std::size_t pos = 0;
        while (pos <= text.size() && !budget_.spent()) {
            std::size_t nl = text.find('\n', pos);
            std::size_t stop = nl == std::string_view::npos ? text.size() : nl;
            std::string_view line = text.substr(pos, stop - pos);
            if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
            read_line(line);
            if (nl == std::string_view::npos) break;
            pos = nl + 1;
        }
        if (budget_.spent()) return std::nullopt;
        finish_section();
        if (budget_.spent()) return std::nullopt;
        return assemble();
    }

private:
    const SourceFile& file_;
    Diagnostics& diag_;
    ErrorBudget budget_{diag_};

    Section section_ = Section::none;
    std::map<Section, std::string_view> sections_seen_;

    // :units
    double length_unit_ = 1;
    bool radians_ = false;
    std::map<std::string_view, std::string_view> unit_fields_;

    // :root
    std::string_view root_keyword_;
    std::map<std::string_view, std::string_view> root_fields_;
    std::vector<ChannelType> root_channels_;
    std::string root_order_text_;
    std::string_view root_axis_ = "XYZ";
    Eigen::Vector3d root_position_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d root_orientation_ = Eigen::Vector3d::Zero();
    bool root_order_ok_ = true;

    // :bonedata
    std::vector<BoneDraft> bones_;
    bool unreadable_name_ = false;  // a bad 'name' line: an "undefined" bone may be that one
    bool in_bone_ = false;
    bool limits_open_ = false;  // the last field of the current bone was 'limits'

    // :hierarchy
    std::vector<HierarchyLine> hierarchy_;
    std::string_view hierarchy_begin_;
    bool hierarchy_open_ = false;

    Span span(std::string_view piece) const {
        std::uint32_t begin = file_.offset_of(piece);
        return {begin, begin + static_cast<std::uint32_t>(piece.size())};
    }

    Diagnostic& error(const char* code, std::string_view where, std::string message) {
        return error(code, span(where), std::move(message));
    }
    Diagnostic& error(const char* code, Span where, std::string message) {
        return budget_.error(code, where, std::move(message));
    }

    // ---- lines --------------------------------------------------------------

    void read_line(std::string_view line) {
        std::size_t first = 0;
        while (first < line.size() && is_blank(line[first])) ++first;
        if (first == line.size()) return;  // blank
        if (line[first] == '#') return;    // comment
        if (line[first] == ':') {
            start_section(line.substr(first));
            return;
        }
        std::vector<std::string_view> w = split_words(line);
        switch (section_) {
            case Section::none:
                error("E224", w[0], fmt::format("unexpected '{}' before the first section", w[0]));
                break;
            case Section::version:
            case Section::name:
            case Section::documentation:
            case Section::skin:
            case Section::unknown: break;  // free text, or already reported
            case Section::units: units_line(w); break;
            case Section::root: root_line(w); break;
            case Section::bonedata: bonedata_line(line.substr(first), w); break;
            case Section::hierarchy: hierarchy_line(w); break;
        }
    }

    void start_section(std::string_view line) {
        finish_section();
        std::vector<std::string_view> w = split_words(line);
        std::string_view keyword = w[0];
        Section s = Section::unknown;
        for (const SectionName& n : section_names)
            if (n.keyword == keyword) s = n.section;
        section_ = s;
        if (s == Section::unknown) {
            error("E200", keyword, fmt::format("unknown section '{}'", keyword))
                .notes.push_back({"sections are :version :name :units :documentation :root :bonedata "
                                  ":hierarchy :skin",
                                  std::nullopt});
            return;
        }
        if (auto [it, fresh] = sections_seen_.emplace(s, keyword); !fresh) {
            error("E220", keyword, fmt::format("duplicate section '{}'", keyword))
                .notes.push_back({"first given here", span(it->second)});
            section_ = Section::unknown;  // skip its content
            return;
        }
        if (s == Section::root) root_keyword_ = keyword;
        bool free_text =
            s == Section::version || s == Section::name || s == Section::documentation || s == Section::skin;
        if (!free_text && w.size() > 1) error("E224", w[1], fmt::format("unexpected '{}' after '{}'", w[1], keyword));
    }

    void finish_section() {
        if (section_ == Section::bonedata && in_bone_) {
            BoneDraft& b = bones_.back();
            error("E212", b.begin, "'begin' without 'end'");
            finish_bone();
        }
        if (section_ == Section::hierarchy && hierarchy_open_) {
            error("E212", hierarchy_begin_, "'begin' without 'end'");
            hierarchy_open_ = false;
        }
        if (section_ == Section::root) finish_root();
        section_ = Section::none;
    }

    // ---- field helpers --------------------------------------------------------

    // Records field `w[0]` in `seen`; false (after E205) if it was there already.
    bool first_time(std::map<std::string_view, std::string_view>& seen, std::string_view word) {
        auto [it, fresh] = seen.emplace(word, word);
        if (!fresh)
            error("E205", word, fmt::format("duplicate '{}'", word))
                .notes.push_back({"first given here", span(it->second)});
        return fresh;
    }

    // Whether field w[0] has exactly `n` values (else E202).
    bool arity(const std::vector<std::string_view>& w, std::size_t n, const char* example = nullptr) {
        if (w.size() - 1 == n) return true;
        std::string_view where = w.size() - 1 > n ? w[n + 1] : w[0];
        Diagnostic& d = error("E202", where,
                              fmt::format("'{}' takes {}, found {}", w[0], plural(n, "value", "values"), w.size() - 1));
        if (example) d.notes.push_back({example, std::nullopt});
        return false;
    }

    // A finite number, else E201 (false).
    bool number(std::string_view word, double& value) {
        NumberRead r = read_double(word, value);
        if (r == NumberRead::ok) return true;
        Diagnostic& d = error("E201", word, fmt::format("bad number '{}'", word));
        if (r == NumberRead::infinite) d.notes.push_back({"only limits may be inf or -inf", std::nullopt});
        return false;
    }

    bool numbers(const std::vector<std::string_view>& w, std::size_t from, Eigen::Vector3d& v) {
        bool ok = true;
        for (int i = 0; i < 3; ++i) ok = number(w[from + i], v[i]) && ok;
        return ok;
    }

    bool axis_order(std::string_view word) {
        if (RotationOrder::from_name(word)) return true;
        error("E206", word, fmt::format("bad axis order '{}'", word))
            .notes.push_back({"an axis order is three distinct letters X, Y, Z, e.g. XYZ", std::nullopt});
        return false;
    }

    // ---- :units ---------------------------------------------------------------

    void units_line(const std::vector<std::string_view>& w) {
        std::string_view key = w[0];
        if (key != "mass" && key != "length" && key != "angle") {
            error("E203", key, fmt::format("unknown field '{}' in ':units'", key))
                .notes.push_back({"':units' has mass, length and angle", std::nullopt});
            return;
        }
        if (!first_time(unit_fields_, key) || !arity(w, 1)) return;
        if (key == "angle") {
            if (w[1] == "deg") radians_ = false;
            else if (w[1] == "rad") radians_ = true;
            else
                error("E221", w[1], fmt::format("unknown angle unit '{}'", w[1]))
                    .notes.push_back({"the angle unit is deg or rad", std::nullopt});
            return;
        }
        double v = 0;
        if (!number(w[1], v)) return;
        if (key == "length") {
            if (v <= 0) error("E221", w[1], "the length unit must be above 0");
            else length_unit_ = v;
        }
    }

    // ---- :root ----------------------------------------------------------------

    void root_line(const std::vector<std::string_view>& w) {
        std::string_view key = w[0];
        if (key == "order") {
            if (!first_time(root_fields_, key)) return;
            for (std::size_t i = 1; i < w.size(); ++i) {
                std::string_view name = w[i];
                std::optional<ChannelType> t;
                if (name.size() == 2) {
                    char kind = static_cast<char>(name[0] & ~0x20), axis = static_cast<char>(name[1] & ~0x20);
                    if ((kind == 'T' || kind == 'R') && axis >= 'X' && axis <= 'Z')
                        t = static_cast<ChannelType>((kind == 'R' ? 3 : 0) + (axis - 'X'));
                }
                if (!t) {
                    error("E207", name, fmt::format("unknown root channel '{}'", name))
                        .notes.push_back({"root channels are TX TY TZ RX RY RZ", std::nullopt});
                    root_order_ok_ = false;
                    continue;
                }
                bool dup = false;
                for (ChannelType c : root_channels_) dup = dup || c == *t;
                if (dup) {
                    error("E209", name, fmt::format("duplicate root channel '{}'", name));
                    root_order_ok_ = false;
                    continue;
                }
                root_channels_.push_back(*t);
                if (!root_order_text_.empty()) root_order_text_ += ' ';
                root_order_text_ += name;
            }
        } else if (key == "axis") {
            if (!first_time(root_fields_, key) || !arity(w, 1)) return;
            if (axis_order(w[1])) root_axis_ = w[1];
        } else if (key == "position" || key == "orientation") {
            if (!first_time(root_fields_, key) || !arity(w, 3)) return;
            numbers(w, 1, key == "position" ? root_position_ : root_orientation_);
        } else {
            error("E203", key, fmt::format("unknown field '{}' in ':root'", key))
                .notes.push_back({"':root' has order, axis, position and orientation", std::nullopt});
        }
    }

    void finish_root() {
        for (std::string_view field : {"order", "axis"})
            if (!root_fields_.count(field)) error("E204", root_keyword_, fmt::format("':root' has no '{}'", field));
    }

    // ---- :bonedata ------------------------------------------------------------

    void bonedata_line(std::string_view line, const std::vector<std::string_view>& w) {
        std::string_view key = w[0];
        if (key == "begin") {
            if (in_bone_) {
                error("E212", bones_.back().begin, "'begin' without 'end'");
                finish_bone();
            }
            if (w.size() > 1) error("E224", w[1], fmt::format("unexpected '{}' after 'begin'", w[1]));
            bones_.emplace_back();
            bones_.back().begin = key;
            in_bone_ = true;
            limits_open_ = false;
            return;
        }
        if (key == "end") {
            if (!in_bone_) {
                error("E213", key, "'end' without 'begin'");
                return;
            }
            if (w.size() > 1) error("E224", w[1], fmt::format("unexpected '{}' after 'end'", w[1]));
            finish_bone();
            return;
        }
        if (!in_bone_) {
            error("E213", key, fmt::format("expected 'begin', found '{}'", key))
                .notes.push_back({"each bone is a 'begin' ... 'end' block", std::nullopt});
            return;
        }
        BoneDraft& b = bones_.back();
        // limits go on over the following lines until the next field
        if (limits_open_ && !is_bone_field(key)) {
            limit_words(b, line);
            return;
        }
        close_limits(b);
        if (key[0] == '(') {
            error("E211", key, "limit pair without 'limits'");
            return;
        }
        bone_field(b, line, w);
    }

    static bool is_bone_field(std::string_view word) {
        static constexpr std::string_view known[] = {"id",  "name",   "direction", "length", "axis",
                                                     "dof", "limits", "bodymass",  "cofmass"};
        for (std::string_view k : known)
            if (k == word) return true;
        return false;
    }

    void bone_field(BoneDraft& b, std::string_view line, const std::vector<std::string_view>& w) {
        std::string_view key = w[0];
        if (!is_bone_field(key)) {
            error("E203", key, fmt::format("unknown field '{}' in bone", key))
                .notes.push_back({"a bone has id, name, direction, length, axis, dof, limits, bodymass "
                                  "and cofmass",
                                  std::nullopt});
            return;
        }
        if (!first_time(b.fields, key)) {
            if (key == "limits") {  // its pairs are read and dropped
                b.limits_ok = false;
                limits_open_ = true;
            }
            return;
        }
        if (key == "id") {
            if (!arity(w, 1)) return;
            auto [end, ec] = std::from_chars(w[1].data(), w[1].data() + w[1].size(), b.id);
            if (ec != std::errc() || end != w[1].data() + w[1].size())
                error("E201", w[1], fmt::format("bad number '{}'", w[1]))
                    .notes.push_back({"a bone id is a whole number", std::nullopt});
        } else if (key == "name") {
            if (arity(w, 1)) b.name = w[1];
            else unreadable_name_ = true;
        } else if (key == "direction") {
            if (arity(w, 3)) numbers(w, 1, b.direction);
        } else if (key == "length") {
            if (arity(w, 1) && number(w[1], b.length) && b.length < 0)
                error("E223", w[1], "bone length must not be negative");
        } else if (key == "axis") {
            if (!arity(w, 4, "e.g. 'axis 0 0 20 XYZ': three angles and an axis order")) return;
            numbers(w, 1, b.axis);
            if (axis_order(w[4])) b.axis_order = w[4];
        } else if (key == "dof") {
            b.dof_word = key;
            if (w.size() == 1) {
                error("E202", key, "'dof' takes at least 1 value, found 0");
                b.dof_ok = false;
            }
            for (std::size_t i = 1; i < w.size(); ++i) dof_name(b, w[i]);
        } else if (key == "limits") {
            b.limits_word = key;
            b.has_limits = true;
            limits_open_ = true;
            std::size_t after = file_.offset_of(key) + key.size() - file_.offset_of(line);
            limit_words(b, line.substr(after));
        } else {  // bodymass, cofmass: read and not kept
            double v = 0;
            if (arity(w, 1)) number(w[1], v);
        }
    }

    void dof_name(BoneDraft& b, std::string_view name) {
        std::optional<ChannelType> t = channel_from_asf_name(name);
        if (!t) {
            b.dof_ok = false;
            if (name == "l" || name == "L") {
                error("E208", name, "dof 'l' (bone stretch) is not supported")
                    .notes.push_back({"hal reads rotation (rx ry rz) and translation (tx ty tz) dof", std::nullopt});
            } else {
                error("E207", name, fmt::format("unknown dof '{}'", name))
                    .notes.push_back({"dof names are rx ry rz tx ty tz", std::nullopt});
            }
            return;
        }
        for (ChannelType c : b.dof)
            if (c == *t) {
                error("E209", name, fmt::format("duplicate dof '{}'", name));
                b.dof_ok = false;
                return;
            }
        b.dof.push_back(*t);
    }

    // Feeds limit words "( lo hi )" to the bone's limit state.
    void limit_words(BoneDraft& b, std::string_view text) {
        if (!b.limits_ok) return;
        for (std::string_view word : split_limit_words(text)) {
            b.last_limit_word = word;
            switch (b.limit_state) {
                case 0:
                    if (word != "(") return limit_error(b, word, "'('");
                    b.limit_state = 1;
                    break;
                case 1:
                case 2: {
                    if (word == "(" || word == ")") return limit_error(b, word, "a number");
                    double v = 0;
                    NumberRead r = read_double(word, v);
                    if (r == NumberRead::bad) {
                        error("E201", word, fmt::format("bad number '{}'", word));
                        b.limits_ok = false;
                        return;
                    }
                    if (b.limit_state == 1) {
                        b.limit_lo = v;
                        b.limit_state = 2;
                    } else {
                        b.limits.emplace_back(b.limit_lo, v);
                        b.limit_state = 3;
                    }
                    break;
                }
                case 3:
                    if (word != ")") return limit_error(b, word, "')'");
                    b.limit_state = 0;
                    break;
            }
        }
    }

    void limit_error(BoneDraft& b, std::string_view word, std::string_view expected) {
        error("E211", word, fmt::format("bad limits: expected {}, found '{}'", expected, word))
            .notes.push_back({"limits are one '(lo hi)' pair per dof", std::nullopt});
        b.limits_ok = false;
    }

    // Ends the current limits field; an unfinished pair is an error.
    void close_limits(BoneDraft& b) {
        if (!limits_open_) return;
        limits_open_ = false;
        if (b.limits_ok && b.limit_state != 0) {
            std::string_view where = b.last_limit_word.empty() ? b.limits_word : b.last_limit_word;
            error("E211", where, "bad limits: unfinished '(lo hi)' pair");
            b.limits_ok = false;
        }
    }

    void finish_bone() {
        BoneDraft& b = bones_.back();
        close_limits(b);
        in_bone_ = false;
        if (!b.fields.count("name")) {
            error("E204", b.begin, "bone has no 'name'");
            unreadable_name_ = true;
            return;
        }
        if (b.name.empty()) return;  // a bad 'name' line, reported
        std::string_view where = b.name;
        for (std::string_view field : {"direction", "length", "axis"})
            if (!b.fields.count(field)) error("E204", where, fmt::format("bone '{}' has no '{}'", b.name, field));
        if (b.has_limits && b.limits_ok && b.dof_ok && b.limits.size() != b.dof.size())
            error("E210", b.limits_word,
                  fmt::format("bone '{}' has {} dof but {}", b.name, b.dof.size(),
                              plural(b.limits.size(), "limit", "limits")))
                .notes.push_back({"limits are one '(lo hi)' pair per dof", std::nullopt});
    }

    // ---- :hierarchy -----------------------------------------------------------

    void hierarchy_line(const std::vector<std::string_view>& w) {
        if (w[0] == "begin") {
            if (hierarchy_open_ || !hierarchy_begin_.empty())
                error("E224", w[0], "unexpected second 'begin' in ':hierarchy'");
            else hierarchy_begin_ = w[0];
            hierarchy_open_ = true;
            if (w.size() > 1) error("E224", w[1], fmt::format("unexpected '{}' after 'begin'", w[1]));
            return;
        }
        if (w[0] == "end") {
            if (!hierarchy_open_) error("E213", w[0], "'end' without 'begin'");
            else if (w.size() > 1) error("E224", w[1], fmt::format("unexpected '{}' after 'end'", w[1]));
            hierarchy_open_ = false;
            return;
        }
        hierarchy_.push_back({w[0], {w.begin() + 1, w.end()}});
    }

    // ---- the skeleton -------------------------------------------------------------

    std::optional<Skeleton> assemble() {
        if (!sections_seen_.count(Section::root)) error("E219", Span{0, 0}, "missing ':root' section");

        // names
        std::unordered_map<std::string_view, int> index;
        for (std::size_t i = 0; i < bones_.size(); ++i) {
            const BoneDraft& b = bones_[i];
            if (b.name.empty()) continue;
            if (b.name == "root") {
                error("E222", b.name, "bone name 'root' is reserved for the root");
                continue;
            }
            if (auto [it, fresh] = index.emplace(b.name, static_cast<int>(i)); !fresh)
                error("E214", b.name, fmt::format("bone '{}' defined twice", b.name))
                    .notes.push_back({"first defined here", span(bones_[it->second].name)});
        }

        // parents: -1 the root, -2 none yet
        constexpr int root = -1, none = -2;
        std::vector<int> parent(bones_.size(), none);
        std::vector<std::string_view> parent_word(bones_.size());  // the child word that set it
        std::vector<std::vector<int>> children(bones_.size());
        std::vector<int> root_children;
        bool undefined = false;
        auto lookup = [&](std::string_view name, int& out) {
            if (name == "root") {
                out = root;
                return true;
            }
            auto it = index.find(name);
            if (it != index.end()) {
                out = it->second;
                return true;
            }
            undefined = true;
            if (unreadable_name_) return false;
            error("E215", name, fmt::format("bone '{}' is not defined", name))
                .notes.push_back(
                    {"every bone in ':hierarchy' needs a 'begin' ... 'end' block in ':bonedata'", std::nullopt});
            return false;
        };
        for (const HierarchyLine& line : hierarchy_) {
            int p = none;
            bool parent_ok = lookup(line.parent, p);
            for (std::string_view child : line.children) {
                int c = none;
                if (!lookup(child, c)) continue;
                if (c == root) {
                    error("E216", child, "'root' cannot have a parent");
                    continue;
                }
                if (parent[c] != none) {
                    error("E216", child, fmt::format("bone '{}' has two parents", child))
                        .notes.push_back({"first made a child here", span(parent_word[c])});
                    continue;
                }
                if (!parent_ok) continue;
                parent[c] = p;
                parent_word[c] = child;
                (p == root ? root_children : children[p]).push_back(c);
            }
        }
        bool has_hierarchy = sections_seen_.count(Section::hierarchy) > 0;
        if (!has_hierarchy && !index.empty()) error("E219", Span{0, 0}, "missing ':hierarchy' section");

        // joints: depth first from the root, children in :hierarchy order
        std::vector<int> order;
        std::vector<bool> reached(bones_.size(), false);
        std::vector<int> stack(root_children.rbegin(), root_children.rend());
        while (!stack.empty()) {
            int b = stack.back();
            stack.pop_back();
            reached[b] = true;
            order.push_back(b);
            stack.insert(stack.end(), children[b].rbegin(), children[b].rend());
        }

        // bones not reached: without a parent, or in (or below) a cycle
        std::vector<int> state(bones_.size(), 0);  // 0 unvisited, 1 on the current path, 2 done
        for (std::size_t i = 0; i < bones_.size(); ++i) {
            const BoneDraft& b = bones_[i];
            if (reached[i] || b.name.empty() || b.name == "root" || index.at(b.name) != static_cast<int>(i)) continue;
            if (parent[i] == none) {
                if (has_hierarchy && !undefined)
                    error("E218", b.name, fmt::format("bone '{}' is not in ':hierarchy'", b.name));
                continue;
            }
            std::vector<int> path;
            int at = static_cast<int>(i);
            while (at >= 0 && !reached[at] && state[at] == 0) {
                state[at] = 1;
                path.push_back(at);
                at = parent[at];
            }
            if (at >= 0 && state[at] == 1) {  // a new cycle through `at`
                // path runs child → parent; `down` runs parent → child, starting at the
                // bone whose link (its word as a child in :hierarchy) comes last: the
                // link that closes the cycle, where it is reported
                std::vector<int> down(path.rbegin(), std::find(path.rbegin(), path.rend(), at) + 1);
                auto closing = std::max_element(down.begin(), down.end(), [&](int x, int y) {
                    return file_.offset_of(parent_word[x]) < file_.offset_of(parent_word[y]);
                });
                std::rotate(down.begin(), closing, down.end());
                std::string chain;
                for (int k : down) chain += fmt::format("{} -> ", bones_[k].name);
                chain += bones_[down.front()].name;
                error("E217", parent_word[down.front()], fmt::format("cycle in ':hierarchy': {}", chain));
            }
            for (int k : path) state[k] = 2;
        }

        if (budget_.count() > 0 || budget_.spent()) return std::nullopt;
        return build(order, parent);
    }

    Skeleton build(const std::vector<int>& order, const std::vector<int>& parent) const {
        double to_degrees = radians_ ? degrees_per_radian : 1;
        Skeleton s;
        s.source = Skeleton::Source::asf;
        s.metres_per_unit = 0.0254 / length_unit_;
        s.asf_root_order = root_order_text_;
        s.asf_root_axis = std::string(root_axis_);

        Joint r;
        r.name = "root";
        r.offset = root_position_;
        r.channels = root_channels_;
        r.rotation_order = product_order(root_axis_);
        r.pre = rotation_matrix(r.rotation_order, reversed(root_orientation_ * to_degrees));
        s.joints.push_back(std::move(r));

        std::vector<int> joint_of(bones_.size(), -1);
        for (int b : order) {
            const BoneDraft& d = bones_[b];
            joint_of[b] = static_cast<int>(s.joints.size());
            Joint j;
            j.name = std::string(d.name);
            j.parent = parent[b] < 0 ? 0 : joint_of[parent[b]];
            if (parent[b] >= 0) j.offset = bones_[parent[b]].length * bones_[parent[b]].direction;
            j.channels = d.dof;
            j.rotation_order = product_order(d.axis_order);
            AsfBone a;
            a.id = d.id;
            a.direction = d.direction;
            a.length = d.length;
            a.axis = d.axis * to_degrees;
            a.axis_order = std::string(d.axis_order);
            a.dof = d.dof;
            if (d.has_limits) {
                a.limits = d.limits;
                for (std::size_t k = 0; k < a.limits.size(); ++k)
                    if (is_rotation(a.dof[k])) {
                        a.limits[k].first *= to_degrees;
                        a.limits[k].second *= to_degrees;
                    }
            } else {
                a.limits.assign(d.dof.size(), {-INFINITY, INFINITY});
            }
            j.pre = rotation_matrix(j.rotation_order, reversed(a.axis));
            j.asf = std::move(a);
            s.joints.push_back(std::move(j));
        }
        // leaves get their tip as an end site
        std::vector<bool> has_child(s.joints.size(), false);
        for (const Joint& j : s.joints)
            if (j.parent >= 0) has_child[j.parent] = true;
        for (std::size_t i = 1; i < s.joints.size(); ++i)
            if (!has_child[i]) s.joints[i].end_site = s.joints[i].asf->length * s.joints[i].asf->direction;
        return s;
    }

    // "XYZ" (X applied first) → {Z, Y, X} in product order.
    static RotationOrder product_order(std::string_view written) {
        std::string letters(written.rbegin(), written.rend());
        return *RotationOrder::from_name(letters);
    }
    static Eigen::Vector3d reversed(const Eigen::Vector3d& v) { return {v[2], v[1], v[0]}; }
};

}  // namespace

std::optional<Skeleton> read_asf(const SourceFile& file, Diagnostics& diagnostics) {
    return AsfReader(file, diagnostics).read();
}

}  // namespace hal::runtime
