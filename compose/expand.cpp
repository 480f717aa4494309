#include "compose/expand.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "compose/bridge.hpp"

namespace hal::compose {
namespace {

using checked::Modifier;
using checked::Played;

std::string arrow(std::optional<Kineteme> a, std::optional<Kineteme> b) {
    auto letter = [](std::optional<Kineteme> k) { return k ? std::string(1, to_char(*k)) : std::string("rest"); };
    return letter(a) + "\u2192" + letter(b);
}

// The kinetemes that make a->b legal; at a join (`loop` false) a transition
// part would do too, at a loop's border (the part's end to its start) not.
std::string with_bridge(std::optional<Kineteme> a, std::optional<Kineteme> b, bool loop = false) {
    std::string word = bridge_word(a, b);
    auto letter = [](std::optional<Kineteme> k) { return k ? std::string(1, to_char(*k)) : std::string("H"); };
    std::string path = letter(a);
    for (char c : word) path += std::string("\u2192") + c;
    path += "\u2192" + letter(b);
    std::string letters = word.size() == 1 ? std::string(1, word[0]) : "'" + word + "'";
    if (loop) return fmt::format("put {} between its end and its start ({})", letters, path);
    return fmt::format("put {} between them ({}), or play a transition ('then transition 0.3s') before it", letters,
                       path);
}

std::size_t atom_count(const Part& p) {
    std::size_t n = 0;
    for (const checked::Track& t : p.tracks) n += t.atoms.size();
    return n;
}

std::string modifier_name(Modifier::Kind k) {
    switch (k) {
        case Modifier::Kind::repeat: return "repeat";
        case Modifier::Kind::mirror: return "mirror";
        case Modifier::Kind::phase: return "phase";
        case Modifier::Kind::speed: return "speed";
        case Modifier::Kind::duration: return "duration";
        case Modifier::Kind::amplitude: return "amplitude";
    }
    return "";
}

class Expander {
public:
    Expander(const Program& program, const SkeletonFacts& facts, Diagnostics& diagnostics)
        : program_(program), facts_(facts), diag_(diagnostics) {
        rest_ = [this](const checked::Track& t) -> std::optional<double> {
            if (facts_.rest) return facts_.rest(t);
            if (t.kind == checked::ChannelKind::rotation) return 0.0;
            return std::nullopt;
        };
    }

    // The value of an action; `via` is the play line that asked for it
    // (nullptr at the top), whose module is `via_module`.
    std::optional<Part> value(ActionRef ref) {
        auto known = memo_.find(ref);
        if (known != memo_.end()) return known->second;
        stack_.push_back(ref);
        std::optional<Part> result = compute(ref);
        stack_.pop_back();
        memo_[ref] = result;
        return result;
    }

    bool is_flat(ActionRef ref) const { return program_.action(ref).is_flat(); }

private:
    const checked::Script& script_of(std::size_t module) const { return *program_.modules[module]->script; }

    // frames at `module`'s rate -> frames at the main script's
    double to_main(std::size_t module, double frames) const {
        double ours = script_of(0).rate, theirs = script_of(module).rate;
        return ours == theirs ? frames : frames * ours / theirs;
    }

    Diagnostic& error(std::size_t module, const char* code, Span span, std::string message) {
        Diagnostic& d = diag_.error(code, span, std::move(message));
        d.file = program_.file_of(module);
        return d;
    }
    Note note(std::size_t module, std::string message, Span span) const {
        return {std::move(message), span, program_.modules[module]->file.get()};
    }

