#include "compose/bridge.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

namespace hal::compose {
namespace {

constexpr Kineteme letters[] = {Kineteme::B, Kineteme::G, Kineteme::R, Kineteme::Y, Kineteme::H};
constexpr std::size_t longest = 6;

bool may_follow(Kineteme from, Kineteme to) { return classify(from, to) == Transition::allowed; }

// Breadth-first over words, letters in order: the first word that `accept`s.
template <class Accept>
std::vector<Kineteme> shortest(Kineteme before, bool rest_before, Accept accept) {
    std::deque<std::vector<Kineteme>> queue;
    for (Kineteme k : letters)
        if (may_follow(before, k) || (rest_before && is_hold(k))) queue.push_back({k});
    while (!queue.empty()) {
        std::vector<Kineteme> word = std::move(queue.front());
        queue.pop_front();
        if (accept(word)) return word;
        if (word.size() == longest) continue;
        for (Kineteme k : letters)
            if (may_follow(word.back(), k)) {
                queue.push_back(word);
                queue.back().push_back(k);
            }
    }
    return {};  // unreachable: every state reaches every other within 4 letters
}

bool may_precede(Kineteme last, std::optional<Kineteme> to) {
    return to ? may_follow(last, *to) : (is_hold(last) || may_follow(last, Kineteme::H));
}

// To 12 significant digits.
double significant(double v) {
    if (v == 0) return v;
    double scale = std::pow(10.0, 11 - std::floor(std::log10(std::fabs(v))));
    double r = std::round(v * scale) / scale;
    return r == 0 ? v : r;
}

// Displacements to a thousandth of the channel's unit, where that keeps them
// clear of zero, so that a bridge reads as written by hand; the largest atom
// takes what rounding left over, so that the sum stays `d` (to rounding).
void round_for_reading(std::vector<checked::Atom>& atoms, double d) {
    std::size_t largest = atoms.size();
    for (std::size_t i = 0; i < atoms.size(); ++i)
        if (!is_hold(atoms[i].kineteme) &&
            (largest == atoms.size() || std::fabs(atoms[i].displacement) > std::fabs(atoms[largest].displacement)))
            largest = i;
    if (largest == atoms.size()) return;
    const std::vector<checked::Atom> exact = atoms;
    double rest = d;
    for (std::size_t i = 0; i < atoms.size(); ++i) {
        if (i == largest || is_hold(atoms[i].kineteme)) continue;
        double rounded = std::round(atoms[i].displacement * 1000) / 1000;
        if (std::fabs(rounded) >= 0.002) atoms[i].displacement = rounded;
        rest -= atoms[i].displacement;
    }
    // The 12-digit form only where it removes the subtractions' rounding
    // noise: rounding a value of more digits would move the sum off d (by
    // up to 5e-12 of it).
    double last = significant(rest);
    if (std::fabs(last - rest) > 1e-13 * std::max(std::fabs(d), std::fabs(rest))) last = rest;
    if (last != 0 && (last > 0) == (velocity_sign(atoms[largest].kineteme) > 0)) atoms[largest].displacement = last;
    else atoms = exact;
}

}  // namespace

std::string bridge_word(std::optional<Kineteme> from, std::optional<Kineteme> to) {
    Kineteme before = from.value_or(Kineteme::H);
    Kineteme after = to.value_or(Kineteme::H);
    if (before == after || may_follow(before, after)) return "";
    std::vector<Kineteme> word = shortest(before, false, [&](const std::vector<Kineteme>& w) {
        return !is_hold(w.back()) && may_precede(w.back(), to);
    });
    std::string out;
    for (Kineteme k : word) out += to_char(k);
    return out;
}

std::vector<checked::Atom> bridge(const EndState& from, const EndState& to, double frames) {
    const double d = to.value - from.value;
    Kineteme before = from.kineteme.value_or(Kineteme::H);
    std::vector<Kineteme> word = shortest(before, !from.kineteme, [&](const std::vector<Kineteme>& w) {
        if (!may_precede(w.back(), to.kineteme)) return false;
        bool rises = false, falls = false;
        for (Kineteme k : w) {
            rises |= velocity_sign(k) > 0;
            falls |= velocity_sign(k) < 0;
        }
        if (d > 0) return rises;
        if (d < 0) return falls;
        return (w.size() == 1 && is_hold(w[0])) || (rises && falls);
    });

    std::vector<checked::Atom> atoms;
    const std::size_t n = word.size();
    const bool whole = frames == std::floor(frames) && frames >= static_cast<double>(n);
    for (std::size_t i = 0; i < n; ++i) {
        double t = frames / static_cast<double>(n);
        if (whole) {
            double base = std::floor(frames / static_cast<double>(n));
            double extra = frames - base * static_cast<double>(n);  // the first `extra` atoms get one frame more
            t = base + (static_cast<double>(i) < extra ? 1 : 0);
        }
        atoms.push_back({word[i], t, 0});
    }
    const double speed = std::max({std::fabs(from.velocity), std::fabs(to.velocity), std::fabs(d) / frames});
    double rising = 0, falling = 0;
    for (checked::Atom& a : atoms) {
        if (is_hold(a.kineteme)) continue;
        double m = 0.5 * speed * a.frames;
        a.displacement = velocity_sign(a.kineteme) * m;
        (velocity_sign(a.kineteme) > 0 ? rising : falling) += m;
    }
    // factors for the rising and the falling atoms: rising·fr − falling·ff = d
    double fr = 1, ff = 1;
    if (rising == 0 && falling == 0) return atoms;  // a single hold
    if (d >= rising - falling) {
        if (rising > 0) fr = (d + falling) / rising;
        else ff = -d / falling;
    } else {
        if (falling > 0) ff = (rising - d) / falling;
        else fr = d / rising;
    }
    for (checked::Atom& a : atoms) a.displacement *= velocity_sign(a.kineteme) > 0 ? fr : ff;
    round_for_reading(atoms, d);
    return atoms;
}

}  // namespace hal::compose
