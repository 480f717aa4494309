#include "grammar/printer.hpp"

#include <algorithm>

#include "diagnostics/source_file.hpp"

namespace hal {
namespace {

void append(std::string& out, const ast::Quantity& q) {
    out.append(q.number);
    out.append(q.unit);
}

// Column widths of one action, so its tracks read as a table: names padded
// to one column; initial and constant values, durations and displacements
// right-aligned.
struct Widths {
    std::uint32_t name = 0, value = 0, duration = 0, displacement = 0;
};

std::uint32_t width_of(const ast::Quantity& q) {
    return count_code_points(q.number) + count_code_points(q.unit);
}

void pad_left(std::string& out, std::uint32_t width, std::uint32_t used) {
    if (width > used) out.append(width - used, ' ');
}

// A hold ("H 30f") leaves its displacement column blank, so the atoms after
// it stay in their columns; at the end of a line it ends there.
void append_atoms(std::string& out, const std::vector<ast::Atom>& atoms, const Widths& w) {
    for (std::size_t i = 0; i < atoms.size(); ++i) {
        out += i ? "  " : " ";
        out.append(atoms[i].kineteme);
        out += ' ';
        pad_left(out, w.duration, width_of(atoms[i].duration));
        append(out, atoms[i].duration);
        if (atoms[i].displacement.number.empty()) {
            if (i + 1 < atoms.size()) out.append(w.displacement + 1, ' ');
            continue;
        }
        out += ' ';
        pad_left(out, w.displacement, width_of(atoms[i].displacement));
        append(out, atoms[i].displacement);
    }
}

// Ends the current line, with its trailing comment if any.
void end_line(std::string& out, ast::Text comment) {
    if (!comment.empty()) {
        out += "  ";
        out.append(comment);
    }
    out += '\n';
}

std::string track_name(const ast::TrackName& n) {
    std::string s(n.joint);
    s += '.';
    s.append(n.channel);
    return s;
}

class Printer {
public:
    std::string run(const ast::Script& script) {
        for (const ast::Item& item : script.items) {
            if (std::holds_alternative<ast::BlankLine>(item)) {
                blank_pending_ = !out_.empty();
                continue;
            }
            flush_blank();
            std::visit([this](const auto& node) { print(node); }, item);
        }
        return std::move(out_);
    }

private:
    void flush_blank() {
        if (blank_pending_) out_ += '\n';
        blank_pending_ = false;
    }

    void print(const ast::VersionLine& v) { keyword_line(v.keyword, v.version, v.comment); }
    void print(const ast::RateLine& r) { keyword_line(r.keyword, r.rate, r.comment); }
    void print(const ast::SkeletonLine& s) {
        out_.append(s.keyword);
        out_ += ' ';
        out_.append(s.path);
        end_line(out_, s.comment);
    }
    void print(const ast::MetaLine& m) {
        out_.append(m.keyword);
        out_ += ' ';
        out_.append(m.key);
        out_ += ' ';
        out_.append(m.value);
        end_line(out_, m.comment);
    }
    void print(const ast::ImportLine& i) {
        out_.append(i.keyword);
        out_ += ' ';
        out_.append(i.path);
        end_line(out_, i.comment);
    }
    void print(const ast::PairLine& p) {
        out_.append(p.keyword);
        out_ += ' ';
        out_.append(p.left);
        out_ += ' ';
        out_.append(p.right);
        end_line(out_, p.comment);
    }
    void print(const ast::DurationLine& d) {
        out_ += "  ";
        keyword_line(d.keyword, d.duration, d.comment);
    }
    void print(const ast::PlayLine& p) {
        out_ += "  ";
        out_.append(p.keyword);
        out_ += ' ';
        out_.append(p.name);
        if (!p.duration.number.empty()) {
            out_ += ' ';
            append(out_, p.duration);
        }
        for (const ast::Modifier& m : p.modifiers) {
            out_ += ' ';
            out_.append(m.keyword);
            if (!m.value.number.empty()) {
                out_ += ' ';
                append(out_, m.value);
            }
            if (!m.on.empty()) {
                out_ += ' ';
                out_.append(m.on);
            }
            for (const ast::TrackName& t : m.tracks) {
                out_ += ' ';
                out_ += track_name(t);
            }
        }
        end_line(out_, p.comment);
    }
    void print(const ast::CommentLine& c) {
        out_.append(c.comment);
        out_ += '\n';
    }
    void print(const ast::BlankLine&) {}