    std::optional<Part> compute(ActionRef ref) {
        const checked::Action& action = program_.action(ref);
        const std::size_t m = ref.module;
        Part own = part_of(action);
        if (own.frames) own = scale_time(own, to_main(m, 1));
        if (action.is_flat()) return own;
        bool words = false;
        for (const checked::Track& t : action.tracks) {
            if (t.form != checked::TrackForm::qualitative) continue;
            error(m, "E070", t.span, fmt::format("track '{}' is qualitative: a word alone cannot be played", dof_name(t)))
                .notes.push_back({"an action that plays parts plays its own tracks with them: give it atoms or a "
                                  "constant value", std::nullopt});
            words = true;
        }
        if (words) return std::nullopt;

        std::vector<Part> layers;
        std::vector<Span> layer_spans;
        bool ok = true;
        for (const checked::Layer& layer : action.layers) {
            std::optional<Part> p = sequence_of(m, layer);
            if (!p) {
                ok = false;
                continue;
            }
            layers.push_back(std::move(*p));
            layer_spans.push_back(layer.parts.front().span);
        }
        if (!ok) return std::nullopt;
        if (!own.tracks.empty()) {
            layers.push_back(own);
            layer_spans.push_back(action.tracks.front().span);
        }
        std::vector<Problem> problems;
        std::optional<Part> result = layer(layers, problems);
        for (const Problem& p : problems) {
            Span at = layer_spans[p.right_index], first = layer_spans[p.left_index];
            if (p.kind == Problem::Kind::layer_overlap)
                error(m, "E095", at, fmt::format("{} is played by two layers at once", p.dof))
                    .notes.push_back(note(m, "the other layer starts here", first));
            else
                error(m, "E096", at, fmt::format("layer lasts {:g} frames, but the layer above lasts {:g}", p.right_value,
                                                 p.left_value))
                    .notes.push_back(note(m, "layers play at once and last alike: repeat, scale (speed, duration) or "
                                             "hold to match",
                                          first));
        }
        if (!result) return std::nullopt;
        if (action.frames) {
            double stated = to_main(m, *action.frames);
            if (!result->frames) {
                result->frames = stated;
            } else if (std::fabs(*result->frames - stated) > frame_tolerance) {
                error(m, "E080", action.duration_span,
                      fmt::format("the action's duration is {:g} frames, but what it plays lasts {:g}", stated,
                                  *result->frames));
                return std::nullopt;
            }
        }
        return result;
    }

    // The parts of one layer, played one after another.
    std::optional<Part> sequence_of(std::size_t m, const checked::Layer& layer) {
        std::optional<Part> acc;
        const Played* previous = nullptr;  // the last part played (not a transition)
        const Played* transition = nullptr;
        for (const Played& played : layer.parts) {
            if (played.kind == Played::Kind::transition) {
                if (transition) {
                    error(m, "E097", played.span, "a transition right after a transition")
                        .notes.push_back({"play a part between them, or write them as one transition", std::nullopt});
                    return std::nullopt;
                }
                transition = &played;
                continue;
            }
            std::optional<Part> next = part_value(m, played);
            if (!next) return std::nullopt;
            if ((acc || transition) && (!timed(m, *next, played) || (acc && !timed(m, *acc, *previous))))
                return std::nullopt;
            if (transition) {
                Part bridge = bridge_part(acc ? &*acc : nullptr, &*next, to_main(m, transition->frames));
                acc = acc ? join(m, *acc, bridge, *previous, *transition) : std::optional<Part>(std::move(bridge));
                if (!acc) return std::nullopt;
                previous = transition;
                transition = nullptr;
            }
            acc = acc ? join(m, *acc, *next, *previous, played) : std::move(next);
            if (!acc || !small_enough(m, *acc, played)) return std::nullopt;
            previous = &played;
        }
        if (transition) {  // to the rest pose
            if (!acc) {
                error(m, "E097", transition->span, "a transition needs a part to play before or after it");
                return std::nullopt;
            }
            if (!timed(m, *acc, *previous)) return std::nullopt;
            acc = join(m, *acc, bridge_part(&*acc, nullptr, to_main(m, transition->frames)), *previous, *transition);
        }
        return acc;
    }

    // E079 once a layer holds more atoms than an expansion may.
    bool small_enough(std::size_t m, const Part& p, const Played& played) {
        std::size_t atoms = atom_count(p);
        if (atoms <= max_expanded_atoms) return true;
        error(m, "E079", played.span,
              fmt::format("the layer holds {} atoms once {} is played; at most {} are expanded", atoms, label(played),
                          max_expanded_atoms));
        return false;
    }

    bool timed(std::size_t m, const Part& p, const Played& played) {
        if (p.frames) return true;
        error(m, "E097", played.span, fmt::format("'{}' is a pose without a duration: it cannot be played in a sequence",
                                                  played.name))
            .notes.push_back({"give it one: 'duration 2s' in the action, or play it with 'duration 2s'", std::nullopt});
        return false;
    }

