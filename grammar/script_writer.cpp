#include "grammar/script_writer.hpp"

#include <fmt/format.h>

#include <cmath>

#include "diagnostics/source_file.hpp"
#include "grammar/parser.hpp"
#include "grammar/printer.hpp"

namespace hal {
namespace {

std::string quoted(std::string_view text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + '"';
}

bool is_identifier(std::string_view name) {
    if (name.empty() || !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_')) return false;
    for (char c : name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
    return true;
}

// Shortest text that reads back to `v` exactly ("-0" as "0").
std::string number(double v) { return v == 0 ? "0" : fmt::format("{}", v); }
std::string signed_number(double v) { return v > 0 ? fmt::format("+{}", number(v)) : number(v); }

std::string duration(double frames, double rate) {
    if (frames == std::floor(frames)) return number(frames) + "f";
    return number(frames / rate) + "s";
}

std::string joint_name(const std::string& joint) { return is_identifier(joint) ? joint : quoted(joint); }

// "joint.channel" as a track name is written (the channel never has a '.').
std::string track_name(const std::string& dof) {
    std::size_t dot = dof.rfind('.');
    if (dot == std::string::npos) return dof;
    return joint_name(dof.substr(0, dot)) + dof.substr(dot);
}

std::string modifier(const checked::Modifier& m, double rate) {
    using Kind = checked::Modifier::Kind;
    switch (m.kind) {
        case Kind::repeat: return "repeat " + number(m.value);
        case Kind::mirror: return "mirror";
        case Kind::phase: return fmt::format("phase {}", m.in_frames ? duration(m.value, rate) : number(m.value));
        case Kind::speed: return "speed " + number(m.value);
        case Kind::duration: return "duration " + duration(m.value, rate);
        case Kind::amplitude: {
            std::string text = "amplitude " + number(m.value);
            if (!m.tracks.empty()) text += " on";
            for (const std::string& t : m.tracks) text += fmt::format(" {}", track_name(t));
            return text;
        }
    }
    return {};
}

std::string played(const checked::Played& p, double rate) {
    std::string text;
    switch (p.kind) {
        case checked::Played::Kind::action: text = p.name; break;
        case checked::Played::Kind::transition: text = "transition " + duration(p.frames, rate); break;
        case checked::Played::Kind::hold: text = "hold " + duration(p.frames, rate); break;
    }
    for (const checked::Modifier& m : p.modifiers) text += fmt::format(" {}", modifier(m, rate));
    return text;
}

}  // namespace

std::string write_script(const checked::Script& script, const ScriptWriteOptions& options) {
    std::string text = fmt::format("hal {}\nrate {}\n", script.version, number(script.rate));
    if (!script.skeleton.empty()) text += "skeleton " + quoted(script.skeleton) + "\n";
    for (const auto& [key, value] : script.meta) text += "meta " + key + " " + quoted(value) + "\n";
    for (const checked::Import& i : script.imports) text += "import " + quoted(i.path) + "\n";
    for (const checked::Pair& p : script.pairs) text += "pair " + joint_name(p.left) + " " + joint_name(p.right) + "\n";
    for (const checked::Action& action : script.actions) {
        text += "\naction " + action.name + "\n";
        if (action.frames) text += "  duration " + duration(*action.frames, script.rate) + "\n";
        for (const checked::Layer& layer : action.layers)
            for (std::size_t i = 0; i < layer.parts.size(); ++i)
                text += fmt::format("  {} {}\n", i == 0 ? "play" : "then", played(layer.parts[i], script.rate));
        for (const checked::Track& track : action.tracks) {
            text += "  " + joint_name(track.joint) + "." + track.channel;
            switch (track.form) {
                case checked::TrackForm::constant: text += " = " + number(track.initial); break;
                case checked::TrackForm::qualitative:
                    text += " : ";
                    for (Kineteme k : track.word) text += to_char(k);
                    break;
                case checked::TrackForm::quantitative:
                    text += " " + number(track.initial) + " |";
                    for (std::size_t i = 0; i < track.atoms.size(); ++i) {
                        if (i > 0 && i % static_cast<std::size_t>(std::max(1, options.atoms_per_line)) == 0)
                            text += "\n    |";
                        const checked::Atom& a = track.atoms[i];
                        if (is_hold(a.kineteme))
                            text += fmt::format(" H {}", duration(a.frames, script.rate));
                        else
                            text += fmt::format(" {} {} {}", to_char(a.kineteme), duration(a.frames, script.rate),
                                                signed_number(a.displacement));
                    }
                    break;
            }
            text += "\n";
        }
        text += "end\n";
    }
    // the canonical layout is the formatter's
    SourceFile file("written.hal", std::move(text));
    Diagnostics diagnostics;
    return format(parse(file, diagnostics));
}

}  // namespace hal
