#include "compiler/paper_synthesis.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "compiler/atom_shape.hpp"

namespace hal::compiler {

namespace {

[[noreturn]] void reject(std::size_t atom, const std::string& why) {
    throw std::invalid_argument("paper_curve: atom " + std::to_string(atom) + ": " + why);
}

// A coefficient survives scaling: finite, and not lost to underflow unless it
// is rounding noise (a reflected shape's zero coefficients come out ~1e-16).
bool representable(double scaled, double normalized) {
    return std::isfinite(scaled) && (std::abs(normalized) < 1e-12 || std::isnormal(scaled));
}

}  // namespace

TrackCurve paper_curve(const checked::Track& track, double rate, const PaperOptions& options,
                       std::vector<SynthesisNote>* notes) {
    if (!(options.margin > 0 && options.margin <= 0.5))
        throw std::invalid_argument("paper_curve: margin must lie in (0, 0.5]");
    if (!(std::isfinite(rate) && rate > 0)) throw std::invalid_argument("paper_curve: rate must be finite and positive");
    if (!std::isfinite(track.initial)) throw std::invalid_argument("paper_curve: the initial value is not finite");
    TrackCurve curve;
    curve.constant = track.initial;
    if (track.form == checked::TrackForm::constant) return curve;
    if (track.form != checked::TrackForm::quantitative || track.atoms.empty())
        throw std::invalid_argument("paper_curve: the track has no atoms to compile");

    const auto& atoms = track.atoms;
    double frames_before = 0;
    double value = track.initial;
    for (std::size_t k = 0; k < atoms.size(); ++k) {
        const checked::Atom& atom = atoms[k];
        double d = atom.displacement;
        if (!(std::isfinite(atom.frames) && atom.frames > 0)) reject(k, "frames must be finite and positive");
        bool hold = is_hold(atom.kineteme);
        if (hold && d != 0) reject(k, "a hold's displacement must be exactly 0");
        if (!hold && !(std::isfinite(d) && d != 0 && (d > 0) == (velocity_sign(atom.kineteme) > 0)))
            reject(k, "displacement must be finite, non-zero and of the kineteme's velocity sign");
        if (k > 0 && classify(atoms[k - 1].kineteme, atom.kineteme) != Transition::allowed)
            reject(k, std::string("transition ") + to_char(atoms[k - 1].kineteme) + "->" + to_char(atom.kineteme) +
                          " not allowed");

        Piece piece;
        piece.start = frames_before / rate;
        piece.duration = atom.frames / rate;
        frames_before += atom.frames;
        double end_value = value + d;
        if (!(std::isnormal(piece.duration) && std::isfinite(frames_before / rate) && std::isfinite(end_value)))
            reject(k, "duration or value out of the double range");

        if (hold) {  // the value, held; the neighbours end and start at rest
            piece.c = {value, 0, 0, 0, 0};
            curve.pieces.push_back(piece);
            continue;
        }
        Border start = k == 0 ? start_border(atom.kineteme) : border_between(atoms[k - 1].kineteme, atom.kineteme);
        Border end = k + 1 == atoms.size() ? end_border(atom.kineteme)
                                           : border_between(atom.kineteme, atoms[k + 1].kineteme);
        Poly a = atom_shape(atom.kineteme, start, end, options.margin);

        // c_i = D a_i / T^i, dividing step by step so T^i never over/underflows alone.
        bool in_range = true;
        piece.c[0] = value;
        for (int i = 1; i <= 4; ++i) {
            double ci = d * a[i];
            for (int j = 0; j < i; ++j) ci /= piece.duration;
            piece.c[i] = ci;
            in_range = in_range && representable(ci, a[i]);
        }
        if (!in_range) {
            double slope = d / piece.duration;
            bool line = std::isfinite(slope) && slope != 0;
            piece.c = {value, line ? slope : 0, 0, 0, 0};
            if (notes)
                notes->push_back({k, line ? "quartic coefficients out of the double range: straight line, border "
                                            "and acceleration conditions relaxed"
                                          : "even the slope is out of the double range: held at the start value, "
                                            "the end value is reached only by the next atom"});
        }
        curve.pieces.push_back(piece);
        value = end_value;
    }
    return curve;
}

}  // namespace hal::compiler
