// Composition (compose/) through the real front end, for tests: a script
// (from a file or from text, with imports from disk or from memory) loaded
// by compose::load_program, the skeleton facts hal's commands use
// (compose/skeleton_facts.hpp), and compose::expand.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "compose/expand.hpp"
#include "compose/program.hpp"
#include "compose/skeleton_facts.hpp"
#include "diagnostics/render.hpp"
#include "runtime/bvh.hpp"
#include "tests/unit/test_support.hpp"

namespace hal::test {

// Reads `path` from `memory` when it is there (by its lexically normal form),
// else from disk.
inline compose::ReadText reader(std::map<std::string, std::string> memory = {}) {
    auto files = std::make_shared<std::map<std::string, std::string>>();
    for (auto& [path, text] : memory) (*files)[std::filesystem::path(path).lexically_normal().string()] = text;
    return [files](const std::string& path, std::string& error) -> std::optional<std::string> {
        auto it = files->find(std::filesystem::path(path).lexically_normal().string());
        if (it != files->end()) return it->second;
        if (!std::filesystem::is_regular_file(path)) {
            error = "cannot read '" + path + "': No such file or directory";
            return std::nullopt;
        }
        return read_text(path);
    };
}

// A loaded program and what composing it needs. The skeleton, when given,
// supplies rest values and mirror rules.
struct Composed {
    compose::Program program;
    Diagnostics diagnostics;
    std::shared_ptr<runtime::Skeleton> skeleton;
    compose::SkeletonFacts facts;

    bool ok() const { return !diagnostics.has_errors(); }

    // Every diagnostic, rendered as hal prints them.
    std::string report() const {
        std::ostringstream out;
        for (const Diagnostic& d : diagnostics.sorted()) render_text(out, *program.main().file, d);
        return out.str();
    }

    // The flat script of `action` (empty: the first); nullopt with the
    // problems in `diagnostics`.
    std::optional<checked::Script> expand(std::string_view action = {}) {
        if (!ok() || !program.main().script) return std::nullopt;
        return compose::expand(program, action, facts, diagnostics);
    }
};

// Loads `text` as the script at `path` (imports relative to its folder),
// composing against `skeleton` (nullptr: none, so mirror is E098).
inline std::unique_ptr<Composed> compose_text(const std::string& path, const std::string& text,
                                              const runtime::Skeleton* skeleton,
                                              const compose::ReadText& read = reader()) {
    auto c = std::make_unique<Composed>();
    c->program = compose::load_program(SourceFile(path, text), read, c->diagnostics);
    if (skeleton) c->skeleton = std::make_shared<runtime::Skeleton>(*skeleton);
    const checked::Script* script = c->program.main().script ? &*c->program.main().script : nullptr;
    c->facts = compose::skeleton_facts(c->skeleton.get(), script, true, c->diagnostics);
    return c;
}

inline std::unique_ptr<Composed> compose_file(const std::filesystem::path& path, const runtime::Skeleton* skeleton) {
    return compose_text(path.string(), read_text(path), skeleton);
}

// examples/skeletons/humanoid.bvh
inline runtime::Skeleton humanoid_skeleton() {
    std::filesystem::path path = std::filesystem::path(HAL_EXAMPLES_DIR) / "skeletons" / "humanoid.bvh";
    Diagnostics d;
    std::optional<runtime::Motion> m = runtime::read_bvh(SourceFile(path.string(), read_text(path)), d);
    EXPECT_TRUE(m) << path;
    return m ? m->skeleton : runtime::Skeleton{};
}

}  // namespace hal::test
