#include "lsp/completion.hpp"

#include <cctype>

#include "grammar/ast.hpp"
#include "grammar/kineteme.hpp"

namespace hal::lsp {
namespace {

// LSP CompletionItemKind
constexpr int kind_function = 3, kind_field = 5, kind_variable = 6, kind_keyword = 14, kind_enum_member = 20;

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::vector<std::string_view> split_words(std::string_view line) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && is_blank(line[i])) ++i;
        std::size_t start = i;
        while (i < line.size() && !is_blank(line[i])) ++i;
        if (i > start) words.push_back(line.substr(start, i - start));
    }
    return words;
}

// The line's text before `#` (outside strings); `in_comment`/`in_string`
// say whether `end` is inside one.
std::string_view code_of(std::string_view line, bool& in_comment, bool& in_string) {
    in_comment = in_string = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        char c = line[i];
        if (in_string) {
            if (c == '\\') ++i;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '#') {
            in_comment = true;
            return line.substr(0, i);
        }
    }
    return line;
}

std::vector<std::string_view> lines_of(std::string_view text) {
    std::vector<std::string_view> lines;
    std::size_t start = 0;
    while (true) {
        std::size_t lf = text.find('\n', start);
        if (lf == std::string_view::npos) {
            lines.push_back(text.substr(start));
            return lines;
        }
        lines.push_back(text.substr(start, lf - start));
        start = lf + 1;
    }
}

// Whether the script says "hal 2" (its first statement).
bool version_two(const std::vector<std::string_view>& lines) {
    for (std::string_view line : lines) {
        bool comment = false, string = false;
        std::vector<std::string_view> words = split_words(code_of(line, comment, string));
        if (words.empty()) continue;
        return words.size() >= 2 && words[0] == "hal" && words[1] == "2";
    }
    return false;
}

// Whether line `n` is inside an action: the last of "action"/"end" above it is "action".
bool inside_action(const std::vector<std::string_view>& lines, std::size_t n) {
    for (std::size_t k = n; k-- > 0;) {
        bool comment = false, string = false;
        std::vector<std::string_view> words = split_words(code_of(lines[k], comment, string));
        if (words.empty()) continue;
        if (words[0] == "action") return true;
        if (words[0] == "end") return false;
    }
    return false;
}

bool starts_with_letter(std::string_view word) {
    return !word.empty() && std::isalpha(static_cast<unsigned char>(word[0]));
}

// The atoms' words after the first '|' of `words`: the last kineteme (if
// any) and how many quantities follow it. `found_bar` says whether there was a '|'.
struct AtomState {
    std::optional<Kineteme> last;
    bool seen_letters = false;  // a kineteme word (known or not) was seen
    std::size_t quantities = 0; // after the last kineteme word
};

AtomState atom_state(const std::vector<std::string_view>& words, std::size_t from) {
    AtomState s;
    for (std::size_t k = from; k < words.size(); ++k) {
        std::string_view w = words[k];
        if (starts_with_letter(w)) {
            s.seen_letters = true;
            s.last = w.size() == 1 ? kineteme_from_char(w[0]) : std::nullopt;
            s.quantities = 0;
        } else {
            ++s.quantities;
        }
    }
    return s;
}

// Index just after the word "|" (or a word starting with '|'), or nullopt.
std::optional<std::size_t> after_bar(std::vector<std::string_view>& words) {
    for (std::size_t k = 0; k < words.size(); ++k)
        if (words[k].front() == '|') {
            if (words[k].size() > 1) {
                words[k].remove_prefix(1);
                return k;
            }
            return k + 1;
        }
    return std::nullopt;
}

std::string_view meaning(Kineteme k) {
    switch (k) {
        case Kineteme::B: return "velocity +, acceleration +: rises, faster and faster";
        case Kineteme::G: return "velocity +, acceleration -: rises, slower and slower";
        case Kineteme::R: return "velocity -, acceleration -: falls, faster and faster";
        case Kineteme::Y: return "velocity -, acceleration +: falls, slower and slower";
        case Kineteme::H: return "velocity 0, acceleration 0: a hold (notation 2)";
    }
    return "";
}

void add(nlohmann::json& items, std::string label, int kind, std::string_view detail) {
    items.push_back({{"label", std::move(label)}, {"kind", kind}, {"detail", std::string(detail)}});
}

void add_kinetemes(nlohmann::json& items, std::optional<Kineteme> after, bool holds, const std::string& prefix = {}) {
    for (Kineteme k : {Kineteme::B, Kineteme::G, Kineteme::R, Kineteme::Y, Kineteme::H}) {
        if (k == Kineteme::H && !holds) continue;
        if (after && classify(*after, k) != Transition::allowed) continue;
        add(items, prefix + to_char(k), kind_enum_member, meaning(k));
    }
}

}  // namespace

