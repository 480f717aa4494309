#include "grammar/parser.hpp"

#include <fmt/format.h>

#include <cstring>

#include "diagnostics/closest_name.hpp"
#include "grammar/statement.hpp"

namespace hal {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t'; }

const char* skip_blanks(const char* p, const char* end) {
    while (p < end && is_blank(*p)) ++p;
    return p;
}

// The token starting at `p`: up to the next blank, at most 24 bytes, never
// ending inside a UTF-8 sequence.
std::string_view token_at(const char* p, const char* end) {
    const char* q = p;
    while (q < end && !is_blank(*q) && q - p < 24) ++q;
    if (q < end && !is_blank(*q))
        while (q > p && (static_cast<unsigned char>(*q) & 0xC0) == 0x80) --q;
    return {p, static_cast<std::size_t>(q - p)};
}

// How a token is quoted in a message: printable, control bytes as '?'.
std::string shown(std::string_view token) {
    std::string out;
    for (char c : token) out += static_cast<unsigned char>(c) < 0x20 || c == 0x7f ? '?' : c;
    return out;
}

class Driver {
public:
    Driver(const SourceFile& file, Diagnostics& diagnostics)
        : file_(file), diagnostics_(diagnostics) {}

    ast::Script run() {
        std::string_view text = file_.text();
        const char* p = text.data();
        const char* end = p + text.size();
        if (text.rfind("\xEF\xBB\xBF", 0) == 0) p += 3;  // a UTF-8 byte order mark
        const char* first_line = p;
        while (p < end || p == first_line) {
            const char* eol = static_cast<const char*>(std::memchr(p, '\n', end - p));
            const char* line_end = eol ? eol : end;
            const char* content_end = line_end;
            while (content_end > p && (content_end[-1] == '\r' || is_blank(content_end[-1])))
                --content_end;
            line(p, content_end);
            if (!eol) break;
            p = eol + 1;
        }
        close_open_action();
        return std::move(script_);
    }

private:
    Span span(const char* begin, const char* end) const {
        auto b = static_cast<std::uint32_t>(begin - file_.text().data());
        return {b, b + static_cast<std::uint32_t>(end - begin)};
    }

    // Reports what was expected at `where` (after any blanks: X3 reports an
    // expectation failure before skipping them) and what stands there.
    void syntax_error(const char* where, const char* end, const std::string& expected) {
        where = skip_blanks(where, end);
        std::string_view found = token_at(where, end);
        std::string message = found.empty()
            ? fmt::format("expected {}, found end of line", expected)
            : fmt::format("expected {}, found '{}'", expected, shown(found));
        diagnostics_.error("E001", span(where, where + found.size()), std::move(message));
    }

    // After a statement: nothing, or a comment. Returns false (and reports)
    // when something else is left.
    bool finish(const char* p, const char* end, ast::Text& comment, const char* expected) {
        p = skip_blanks(p, end);
        if (p < end && *p == '#') {
            comment = ast::Text(p, static_cast<std::size_t>(end - p));
            return true;
        }
        if (p == end) return true;
        syntax_error(p, end, expected);
        return false;
    }

    ast::Action* open_action() {
        if (!in_action_) return nullptr;
        return &std::get<ast::Action>(script_.items.back());
    }

    void close_open_action() {
        if (ast::Action* action = open_action()) {
            const ast::Text& kw = action->open.keyword;
            diagnostics_.error("E016", span(kw.data(), kw.data() + kw.size()),
                               action->open.name.empty()
                                   ? std::string("action has no 'end'")
                                   : fmt::format("action '{}' has no 'end'", action->open.name))
                .notes.push_back({"every action ends with a line holding 'end'", std::nullopt});
        }
        in_action_ = false;
    }

    template <class Line, class Parse>
    void header(const char* p, const char* end, Parse parse) {
        std::string_view keyword = token_at(p, end);
        if (in_action_ || seen_action_) {
            diagnostics_.error("E014", span(p, p + keyword.size()),
                               fmt::format("'{}' belongs in the header, before the first action",
                                           keyword));
            script_.rejected_headers.push_back(keyword);
            return;
        }
        Line line;
        auto error = parse(p, end, line);
        if (error) syntax_error(error->where, end, error->expected);
        if (error || !finish(p, end, line.comment, "end of line"))
            script_.rejected_headers.push_back(keyword);
        else
            script_.items.emplace_back(std::move(line));
    }

