#include "grammar/printer.hpp"

#include <algorithm>

#include "diagnostics/source_file.hpp"

namespace hal {
namespace {

void append(std::string& out, const ast::Quantity& q) {
    out.append(q.number);
    out.append(q.unit);
}

void append_atoms(std::string& out, const std::vector<ast::Atom>& atoms) {
    for (std::size_t i = 0; i < atoms.size(); ++i) {
        if (i) out += "  ";
        out.append(atoms[i].kineteme);
        out += ' ';
        append(out, atoms[i].duration);
        out += ' ';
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

        std::uint32_t width = 0;
        for (const ast::ActionItem& item : a.items)
            if (auto* t = std::get_if<ast::Track>(&item))
                width = std::max(width, count_code_points(track_name(t->head.name)));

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
            } else {
                print(std::get<ast::Track>(item), width);
            }
        }
        out_ += "end";
        end_line(out_, a.end ? a.end->comment : ast::Text{});
    }

    void print(const ast::Track& t, std::uint32_t width) {
        std::string name = track_name(t.head.name);
        out_ += "  ";
        out_ += name;
        out_.append(width - count_code_points(name), ' ');
        const auto& body = t.head.body.get();
        if (auto* c = boost::get<ast::ConstantBody>(&body)) {
            out_ += " = ";
            append(out_, c->value);
        } else if (auto* w = boost::get<ast::WordBody>(&body)) {
            out_ += " : ";
            out_.append(w->word);
        } else {
            auto& q = boost::get<ast::AtomsBody>(body);
            out_ += ' ';
            append(out_, q.initial);
            out_ += " |";
            if (!q.atoms.empty()) out_ += ' ';
            append_atoms(out_, q.atoms);
        }
        end_line(out_, t.head.comment);
        for (const ast::Continuation& c : t.continuations) {
            out_ += "    ";
            if (c.bar.empty()) {
                out_.append(c.comment);
                out_ += '\n';
                continue;
            }
            out_ += '|';
            if (!c.atoms.empty()) out_ += ' ';
            append_atoms(out_, c.atoms);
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
