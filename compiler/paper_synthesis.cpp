#include "compiler/paper_synthesis.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hal::compiler {

namespace {

using Poly = std::array<double, 5>;  // Σ a_i u^i, u ∈ [0, 1]

// What a border imposes on the atom: x' = 0, x'' = 0, or both (rest: the
// border of a hold, H).
enum class Border { extremum, inflection, rest };

Border border_between(Kineteme from, Kineteme to) {
    if (is_hold(from) || is_hold(to)) return Border::rest;
    return velocity_sign(from) != velocity_sign(to) ? Border::extremum : Border::inflection;
}

// A missing neighbour: the only one possible, or the extremum when there are
// two (before B or R, after G or Y).
Border start_border(Kineteme k) { return k == Kineteme::B || k == Kineteme::R ? Border::extremum : Border::inflection; }
Border end_border(Kineteme k) { return k == Kineteme::G || k == Kineteme::Y ? Border::extremum : Border::inflection; }

// The convex problem: p(0) = 0, p(1) = 1, p''(1) = 0, p' > 0 and p'' > 0 on
// (0, 1), and p'(0) = 0 (after an extremum) or p''(0) = 0 (after an
// inflection) or both (from rest); the free parameter kept `margin` inside
// its feasible interval and otherwise minimizing ∫ p'''² (paper_synthesis.hpp
// derives them all). From rest nothing is free: p = 2u³ - u⁴.
Poly convex_shape(Border start, double margin) {
    if (start == Border::rest) return {0, 0, 0, 2, -1};
    auto pick = [margin](double lo, double hi, double best) {
        double w = hi - lo;
        return std::clamp(best, lo + margin * w, hi - margin * w);
    };
    if (start == Border::extremum) {  // p'' = (1 - u)(α + β u), β = 12 - 4α
        double alpha = pick(0, 4, 48.0 / 19);
        double beta = 12 - 4 * alpha;
        return {0, 0, alpha / 2, (beta - alpha) / 6, -beta / 12};
    }
    double c = pick(0, 12, 0);  // p'' = c u (1 - u)
    return {0, 1 - c / 12, 0, c / 6, -c / 12};
}

// 1 - q(1 - u): the concave shape whose end behaves like q's start.
Poly reflected(const Poly& q) {
    static constexpr double binomial[5][5] = {
        {1, 0, 0, 0, 0}, {1, 1, 0, 0, 0}, {1, 2, 1, 0, 0}, {1, 3, 3, 1, 0}, {1, 4, 6, 4, 1}};
    Poly p{};
    for (int j = 1; j <= 4; ++j) {
        double sum = 0;
        for (int i = j; i <= 4; ++i) sum += q[i] * binomial[i][j];
        p[j] = j % 2 == 0 ? -sum : sum;  // -(coefficient of u^j in q(1 - u)) = -Σ q_i C(i,j) (-1)^j
    }
    return p;  // p[0] = 1 - q(1) = 0
}

// The normalized shape of an atom of kind k (not a hold) between the given borders.
Poly shape(Kineteme k, Border start, Border end, double margin) {
    // A convex atom (B, R) always ends at an inflection (B->G, R->Y), a
    // concave one (G, Y) always starts at one (B->G, R->Y).
    return speeds_up(k) ? convex_shape(start, margin) : reflected(convex_shape(end, margin));
}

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
        Poly a = shape(atom.kineteme, start, end, options.margin);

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
