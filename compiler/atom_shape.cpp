#include "compiler/atom_shape.hpp"

#include <algorithm>

namespace hal::compiler {
namespace {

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

}  // namespace

Border border_between(Kineteme from, Kineteme to) {
    if (is_hold(from) || is_hold(to)) return Border::rest;
    return velocity_sign(from) != velocity_sign(to) ? Border::extremum : Border::inflection;
}

Border start_border(Kineteme k) { return k == Kineteme::B || k == Kineteme::R ? Border::extremum : Border::inflection; }
Border end_border(Kineteme k) { return k == Kineteme::G || k == Kineteme::Y ? Border::extremum : Border::inflection; }

Poly atom_shape(Kineteme k, Border start, Border end, double margin) {
    // A convex atom (B, R) always ends at an inflection (B->G, R->Y), a
    // concave one (G, Y) always starts at one (B->G, R->Y).
    return speeds_up(k) ? convex_shape(start, margin) : reflected(convex_shape(end, margin));
}

}  // namespace hal::compiler
