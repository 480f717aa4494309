#include "compiler/roundtrip.hpp"

#include <algorithm>

#include "grammar/script_writer.hpp"

namespace hal::compiler {

double RoundTrip::atoms_per_dof_second() const {
    return atoms.empty() || seconds <= 0 ? 0
                                         : static_cast<double>(total_atoms) / (static_cast<double>(atoms.size()) * seconds);
}

RoundTrip round_trip(const runtime::Motion& capture, std::span<const analyzer::Dof> dofs,
                     const analyzer::AnalyzeOptions& analysis, const CompileOptions& compile,
                     const analyzer::ScriptOrigin& origin) {
    std::vector<analyzer::Dof> every;
    if (dofs.empty()) {
        every = analyzer::all_dofs(capture.skeleton);
        dofs = every;
    }
    RoundTrip r;
    analyzer::Analysis a = analyzer::analyze(capture, dofs, analysis, origin);
    r.script = write_script(a.script);
    r.total_atoms = a.counts.atoms;
    r.cutoffs = a.cutoffs;
    const runtime::Clip& clip = capture.clip;
    r.seconds = static_cast<double>(clip.frames - 1) * clip.frame_time;

    // compiled at the capture's own rate, so that frame f meets frame f; DOFs
    // that were not analysed keep the capture's values
    CompileOptions options = compile;
    options.rate = clip.rate();
    const checked::Action& action = a.script.actions.front();
    r.compiled = compile_action(a.script, action, capture.skeleton, options);
    runtime::Clip& out = r.compiled.clip;
    std::vector<bool> analysed(clip.channels, false);
    for (const analyzer::Dof& d : dofs) analysed[d.column] = true;
    for (std::size_t f = 0; f < out.frames; ++f)
        for (std::size_t c = 0; c < clip.channels; ++c)
            if (!analysed[c]) out.at(f, c) = clip.at(std::min(f, clip.frames - 1), c);
    for (const checked::Track& t : action.tracks) r.atoms.push_back(t.atoms.size());

    std::vector<analyzer::Curve> curves = analyzer::curves_of(capture, dofs);
    r.error = metrics::motion_error(capture, curves, out);
    return r;
}

}  // namespace hal::compiler