    void print(const ast::Action& a) {
        out_.append(a.open.keyword);
        out_ += ' ';
        out_.append(a.open.name);
        end_line(out_, a.open.comment);

        Widths widths;
        for (const ast::ActionItem& item : a.items) {
            auto* t = std::get_if<ast::Track>(&item);
            if (!t) continue;
            widths.name = std::max(widths.name, count_code_points(track_name(t->head.name)));
            if (auto* q = boost::get<ast::AtomsBody>(&t->head.body.get()))
                widths.value = std::max(widths.value, width_of(q->initial));
            if (auto* c = boost::get<ast::ConstantBody>(&t->head.body.get()))
                widths.value = std::max(widths.value, width_of(c->value));
            for (const ast::Atom* atom : ast::atoms_of(*t)) {
                widths.duration = std::max(widths.duration, width_of(atom->duration));
                widths.displacement = std::max(widths.displacement, width_of(atom->displacement));
            }
        }

        bool blank = false;
        bool started = false;
        for (const ast::ActionItem& item : a.items) {
            if (std::holds_alternative<ast::BlankLine>(item)) {
                blank = started;
                continue;
            }
            if (blank) out_ += '\n';
            blank = false;
            started = true;
            if (auto* c = std::get_if<ast::CommentLine>(&item)) {
                out_ += "  ";
                print(*c);
            } else if (auto* t = std::get_if<ast::Track>(&item)) {
                print(*t, widths);
            } else if (auto* d = std::get_if<ast::DurationLine>(&item)) {
                print(*d);
            } else {
                print(std::get<ast::PlayLine>(item));
            }
        }
        out_ += "end";
        end_line(out_, a.end ? a.end->comment : ast::Text{});
    }

    void print(const ast::Track& t, const Widths& w) {
        std::string name = track_name(t.head.name);
        out_ += "  ";
        out_ += name;
        pad_left(out_, w.name, count_code_points(name));
        const auto& body = t.head.body.get();
        if (auto* c = boost::get<ast::ConstantBody>(&body)) {
            out_ += " = ";
            pad_left(out_, w.value, width_of(c->value));
            append(out_, c->value);
        } else if (auto* word = boost::get<ast::WordBody>(&body)) {
            out_ += " : ";
            out_.append(word->word);
        } else {
            auto& q = boost::get<ast::AtomsBody>(body);
            out_ += "   ";
            pad_left(out_, w.value, width_of(q.initial));
            append(out_, q.initial);
            out_ += " |";
            append_atoms(out_, q.atoms, w);
        }
        end_line(out_, t.head.comment);
        // continuation lines put their '|' under the head line's
        std::string indent(2 + w.name + 3 + w.value + 1, ' ');
        for (const ast::Continuation& c : t.continuations) {
            out_ += indent;
            if (c.bar.empty()) {
                out_.append(c.comment);
                out_ += '\n';
                continue;
            }
            out_ += '|';
            append_atoms(out_, c.atoms, w);
            end_line(out_, c.comment);
        }
    }

    void keyword_line(ast::Text keyword, const ast::Quantity& q, ast::Text comment) {
        out_.append(keyword);
        out_ += ' ';
        append(out_, q);
        end_line(out_, comment);
    }

    std::string out_;
    bool blank_pending_ = false;
};

}  // namespace

std::string format(const ast::Script& script) { return Printer().run(script); }

}  // namespace hal