    std::optional<Part> join(std::size_t m, const Part& a, const Part& b, const Played& before, const Played& after) {
        std::vector<Problem> problems;
        std::optional<Part> out = sequence(a, b, rest_, problems);
        std::string prev = label(before), next = label(after);
        for (const Problem& p : problems) {
            switch (p.kind) {
                case Problem::Kind::value_jump: {
                    Diagnostic& d = p.left
                        ? error(m, "E090", after.span, fmt::format("{} jumps from {:g} to {:g} between {} and {}", p.dof,
                                                                   p.left_value, p.right_value, prev, next))
                        : error(m, "E090", after.span,
                                fmt::format("{} is at {:g} before {}, which starts it at {:g}", p.dof, p.left_value,
                                            next, p.right_value));
                    if (p.left)
                        d.notes.push_back(note(m, fmt::format("{} ends it at {:g}", prev, p.left_value), before.span));
                    else
                        d.notes.push_back(note(m, fmt::format("{} does not move it: it keeps its last value (or the "
                                                              "rest pose, at the start)", prev), before.span));
                    d.notes.push_back({"start the next part where the last one ends, or play a transition before it "
                                       "('then transition 0.3s')", std::nullopt});
                    break;
                }
                case Problem::Kind::bad_transition: {
                    Diagnostic& d = error(m, "E091", after.span,
                                          fmt::format("{} goes {} from {} to {}: {}", p.dof, arrow(p.left, p.right), prev,
                                                      next, why_forbidden(classify(*p.left, *p.right))));
                    d.notes.push_back(note(m, fmt::format("{} ends it with {}", prev, to_char(*p.left)), before.span));
                    d.notes.push_back({with_bridge(p.left, p.right), std::nullopt});
                    break;
                }
                case Problem::Kind::cannot_hold: {
                    Diagnostic& d = error(m, "E092", after.span,
                                          after.kind == Played::Kind::hold
                                              ? fmt::format("{} is still moving ({}) at the end of {}: the hold "
                                                            "cannot hold it", p.dof, to_char(*p.left), prev)
                                              : fmt::format("{} is still moving ({}) at the end of {}, and {} does "
                                                            "not mention it", p.dof, to_char(*p.left), prev, next));
                    d.notes.push_back(note(m, fmt::format("{} ends it with {}", prev, to_char(*p.left)), before.span));
                    d.notes.push_back({fmt::format("a DOF a part does not mention keeps its value, so it must come to rest "
                                                   "first: end it with G or Y ({}\u2192{}\u2192H), or play a transition",
                                                   to_char(*p.left), bridge_word(p.left, std::nullopt)),
                                       std::nullopt});
                    break;
                }
                case Problem::Kind::cannot_start: {
                    Diagnostic& d = error(m, "E092", after.span,
                                          fmt::format("{} is at rest before {}, which starts it with {}: {}", p.dof, next,
                                                      to_char(*p.right), why_forbidden(Transition::cannot_start)));
                    d.notes.push_back(note(m, fmt::format("{} holds it", prev), before.span));
                    d.notes.push_back({fmt::format("motion from rest starts with B or R (H\u2192{}\u2192{}), or play a "
                                                   "transition before it",
                                                   bridge_word(std::nullopt, p.right), to_char(*p.right)),
                                       std::nullopt});
                    break;
                }
                default: break;
            }
        }
        return out;
    }

    static std::string label(const Played& p) {
        if (p.kind == Played::Kind::transition) return "the transition";
        if (p.kind == Played::Kind::hold) return "the hold";
        return "'" + p.name + "'";
    }

    // The bridges of a transition from `a`'s end (nullptr: the rest pose) to
    // `b`'s start (nullptr: the rest pose), over `frames`.
    Part bridge_part(const Part* a, const Part* b, double frames) {
        Part out;
        out.frames = frames;
        std::vector<const checked::Track*> dofs;
        std::map<std::string, bool> seen;
        for (const Part* p : {a, b})
            if (p)
                for (const checked::Track& t : p->tracks)
                    if (seen.emplace(dof_key(t.joint, t.channel), true).second) dofs.push_back(&t);
        for (const checked::Track* t : dofs) {
            std::optional<EndState> from = a ? end_state(*a, *t) : std::nullopt;
            std::optional<EndState> to = b ? start_state(*b, *t) : std::nullopt;
            std::optional<double> rest = rest_(*t);
            if (!from) from = EndState{rest.value_or(to ? to->value : 0), std::nullopt, 0};
            if (!to) to = b ? EndState{from->value, std::nullopt, 0} : EndState{rest.value_or(from->value), std::nullopt, 0};
            checked::Track track = *t;
            track.form = checked::TrackForm::quantitative;
            track.initial = from->value;
            track.atoms = bridge(*from, *to, frames);
            track.word.clear();
            for (const checked::Atom& x : track.atoms) track.word.push_back(x.kineteme);
            out.tracks.push_back(std::move(track));
        }
        return out;
    }

