// Fuzz target `notation`: a script's text through the whole front end.
// Contract checked, whatever the bytes:
//   - parse, check and composition (load_program with imports served from an
//     in-memory table: "part.hal" below and the examples by file name,
//     nothing from disk; skeleton facts of examples/skeletons/humanoid.bvh;
//     check_composition; the first action expanded and written as text)
//     return normally, with every diagnostic inside its file, coded, and
//     renderable as text and JSON;
//   - the checker returns a script exactly when there is no diagnostic;
//   - whatever parses formats to a fixed point: fmt(parse(fmt(x))) == fmt(x),
//     and fmt's output parses without errors;
//   - an expanded flat script, written as text, checks again.
#include <map>
#include <optional>

#include "compose/expand.hpp"
#include "compose/program.hpp"
#include "compose/skeleton_facts.hpp"
#include "fuzz/fuzz_support.hpp"
#include "grammar/checker.hpp"
#include "grammar/parser.hpp"
#include "grammar/printer.hpp"
#include "grammar/script_writer.hpp"
#include "runtime/bvh.hpp"

namespace hal::fuzz {
namespace {

// What a fuzzed script may import besides the examples (another rate, holds).
const char* const part_hal = R"(hal 2
rate 60
action left_leg
  LeftHip.Xrotation  -30 | B 13f +15  G 20f +25  R 13f -22  Y 20f -18
  LeftKnee.Xrotation   5 | B 26f +30  G  7f +10  R 16f -30  Y 17f -10
end
action arms
  LeftShoulder.Zrotation  0 | H 10f  B 20f +10  G 20f +10  H 10f
end
)";

const std::map<std::string, std::string>& imports() {
    static const std::map<std::string, std::string> files = [] {
        std::map<std::string, std::string> m{{"part.hal", part_hal}};
        for (const char* name : {"jump.hal", "sequence.hal", "squat.hal", "walk.hal", "wave.hal"})
            m[name] = source_text(std::string("examples/") + name);
        return m;
    }();
    return files;
}

const runtime::Skeleton& humanoid() {
    static const runtime::Skeleton skeleton = [] {
        Diagnostics d;
        SourceFile file("humanoid.bvh", source_text("examples/skeletons/humanoid.bvh"));
        std::optional<runtime::Motion> m = runtime::read_bvh(file, d);
        require(m.has_value(), "examples/skeletons/humanoid.bvh reads");
        return m->skeleton;
    }();
    return skeleton;
}

void compose_and_expand(const std::string& text) {
    compose::ReadText read = [](const std::string& path, std::string& error) -> std::optional<std::string> {
        auto it = imports().find(path);
        if (it != imports().end()) return it->second;
        error = "cannot read '" + path + "': not in the fuzz target's memory";
        return std::nullopt;
    };
    Diagnostics diagnostics;
    compose::Program program = compose::load_program(SourceFile("fuzz.hal", text), read, diagnostics);
    const checked::Script* script = program.main().script ? &*program.main().script : nullptr;
    compose::SkeletonFacts facts = compose::skeleton_facts(&humanoid(), script, true, diagnostics);
    if (script && !diagnostics.has_errors()) {
        compose::check_composition(program, facts, diagnostics);
        if (!diagnostics.has_errors()) {
            std::optional<checked::Script> flat = compose::expand(program, "", facts, diagnostics);
            if (flat) {
                std::string written = write_script(*flat);
                Diagnostics again;
                std::optional<checked::Script> back = parse_and_check(SourceFile("flat.hal", written), again);
                require(back.has_value(), "an expanded script written as text checks", written);
            }
        }
    }
    require_renderable(*program.main().file, diagnostics);
}

}  // namespace
}  // namespace hal::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace hal;
    std::string text = fuzz::text_of(data, size);
    SourceFile file("fuzz.hal", text);
    Diagnostics diagnostics;
    ast::Script script = parse(file, diagnostics);
    bool parsed = !diagnostics.has_errors();
    std::optional<checked::Script> checked = check(script, file, diagnostics);
    fuzz::require(checked.has_value() == (diagnostics.size() == 0), "check returns a script exactly when nothing is wrong");
    fuzz::require_renderable(file, diagnostics);
    if (parsed) {
        std::string once = format(script);
        SourceFile again("fmt.hal", once);
        Diagnostics d2;
        ast::Script reparsed = parse(again, d2);
        fuzz::require(!d2.has_errors(), "fmt's output parses", once);
        fuzz::require(format(reparsed) == once, "fmt is a fixed point", once);
    }
    if (checked) fuzz::compose_and_expand(text);
    return 0;
}