nlohmann::json completion_items(std::string_view text, Position at, const SkeletonChannels* skeleton,
                                const std::vector<std::string>& actions) {
    nlohmann::json items = nlohmann::json::array();
    std::vector<std::string_view> lines = lines_of(text);
    if (at.line >= lines.size()) return items;
    std::size_t line_begin = static_cast<std::size_t>(lines[at.line].data() - text.data());
    std::size_t cursor = offset_at(text, at);
    std::string_view before = text.substr(line_begin, cursor - line_begin);
    bool comment = false, string = false;
    std::string_view code = code_of(before, comment, string);
    if (comment || string) return items;
    std::vector<std::string_view> words = split_words(code);
    // the word being typed, if the cursor touches one
    std::string_view typed;
    if (!code.empty() && !is_blank(code.back()) && !words.empty()) {
        typed = words.back();
        words.pop_back();
    }
    bool holds = version_two(lines);

    if (words.empty() && (typed.empty() || typed.front() != '|')) {
        std::size_t dot = typed.find('.');
        if (dot != std::string_view::npos) {
            if (!skeleton) return items;
            std::string joint(typed.substr(0, dot));
            if (joint.size() >= 2 && joint.front() == '"') joint = ast::unquote(joint);
            auto it = skeleton->find(joint);
            if (it != skeleton->end())
                for (const std::string& channel : it->second) add(items, channel, kind_field, "channel of " + joint);
            return items;
        }
        bool in_action = inside_action(lines, at.line);
        static const char* header[] = {"hal", "rate", "skeleton", "meta", "import", "pair", "action"};
        static const char* body[] = {"end", "duration", "play", "then"};
        if (in_action) {
            for (const char* k : body) add(items, k, kind_keyword, "keyword");
            if (skeleton)
                for (const auto& [joint, channels] : *skeleton) add(items, joint, kind_variable, "joint");
        } else {
            for (const char* k : header) add(items, k, kind_keyword, "keyword");
        }
        return items;
    }
    if (words.size() == 1 && (words[0] == "play" || words[0] == "then")) {
        for (const std::string& a : actions) add(items, a, kind_function, "action");
        add(items, "transition", kind_keyword, "a bridge: transition DURATION");
        add(items, "hold", kind_keyword, "every DOF still: hold DURATION");
        return items;
    }
    // a qualitative word: NAME : WORD
    if (words.size() >= 1 && (words.size() == 1 ? typed.starts_with(":") : words[1] == ":" || words[1].starts_with(":"))) {
        std::string word(typed);
        if (word.starts_with(":")) word.erase(0, 1);
        if (words.size() >= 2 && words[1].size() > 1) return items;  // ":RYB" then more: not a word
        std::optional<Kineteme> last = word.empty() ? std::nullopt : kineteme_from_char(word.back());
        if (!word.empty() && !last) return items;
        add_kinetemes(items, last, holds, word);
        return items;
    }
    // atoms: after '|' on this line, or on a continuation line
    if (typed.starts_with("|")) {
        words.push_back("|");
        typed.remove_prefix(1);
        if (!typed.empty() && !starts_with_letter(typed)) return items;
    }
    std::optional<std::size_t> from = after_bar(words);
    if (!from) return items;
    if (!typed.empty() && !starts_with_letter(typed)) return items;  // a number is being written
    AtomState state = atom_state(words, *from);
    if (state.seen_letters) {
        bool expecting = state.last == Kineteme::H ? state.quantities >= 1 : state.quantities >= 2;
        if (!expecting) return items;
        if (!state.last) return items;  // after an unknown kineteme: nothing to go by
        add_kinetemes(items, state.last, holds);
        return items;
    }
    if (words.size() > *from) return items;  // numbers before any kineteme
    // first atom of the line: a continuation line takes the track above's last kineteme
    bool continuation = words.front() == "|";
    std::optional<Kineteme> last;
    if (continuation)
        for (std::size_t k = at.line; k-- > 0;) {
            bool c = false, s = false;
            std::vector<std::string_view> above = split_words(code_of(lines[k], c, s));
            if (above.empty()) {
                if (c) continue;  // a comment line between continuations
                break;           // a blank line ends the track
            }
            std::optional<std::size_t> bar = after_bar(above);
            if (!bar) break;
            AtomState st = atom_state(above, *bar);
            if (st.seen_letters) {
                last = st.last;
                if (!last) return items;
                break;
            }
            if (above.front() != "|") break;  // the head line, without atoms
        }
    add_kinetemes(items, last, holds);
    return items;
}

}  // namespace hal::lsp