    void line(const char* begin, const char* end) {
        const char* p = skip_blanks(begin, end);
        if (p == end) {
            broken_track_ = false;
            return add_blank();
        }
        if (*p == '#') return add_comment(ast::CommentLine{ast::Text(p, end - p)});
        if (*p != '|') broken_track_ = false;
        std::string_view first = token_at(p, end);
        if (first == "hal") return header<ast::VersionLine>(p, end, grammar::parse_version);
        if (first == "rate") return header<ast::RateLine>(p, end, grammar::parse_rate);
        if (first == "skeleton") return header<ast::SkeletonLine>(p, end, grammar::parse_skeleton);
        if (first == "meta") return header<ast::MetaLine>(p, end, grammar::parse_meta);
        if (first == "import") return header<ast::ImportLine>(p, end, grammar::parse_import);
        if (first == "pair") return header<ast::PairLine>(p, end, grammar::parse_pair);
        if (first == "duration") return duration_line(p, end);
        if (first == "play" || first == "then") return play_line(p, end);
        if (first == "action") return action_line(p, end);
        if (first == "end" || first.substr(0, 4) == "end#") return end_line(p, end);
        if (*p == '|') return continuation_line(p, end);
        track_line(p, end);
    }

    void add_blank() {
        if (ast::Action* action = open_action()) action->items.emplace_back(ast::BlankLine{});
        else script_.items.emplace_back(ast::BlankLine{});
    }

    void add_comment(ast::CommentLine comment) {
        if (ast::Action* action = open_action()) action->items.emplace_back(comment);
        else script_.items.emplace_back(comment);
    }

    // A broken action line still opens an action (with no name), so its
    // tracks and its 'end' cause no second error.
    void action_line(const char* p, const char* end) {
        ast::ActionLine line;
        const char* keyword = p;
        auto error = grammar::parse_action(p, end, line);
        if (error) syntax_error(error->where, end, error->expected);
        bool clean = !error && finish(p, end, line.comment, "end of line");
        if (!clean) line = ast::ActionLine{ast::Text(keyword, 6), ast::Text(keyword + 6, 0), {}};
        close_open_action();
        script_.items.emplace_back(ast::Action{line, {}, std::nullopt, clean ? 0 : 1});
        in_action_ = seen_action_ = true;
    }

    void end_line(const char* p, const char* end) {
        ast::EndLine line{ast::Text(p, 3), {}};
        bool clean = finish(p + 3, end, line.comment, "end of line");
        ast::Action* action = open_action();
        if (!action) {
            if (clean) diagnostics_.error("E017", span(p, p + 3), "'end' without an open action");
            return;
        }
        if (clean) action->end = line;
        else ++action->unparsed_lines;
        in_action_ = false;
    }

    void track_line(const char* p, const char* end) {
        ast::Action* action = open_action();
        if (!action) {
            diagnostics_.error("E015", span(p, p + token_at(p, end).size()),
                               "track outside an action")
                .notes.push_back({"tracks go between 'action NAME' and 'end'", std::nullopt});
            return;
        }
        ast::TrackLine line;
        auto error = grammar::parse_track(p, end, line);
        if (error) syntax_error(error->where, end, error->expected);
        bool atoms = !error && boost::get<ast::AtomsBody>(&line.body.get()) != nullptr;
        if (error || !finish(p, end, line.comment, atoms ? "an atom (e.g. G 14f +3.2)" : "end of line")) {
            ++action->unparsed_lines;
            broken_track_ = true;  // its continuation lines go with it
            return;
        }
        action->items.emplace_back(ast::Track{line, {}});
    }

    // An action statement that is not a track ('duration', 'play', 'then')
    // outside an action is E015, like a track.
    ast::Action* action_for_statement(const char* p, const char* end) {
        ast::Action* action = open_action();
        if (!action)
            diagnostics_.error("E015", span(p, p + token_at(p, end).size()),
                               fmt::format("'{}' outside an action", token_at(p, end)))
                .notes.push_back({"it goes between 'action NAME' and 'end'", std::nullopt});
        return action;
    }