    // A played part's value: its action's (or a hold's), modifiers applied.
    std::optional<Part> part_value(std::size_t m, const Played& played) {
        std::optional<Part> p;
        std::string name = label(played);
        std::optional<ActionRef> defined;
        if (played.kind == Played::Kind::hold) {
            p = Part{to_main(m, played.frames), {}};
        } else {
            const Module& module = *program_.modules[m];
            auto it = module.scope.find(played.name);
            if (it == module.scope.end()) return std::nullopt;  // E085, reported by resolve_names
            defined = it->second;
            auto on_stack = std::find(stack_.begin(), stack_.end(), *defined);
            if (on_stack != stack_.end()) {
                std::string chain;
                for (auto s = on_stack; s != stack_.end(); ++s) chain += program_.action(*s).name + " \u2192 ";
                chain += played.name;
                error(m, "E086", played.span, fmt::format("action '{}' plays itself: {}", played.name, chain))
                    .notes.push_back(note(defined->module, "defined here", program_.action(*defined).span));
                return std::nullopt;
            }
            if (!qualitative_free(m, played, *defined)) return std::nullopt;
            p = value(*defined);
            if (!p) return std::nullopt;
        }
        for (const Modifier& modifier : played.modifiers) {
            p = apply(m, played, defined, modifier, std::move(*p));
            if (!p) return std::nullopt;
        }
        return p;
    }

    // E070 for the qualitative tracks of a played action.
    bool qualitative_free(std::size_t m, const Played& played, ActionRef ref) {
        bool ok = true;
        for (const checked::Track& t : program_.action(ref).tracks) {
            if (t.form != checked::TrackForm::qualitative) continue;
            error(ref.module, "E070", t.span,
                  fmt::format("track '{}' is qualitative: a word alone cannot be played", dof_name(t)))
                .notes.push_back(note(m, fmt::format("'{}' is played here", played.name), played.span));
            ok = false;
        }
        return ok;
    }

    std::optional<Part> apply(std::size_t m, const Played& played, std::optional<ActionRef> defined,
                              const Modifier& modifier, Part p) {
        using Kind = Modifier::Kind;
        const std::string keyword = modifier_name(modifier.kind);
        bool needs_time = modifier.kind == Kind::repeat || modifier.kind == Kind::phase || modifier.kind == Kind::speed;
        if (needs_time && !p.frames) {
            error(m, "E097", modifier.span,
                  fmt::format("'{}' is a pose without a duration: '{}' needs a part that lasts", played.name, keyword))
                .notes.push_back({"give it one first: 'duration 2s' in the action, or the modifier 'duration 2s' before "
                                  "this one", std::nullopt});
            return std::nullopt;
        }
        std::vector<Problem> problems;
        switch (modifier.kind) {
            case Kind::repeat:
            case Kind::phase: {
                check_loop(p, problems);
                if (!problems.empty()) {
                    loop_problems(m, played, defined, modifier, problems);
                    return std::nullopt;
                }
                if (modifier.kind == Kind::repeat) {
                    auto count = static_cast<std::size_t>(modifier.value);
                    if (static_cast<double>(atom_count(p)) * modifier.value > static_cast<double>(max_expanded_atoms)) {
                        error(m, "E079", modifier.span,
                              fmt::format("repeat {:.0f} would make {:.0f} atoms; at most {} are expanded", modifier.value,
                                          static_cast<double>(atom_count(p)) * modifier.value, max_expanded_atoms));
                        return std::nullopt;
                    }
                    return repeat(p, count);
                }
                double offset = modifier.in_frames ? to_main(m, modifier.value) : modifier.value * *p.frames;
                if (offset >= *p.frames - frame_tolerance) {
                    error(m, "E099", modifier.span,
                          fmt::format("phase {:g} frames is not before the end of the part ({:g} frames)", offset,
                                      *p.frames));
                    return std::nullopt;
                }
                return rotate(p, offset);
            }
            case Kind::mirror: {
                if (!facts_.mirror) {
                    if (!facts_.no_mirror.empty())
                        error(m, "E098", modifier.span, fmt::format("cannot mirror: {}", facts_.no_mirror));
                    return std::nullopt;
                }
                std::optional<Part> out = compose::mirror(p, facts_.mirror, problems);
                for (const Problem& problem : problems)
                    error(m, "E098", modifier.span, fmt::format("cannot mirror {}: {}", problem.dof, problem.why));
                return out;
            }
            case Kind::speed: return scale_time(p, 1 / modifier.value);
            case Kind::duration: {
                double frames = to_main(m, modifier.value);
                if (!p.frames) {
                    p.frames = frames;
                    return p;
                }
                return scale_time(p, frames / *p.frames);
            }
            case Kind::amplitude: {
                std::optional<Part> out = scale_amplitude(p, modifier.value, modifier.tracks, problems);
                for (const Problem& problem : problems) {
                    auto at = std::find(modifier.tracks.begin(), modifier.tracks.end(), problem.dof);
                    Span span = modifier.track_spans[static_cast<std::size_t>(at - modifier.tracks.begin())];
                    error(m, "E099", span, fmt::format("{} has no track {}", label(played), problem.dof));
                }
                return out;
            }
        }
        return std::nullopt;
    }