    void duration_line(const char* p, const char* end) {
        ast::Action* action = action_for_statement(p, end);
        if (!action) return;
        ast::DurationLine line;
        auto error = grammar::parse_duration(p, end, line);
        if (error) syntax_error(error->where, end, error->expected);
        if (error || !finish(p, end, line.comment, "end of line")) {
            ++action->unparsed_lines;
            return;
        }
        action->items.emplace_back(std::move(line));
    }

    // "play|then NAME MODIFIER..." or "play|then transition|hold DURATION MODIFIER...".
    void play_line(const char* p, const char* end) {
        ast::Action* action = action_for_statement(p, end);
        if (!action) return;
        ast::PlayLine line;
        auto error = grammar::parse_play(p, end, line);
        if (error) syntax_error(error->where, end, error->expected);
        bool timed = !error && (line.name == "transition" || line.name == "hold");
        if (!error && timed && line.duration.number.empty()) {
            syntax_error(line.name.data() + line.name.size(), end,
                         fmt::format("the {}'s duration (e.g. 0.4s)", line.name));
            error = grammar::SyntaxError{};
        } else if (!error && !timed && !line.duration.number.empty()) {
            syntax_error(line.duration.number.data(), end,
                         "a modifier (repeat, mirror, phase, speed, duration or amplitude)");
            std::optional<std::string> guess = closest_name(line.name, {"transition", "hold"});
            diagnostics_.back().notes.push_back(
                {guess ? fmt::format("did you mean '{}'?", *guess)
                       : fmt::format("to play '{}' for a given time, write 'duration {}{}'", line.name,
                                     line.duration.number, line.duration.unit),
                 std::nullopt});
            error = grammar::SyntaxError{};
        }
        if (error || !finish(p, end, line.comment, "a modifier (repeat, mirror, phase, speed, duration or amplitude)")) {
            ++action->unparsed_lines;
            return;
        }
        action->items.emplace_back(std::move(line));
    }

    // A '|' line extends the quantitative track right above it; comment lines
    // between the two become part of the track.
    void continuation_line(const char* p, const char* end) {
        ast::Continuation line;
        line.bar = ast::Text(p, 1);
        const char* q = p + 1;
        auto error = grammar::parse_atoms(q, end, line.atoms);
        if (error) syntax_error(error->where, end, error->expected);
        if (error || !finish(q, end, line.comment, "an atom (e.g. G 14f +3.2)")) {
            if (ast::Action* action = open_action()) ++action->unparsed_lines;
            broken_track_ = true;
            return;
        }
        if (broken_track_) return;  // continues a line that did not parse
        ast::Track* track = track_above();
        if (!track) {
            diagnostics_.error("E020", span(p, p + 1),
                               "continuation line without a track to continue")
                .notes.push_back({"a line starting with '|' continues the atoms of the "
                                  "quantitative track on the line above it",
                                  std::nullopt});
            return;
        }
        ast::Action* action = open_action();
        std::size_t track_index = action->items.size() - 1;
        while (!std::holds_alternative<ast::Track>(action->items[track_index])) --track_index;
        for (std::size_t i = track_index + 1; i < action->items.size(); ++i)
            track->continuations.push_back(
                {{}, {}, std::get<ast::CommentLine>(action->items[i]).comment});
        action->items.resize(track_index + 1);
        track->continuations.push_back(std::move(line));
    }

    // The quantitative track a continuation line would extend: the last item
    // of the open action, past any comment lines (a blank line ends a track).
    ast::Track* track_above() {
        ast::Action* action = open_action();
        if (!action) return nullptr;
        for (auto it = action->items.rbegin(); it != action->items.rend(); ++it) {
            if (std::holds_alternative<ast::CommentLine>(*it)) continue;
            auto* track = std::get_if<ast::Track>(&*it);
            if (track && boost::get<ast::AtomsBody>(&track->head.body.get())) return track;
            return nullptr;
        }
        return nullptr;
    }

    const SourceFile& file_;
    Diagnostics& diagnostics_;
    ast::Script script_;
    bool in_action_ = false;
    bool seen_action_ = false;
    bool broken_track_ = false;  // the last track line, or its continuation, did not parse
};

}  // namespace

ast::Script parse(const SourceFile& file, Diagnostics& diagnostics) {
    return Driver(file, diagnostics).run();
}

}  // namespace hal