    void loop_problems(std::size_t m, const Played& played, std::optional<ActionRef> defined, const Modifier& modifier,
                       const std::vector<Problem>& problems) {
        const std::string keyword = modifier_name(modifier.kind);
        for (const Problem& p : problems) {
            Diagnostic& d = p.kind == Problem::Kind::loop_open
                ? error(m, "E093", modifier.span,
                        fmt::format("{} does not close its loop in {}: it starts at {:g} and ends at {:g}", p.dof,
                                    label(played), p.right_value, p.left_value))
                : error(m, "E094", modifier.span,
                        fmt::format("{} cannot loop in {}: it ends with {} and starts with {} ({})", p.dof, label(played),
                                    p.left ? to_char(*p.left) : 'H', p.right ? to_char(*p.right) : 'H',
                                    why_forbidden(classify(p.left.value_or(Kineteme::H), p.right.value_or(Kineteme::H)))));
            if (defined) d.notes.push_back(note(defined->module, fmt::format("'{}' is defined here", played.name),
                                                program_.action(*defined).span));
            d.notes.push_back({p.kind == Problem::Kind::loop_open
                                   ? fmt::format("'{}' plays the part again from its end: every DOF must end where it "
                                                 "starts", keyword)
                                   : with_bridge(p.left, p.right, true),
                               std::nullopt});
        }
    }

    const Program& program_;
    const SkeletonFacts& facts_;
    Diagnostics& diag_;
    RestValue rest_;
    std::map<ActionRef, std::optional<Part>> memo_;
    std::vector<ActionRef> stack_;
};

int version_needed(const checked::Action& action) {
    if (action.frames) return 2;
    for (const checked::Track& t : action.tracks)
        for (const checked::Atom& a : t.atoms)
            if (is_hold(a.kineteme)) return 2;
    return 1;
}

}  // namespace

std::optional<checked::Script> expand(const Program& program, std::string_view name, const SkeletonFacts& facts,
                                      Diagnostics& diagnostics) {
    const checked::Script& main = *program.main().script;
    if (main.actions.empty()) return std::nullopt;  // nothing to expand (a header alone checks)
    std::size_t index = 0;
    if (!name.empty()) {
        auto it = std::find_if(main.actions.begin(), main.actions.end(), [&](const auto& a) { return a.name == name; });
        if (it == main.actions.end()) return std::nullopt;
        index = static_cast<std::size_t>(it - main.actions.begin());
    }
    checked::Script out;
    out.rate = main.rate;
    out.skeleton = main.skeleton;
    out.meta = main.meta;
    if (main.actions[index].is_flat()) {
        out.actions.push_back(main.actions[index]);
        out.version = version_needed(out.actions.back());
        return out;
    }
    std::size_t before = diagnostics.size();
    resolve_names(program, diagnostics);
    if (diagnostics.size() != before) return std::nullopt;
    Expander expander(program, facts, diagnostics);
    std::optional<Part> part = expander.value({0, index});
    if (!part || diagnostics.has_errors()) return std::nullopt;
    out.actions.push_back(action_of(*part, main.actions[index].name));
    out.actions.back().span = main.actions[index].span;
    out.version = version_needed(out.actions.back());
    return out;
}

void check_composition(const Program& program, const SkeletonFacts& facts, Diagnostics& diagnostics) {
    if (!program.main().script) return;
    resolve_names(program, diagnostics);
    Expander expander(program, facts, diagnostics);
    for (std::size_t a = 0; a < program.main().script->actions.size(); ++a) expander.value({0, a});
}

}  // namespace hal::compose
