#include "compiler/smooth_synthesis.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "compiler/active_set_qp.hpp"

namespace hal::compiler {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using Vec5 = Eigen::Matrix<double, 5, 1>;
using Row5 = Eigen::Matrix<double, 1, 5>;
using Mat5 = Eigen::Matrix<double, 5, 5>;
// Fixed-capacity shapes (no heap): Q maps (≤ 4 coefficients), null-space
// bases (≤ 3 columns), and what lives in z.
using QuotientMap = Eigen::Matrix<double, Eigen::Dynamic, 5, Eigen::RowMajor, 4, 5>;
using Coefficients = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 4, 1>;
using Basis = Eigen::Matrix<double, 5, Eigen::Dynamic, 0, 5, 3>;
using SmallSquare = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>;
using SmallRow = Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, 3>;

constexpr double acceleration_weight = 1e-8;  // the tie-break, relative to the jerk (header)
constexpr double weight_floor = 1e-150;       // relative jerk weights below this are raised to it
constexpr double equality_check = 1e-9;       // the final check of an atom's own equalities
// A coupling between two atoms with nothing free (both next to holds) holds
// when its two sides, scaled to at most 1, differ by at most this.
constexpr double fixed_match = 1e-12;
constexpr double infinity = std::numeric_limits<double>::infinity();

// ---- polynomials on [0, 1] ---------------------------------------------------

// ∫₀¹ q'''² du + 1e-8 ∫₀¹ q''² du = aᵀ G a for q = Σ a_i u^i.
Mat5 objective_gram() {
    Mat5 g = Mat5::Zero();
    g(3, 3) = 36, g(3, 4) = g(4, 3) = 72, g(4, 4) = 192;  // q''' = 6 a3 + 24 a4 u
    Mat5 a = Mat5::Zero();                                // q'' = 2 a2 + 6 a3 u + 12 a4 u²
    a(2, 2) = 4, a(2, 3) = a(3, 2) = 6, a(2, 4) = a(4, 2) = 8;
    a(3, 3) = 12, a(3, 4) = a(4, 3) = 18, a(4, 4) = 144.0 / 5;
    return g + acceleration_weight * a;
}

// The row r with r·a = q^(k)(u), for u = 0 or 1.
Row5 derivative_row(int k, double u) {
    Row5 r = Row5::Zero();
    for (int i = k; i <= 4; ++i) {
        double factor = 1, power = 1;
        for (int j = 0; j < k; ++j) factor *= i - j;
        for (int j = k; j < i; ++j) power *= u;
        r[i] = factor * power;
    }
    return r;
}

// The coefficients (ascending) of Q = σ q^(order) / (u^zeros_start (1-u)^zeros_end)
// as rows acting on a: the zeros the border equalities force at u = 0 and
// u = 1, with their multiplicity (2 for q' at a rest end, where q' and q''
// both vanish: a double root). Dividing by u drops the constant term; by
// (1 - u), prefix sums (P = (1 - u) Q gives p_0 = q_0, p_i = q_i - q_{i-1});
// each division is exact when the equalities hold, and repeated once per
// zero. Contract: zeros_start + zeros_end < 5 - order (Q keeps a term).
QuotientMap quotient_map(int order, double sigma, int zeros_start, int zeros_end) {
    int terms = 5 - order;
    QuotientMap p = QuotientMap::Zero(terms, 5);
    for (int j = 0; j < terms; ++j) {
        double factor = 1;
        for (int i = 1; i <= order; ++i) factor *= j + i;
        p(j, j + order) = sigma * factor;
    }
    for (int z = 0; z < zeros_start; ++z) p = p.bottomRows(p.rows() - 1).eval();
    for (int z = 0; z < zeros_end; ++z) {
        QuotientMap q(p.rows() - 1, 5);
        Row5 running = Row5::Zero();
        for (Index i = 0; i < q.rows(); ++i) q.row(i) = running += p.row(i);
        p = q;
    }
    return p;
}

// The border equalities an end imposes (the orders k with q^(k) = 0 there),
// and how often it divides q' and q'' (the multiplicity of their zero there).
int equalities_at(AtomEnd end) { return end == AtomEnd::free ? 0 : end == AtomEnd::rest ? 2 : 1; }
int velocity_zeros(AtomEnd end) { return end == AtomEnd::extremum ? 1 : end == AtomEnd::rest ? 2 : 0; }
int acceleration_zeros(AtomEnd end) { return end == AtomEnd::inflection || end == AtomEnd::rest ? 1 : 0; }

double binomial(int n, int k) {
    double b = 1;
    for (int i = 1; i <= k; ++i) b = b * (n - k + i) / i;
    return b;
}

// Monomial (`terms` coefficients) to Bernstein coefficients of degree `degree`:
// b_i = Σ_{j ≤ i} C(i, j) / C(degree, j) a_j.
MatrixXd bernstein(int degree, Index terms) {
    MatrixXd b = MatrixXd::Zero(degree + 1, terms);
    for (int i = 0; i <= degree; ++i)
        for (int j = 0; j <= std::min<int>(i, static_cast<int>(terms) - 1); ++j) b(i, j) = binomial(i, j) / binomial(degree, j);
    return b;
}

double evaluate(const Coefficients& c, double u) {
    double v = 0;
    for (Index i = c.size() - 1; i >= 0; --i) v = v * u + c[i];
    return v;
}

// The minimum on [0, 1] of a polynomial of degree ≤ 3: at an end or where
// the derivative (a quadratic) vanishes.
double minimum_on_unit(const Coefficients& c) {
    double m = std::min(evaluate(c, 0), evaluate(c, 1));
    double d0 = c.size() > 1 ? c[1] : 0, d1 = c.size() > 2 ? 2 * c[2] : 0, d2 = c.size() > 3 ? 3 * c[3] : 0;
    auto consider = [&](double u) {
        if (u > 0 && u < 1) m = std::min(m, evaluate(c, u));
    };
    if (d2 == 0) {
        if (d1 != 0) consider(-d0 / d1);
    } else {
        double disc = d1 * d1 - 4 * d2 * d0;
        if (disc >= 0) {
            double root = -0.5 * (d1 + std::copysign(std::sqrt(disc), d1));
            if (root != 0) consider(d0 / root);
            consider(root / d2);
        }
    }
    return m;
}

struct Interval {
    double lo, hi;
    bool empty() const { return !(lo <= hi); }
};

Interval intersect(Interval a, Interval b) { return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)}; }

// ---- the normalized problem of one kind of atom -------------------------------

// Everything about an atom that does not depend on its duration or
// displacement: the same for every atom that speeds up or slows down between
// the same kinds of ends. x = start + D q(u), u = τ/T, a = particular + basis z.
// Next to a hold (a rest end) and at an inflection at the other end the five
// equalities leave nothing free: r = 0, the basis has no column.
struct Shape {
    AtomEnd start = AtomEnd::free, end = AtomEnd::free;
    Vec5 particular = Vec5::Zero();      // q(0) = 0, q(1) = 1, the border zeros
    Basis basis;                         // 5 × r, orthonormal null space of those equalities
    SmallSquare hessian;                 // 2 NᵀGN: the objective, per unit weight
    SmallVector gradient;                // 2 NᵀG a_p
    std::array<QuotientMap, 2> quotients;  // Q of q' and of q'' (rows on a)
    MatrixXd sign_rows;                  // Bernstein coefficients of both Q, in z: sign_rows z ≥ sigma
    VectorXd sigma;                      // margin - their value at z = 0
    Interval own{-infinity, infinity};   // r = 1: the z the sign rows allow; r = 0: {0, 0}, or empty
    std::vector<Eigen::Vector2d> vertices;  // r = 2: the polygon they allow
};

Shape make_shape(bool speeds_up, AtomEnd start, AtomEnd end, int control_points, double margin) {
    Shape s;
    s.start = start, s.end = end;
    using Transposed = Eigen::Matrix<double, 5, Eigen::Dynamic, 0, 5, 5>;
    Index k = 2 + equalities_at(start) + equalities_at(end);
    Transposed et(5, k);
    et.col(0) = derivative_row(0, 0).transpose();
    et.col(1) = derivative_row(0, 1).transpose();
    Index c = 2;
    for (auto [end_kind, u] : {std::pair{start, 0.0}, std::pair{end, 1.0}}) {
        if (end_kind == AtomEnd::extremum || end_kind == AtomEnd::rest) et.col(c++) = derivative_row(1, u).transpose();
        if (end_kind == AtomEnd::inflection || end_kind == AtomEnd::rest) et.col(c++) = derivative_row(2, u).transpose();
    }
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 5, 1> rhs = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 5, 1>::Zero(k);
    rhs[1] = 1;
    Eigen::HouseholderQR<Transposed> qr(et);
    Mat5 q = qr.householderQ();
    qr.matrixQR().topLeftCorner(k, k).triangularView<Eigen::Upper>().transpose().solveInPlace(rhs);
    s.particular = q.leftCols(k) * rhs;
    s.basis = q.rightCols(5 - k);

    const Mat5 gram = objective_gram();
    s.hessian = 2 * s.basis.transpose() * gram * s.basis;
    s.gradient = 2 * s.basis.transpose() * gram * s.particular;

    s.quotients = {quotient_map(1, 1, velocity_zeros(start), velocity_zeros(end)),
                   quotient_map(2, speeds_up ? 1 : -1, acceleration_zeros(start), acceleration_zeros(end))};
    MatrixXd bv = bernstein(control_points - 1, s.quotients[0].rows()) * s.quotients[0];
    MatrixXd ba = bernstein(control_points - 1, s.quotients[1].rows()) * s.quotients[1];
    MatrixXd on_a(bv.rows() + ba.rows(), 5);
    on_a << bv, ba;
    s.sign_rows = on_a * s.basis;
    s.sigma = margin - (on_a * s.particular).array();

    const MatrixXd& S = s.sign_rows;
    if (S.cols() == 0) {  // nothing free: the one quartic meets its signs, or nothing does
        s.own = (s.sigma.array() <= 0).all() ? Interval{0, 0} : Interval{infinity, -infinity};
    } else if (S.cols() == 1) {
        for (Index i = 0; i < S.rows(); ++i) {
            if (S(i, 0) > 0) s.own.lo = std::max(s.own.lo, s.sigma[i] / S(i, 0));
            if (S(i, 0) < 0) s.own.hi = std::min(s.own.hi, s.sigma[i] / S(i, 0));
            if (S(i, 0) == 0 && s.sigma[i] > 0) s.own = {infinity, -infinity};
        }
    } else if (S.cols() == 2) {  // vertices: pairs of rows met with equality, inside the others
        for (Index i = 0; i < S.rows(); ++i)
            for (Index j = i + 1; j < S.rows(); ++j) {
                double det = S(i, 0) * S(j, 1) - S(i, 1) * S(j, 0);
                if (std::abs(det) <= 1e-14 * S.row(i).norm() * S.row(j).norm()) continue;
                Eigen::Vector2d v((s.sigma[i] * S(j, 1) - S(i, 1) * s.sigma[j]) / det,
                                  (S(i, 0) * s.sigma[j] - s.sigma[i] * S(j, 0)) / det);
                bool inside = true;
                for (Index r = 0; r < S.rows() && inside; ++r)
                    inside = S.row(r).dot(v) - s.sigma[r] >= -1e-10 * (std::abs(s.sigma[r]) + S.row(r).norm() * v.norm());
                if (inside) s.vertices.push_back(v);
            }
    }
    return s;
}

// The shapes of the current options, built once per thread and options:
// 2 × 4 × 4 slots by (speeds up, start, end), 16 of them possible ends.
const Shape& shape_of(bool speeds_up, AtomEnd start, AtomEnd end, int control_points, double margin) {
    thread_local struct {
        int control_points = 0;
        double margin = 0;
        std::array<std::unique_ptr<Shape>, 32> shapes;
    } cache;
    if (cache.control_points != control_points || cache.margin != margin) {
        cache.control_points = control_points, cache.margin = margin;
        for (auto& shape : cache.shapes) shape.reset();
    }
    auto& slot = cache.shapes[static_cast<std::size_t>((speeds_up ? 16 : 0) + 4 * static_cast<int>(start) + static_cast<int>(end))];
    if (!slot) slot = std::make_unique<Shape>(make_shape(speeds_up, start, end, control_points, margin));
    return *slot;
}

// The range of f·z over the z a shape allows (r = 0, 1 or 2).
Interval range_of(const Shape& s, const SmallRow& f) {
    if (s.basis.cols() == 0) return s.own;  // {0, 0}: f has no column
    if (s.basis.cols() == 1) {
        if (s.own.empty()) return s.own;
        return {std::min(f[0] * s.own.lo, f[0] * s.own.hi), std::max(f[0] * s.own.lo, f[0] * s.own.hi)};
    }
    Interval range{infinity, -infinity};
    for (const Eigen::Vector2d& v : s.vertices) {
        double value = f[0] * v[0] + f[1] * v[1];
        range.lo = std::min(range.lo, value), range.hi = std::max(range.hi, value);
    }
    return range;
}

// ---- one atom of the track ------------------------------------------------

struct Atom {
    Kineteme kineteme{};
    double T = 0, D = 0, start_value = 0;
    bool hold = false;          // H: the start value, constant; no shape, in no block
    bool representable = true;  // D/T^i in the double range for i ≤ 4
    double log_weight = 0;      // log(D²/T⁵): the jerk of x is D²/T⁵ ∫q'''²
    const Shape* shape = nullptr;  // null for a hold
};

AtomEnd border_between(Kineteme from, Kineteme to) {
    if (is_hold(from) || is_hold(to)) return AtomEnd::rest;
    return velocity_sign(from) != velocity_sign(to) ? AtomEnd::extremum : AtomEnd::inflection;
}

// Whether a solved atom passes the exact checks: its own equalities, and
// both divided sign quantities at least half the margin on all of [0, 1].
bool passes(const Shape& s, const Vec5& a, double margin) {
    if (!a.allFinite()) return false;
    if (std::abs(derivative_row(0, 0) * a) > equality_check || std::abs(derivative_row(0, 1) * a - 1) > equality_check)
        return false;
    for (auto [end, u] : {std::pair{s.start, 0.0}, std::pair{s.end, 1.0}}) {
        if (velocity_zeros(end) > 0 && std::abs(derivative_row(1, u) * a) > equality_check) return false;
        if (acceleration_zeros(end) > 0 && std::abs(derivative_row(2, u) * a) > equality_check) return false;
    }
    for (const QuotientMap& quotient : s.quotients)
        if (!(minimum_on_unit(quotient * a) >= margin / 2)) return false;
    return true;
}

// The coupling across the border between atoms a and b, in their z:
// left z_a + right z_b = rhs. In a, the velocities (inflection) or
// accelerations (extremum) D/T q'(1) = D'/T' q'(0) or D/T² q''(1) = D'/T'² q''(0),
// scaled so that the larger of the two scales is 1.
struct Coupling {
    SmallRow left, right;
    double rhs;
};

Coupling coupling(const Atom& a, const Atom& b) {
    int order = a.shape->end == AtomEnd::inflection ? 1 : 2;
    double sa = a.D / a.T, sb = b.D / b.T;
    if (order == 2) sa /= a.T, sb /= b.T;
    double scale = std::max(std::abs(sa), std::abs(sb));
    Row5 left = (sa / scale) * derivative_row(order, 1), right = -(sb / scale) * derivative_row(order, 0);
    return {left * a.shape->basis, right * b.shape->basis,
            -(left.dot(a.shape->particular) + right.dot(b.shape->particular))};
}

enum class Link { cut, kept, candidate };

// ---- the relaxation driver (header: "Infeasibility, and the relaxation order")
//
// Couplings are decided first, by propagating what each atom may still do
// along the chain (every inner atom has one free parameter, and a coupling
// ties two neighbours: ρ z_{k+1} = γ - ℓ z_k, so the values ℓ z_k the atoms
// so far allow form an interval); then each final block of coupled atoms is
// solved as one QP.
class TrackSolver {
public:
    TrackSolver(const std::vector<Atom>& atoms, const SmoothOptions& options, std::vector<SynthesisNote>* notes)
        : atoms_(atoms), options_(options), notes_(notes),
          links_(atoms.empty() ? 0 : atoms.size() - 1, Link::cut), a_(atoms.size(), Vec5::Zero()) {}

    // The normalized coefficients of every representable atom.
    std::vector<Vec5> solve() {
        if (options_.continuity >= 1) pass(AtomEnd::inflection);
        if (options_.continuity >= 2) pass(AtomEnd::extremum);
        std::vector<Vec5> block;
        for (std::size_t first = 0; first < atoms_.size();) {
            std::size_t last = first;
            while (last + 1 < atoms_.size() && links_[last] == Link::kept) ++last;
            if (atoms_[first].hold || !atoms_[first].representable) {
                first = last + 1;
                continue;
            }
            if (solve_block(first, last, block)) {
                std::copy(block.begin(), block.end(), a_.begin() + static_cast<std::ptrdiff_t>(first));
            } else {  // not expected (the propagation found the block feasible): its couplings go
                for (std::size_t k = first; k <= last; ++k) {
                    if (k < last) cut(k, "rounding trouble");
                    a_[k] = solve_block(k, k, block) ? block[0] : fixed(k, "no solution found");
                }
            }
            first = last + 1;
        }
        for (std::size_t k = 0; k < atoms_.size(); ++k)
            if (!atoms_[k].hold && atoms_[k].representable && !passes(*atoms_[k].shape, a_[k], options_.margin))
                a_[k] = fixed(k, "rounding trouble");
        return a_;
    }

private:
    static constexpr std::size_t none = static_cast<std::size_t>(-1);

    void note(std::size_t atom, std::string what) {
        if (notes_) notes_->push_back({atom, std::move(what)});
    }

    Vec5 fixed(std::size_t k, const std::string& why) {
        note(k, why + ": a fixed quartic of its kind, continuity with the neighbours relaxed");
        auto shape = fallback_shape(atoms_[k].kineteme, atoms_[k].shape->start, atoms_[k].shape->end);
        return Vec5(shape.data());
    }

    void cut(std::size_t border, const std::string& why) {
        links_[border] = Link::cut;
        bool inflection = atoms_[border].shape->end == AtomEnd::inflection;
        note(border + 1, (inflection ? "velocity jumps at the inflection before this atom: "
                                     : "acceleration jumps at the extremum before this atom: ") +
                             why + (inflection ? " (C1 relaxed)" : " (C2 relaxed)"));
    }

    // Makes every border of `kind` between representable atoms a candidate,
    // then settles them chain by chain, greedily in time order: from each
    // start, the couplings before the first conflict are kept, the last
    // candidate at or before it is cut, and the walk starts again after it.
    void pass(AtomEnd kind) {
        std::size_t n = atoms_.size();
        for (std::size_t b = 0; b + 1 < n; ++b)
            if (atoms_[b].shape && atoms_[b].shape->end == kind && atoms_[b].representable && atoms_[b + 1].representable)
                links_[b] = Link::candidate;
        for (std::size_t first = 0; first < n;) {
            std::size_t last = first;
            while (last + 1 < n && links_[last] != Link::cut) ++last;
            for (std::size_t start = first; start < last;) {
                std::size_t conflict = first_conflict(start, last);
                std::size_t c = conflict == none ? last : conflict;
                if (conflict != none) {
                    while (c > start && links_[c] != Link::candidate) --c;
                    if (links_[c] != Link::candidate) c = conflict;  // not expected: a unit alone is feasible
                }
                for (std::size_t b = start; b < c; ++b)
                    if (links_[b] == Link::candidate) links_[b] = Link::kept;
                if (conflict == none) break;
                cut(c, "no quartics keep it continuous with the border and sign conditions");
                start = c + 1;
            }
            first = last + 1;
        }
    }

    // Walks atoms first..last with every border inside coupled; returns the
    // first border past which no common solution is left, or none.
    std::size_t first_conflict(std::size_t first, std::size_t last) const {
        Coupling c = coupling(atoms_[first], atoms_[first + 1]);
        Interval reach = range_of(*atoms_[first].shape, c.left);  // the values of ℓ z_b still possible
        for (std::size_t b = first; b < last; ++b) {
            if (reach.empty()) return b;
            const Shape& next = *atoms_[b + 1].shape;
            Interval target{c.rhs - reach.hi, c.rhs - reach.lo};  // what ρ z_{b+1} must be
            if (next.basis.cols() == 0) {  // nothing free (next to a hold): ρ z is 0, up to rounding
                if (next.own.empty() || target.lo > fixed_match || target.hi < -fixed_match) return b;
                if (b + 1 < last) {
                    c = coupling(atoms_[b + 1], atoms_[b + 2]);
                    reach = {0, 0};  // c.left has no column
                }
                continue;
            }
            if (next.basis.cols() > 1) {  // the track's last atom: does its own range meet the target?
                if (intersect(range_of(next, c.right), target).empty()) return b;
                continue;
            }
            double rho = c.right[0];
            Interval z = next.own;
            if (std::abs(rho) > 1e-12 * (c.left.norm() + std::abs(rho))) {
                Interval forced{target.lo / rho, target.hi / rho};
                if (rho < 0) std::swap(forced.lo, forced.hi);
                z = intersect(z, forced);
            } else if (target.lo > 0 || target.hi < 0) {
                return b;
            }
            if (z.empty()) return b;
            if (b + 1 < last) {
                c = coupling(atoms_[b + 1], atoms_[b + 2]);
                double l = c.left[0];
                reach = {std::min(l * z.lo, l * z.hi), std::max(l * z.lo, l * z.hi)};
            }
        }
        return none;
    }

    // The QP of atoms [first, last] with every kept coupling inside. On
    // success fills out[k - first].
    bool solve_block(std::size_t first, std::size_t last, std::vector<Vec5>& out) {
        offset_.clear();
        Index n = 0, rows = 0, nonzeros = 0, couplings = 0;
        double top = -infinity;
        // An atom with nothing free (next to a hold) adds no variable and no
        // row (its signs hold: own is {0, 0}); a coupling between two such
        // atoms, found to hold, no row either.
        auto coupled = [&](std::size_t k) {
            return k < last && links_[k] == Link::kept &&
                   atoms_[k].shape->basis.cols() + atoms_[k + 1].shape->basis.cols() > 0;
        };
        for (std::size_t k = first; k <= last; ++k) {
            const Shape& s = *atoms_[k].shape;
            offset_.push_back(n);
            n += s.basis.cols();
            if (s.basis.cols() > 0) rows += s.sign_rows.rows(), nonzeros += s.sign_rows.size();
            couplings += coupled(k);
            top = std::max(top, atoms_[k].log_weight);
        }
        QuadraticProgram qp;
        qp.hessian = MatrixXd::Zero(n, n);
        qp.gradient = VectorXd::Zero(n);
        qp.inequality_rhs.resize(rows);
        qp.inequalities = SparseRows(rows, n);
        qp.inequalities.reserve(nonzeros);
        qp.equality_rhs.resize(couplings);
        qp.equalities = SparseRows(couplings, n);
        qp.equalities.reserve(6 * couplings);
        Index row = 0, coupling_row = 0;
        for (std::size_t k = first; k <= last; ++k) {
            const Shape& s = *atoms_[k].shape;
            Index o = offset_[k - first], r = s.basis.cols();
            double w = std::max(weight_floor, std::exp(atoms_[k].log_weight - top));
            qp.hessian.block(o, o, r, r) = w * s.hessian;
            qp.gradient.segment(o, r) = w * s.gradient;
            for (Index i = 0; r > 0 && i < s.sign_rows.rows(); ++i, ++row) {
                qp.inequalities.startVec(row);
                for (Index j = 0; j < r; ++j) qp.inequalities.insertBack(row, o + j) = s.sign_rows(i, j);
                qp.inequality_rhs[row] = s.sigma[i];
            }
            if (coupled(k)) {
                Coupling c = coupling(atoms_[k], atoms_[k + 1]);
                qp.equalities.startVec(coupling_row);
                for (Index j = 0; j < r; ++j) qp.equalities.insertBack(coupling_row, o + j) = c.left[j];
                for (Index j = 0; j < c.right.size(); ++j) qp.equalities.insertBack(coupling_row, o + r + j) = c.right[j];
                qp.equality_rhs[coupling_row++] = c.rhs;
            }
        }
        qp.inequalities.finalize();
        qp.equalities.finalize();
        out.resize(last - first + 1);
        if (n == 0) {  // nothing free (atoms next to holds): the fixed quartics
            for (std::size_t k = first; k <= last; ++k) out[k - first] = atoms_[k].shape->particular;
            return true;
        }
        QpResult result = solve_qp(qp);
        if (result.status != QpStatus::optimal) return false;
        for (std::size_t k = first; k <= last; ++k) {
            const Shape& s = *atoms_[k].shape;
            out[k - first] = s.particular + s.basis * result.x.segment(offset_[k - first], s.basis.cols());
        }
        return true;
    }

    const std::vector<Atom>& atoms_;
    SmoothOptions options_;
    std::vector<SynthesisNote>* notes_;
    std::vector<Link> links_;  // links_[b]: the border between atoms b and b + 1
    std::vector<Vec5> a_;
    std::vector<Index> offset_;  // solve_block's scratch
};

[[noreturn]] void reject(const std::string& why) { throw std::invalid_argument("smooth_curve: " + why); }

}  // namespace

std::array<double, 5> fallback_shape(Kineteme k, AtomEnd start, AtomEnd end) {
    // Speeding-up shapes (q'' > 0), by (start, end); the others are reflected:
    // p(u) = 1 - q(1 - u) with q for the swapped ends.
    using Shape5 = std::array<double, 5>;
    auto speeding = [](AtomEnd s, AtomEnd e) -> Shape5 {
        bool inflection_end = e == AtomEnd::inflection;
        if (s == AtomEnd::rest) return inflection_end ? Shape5{0, 0, 0, 2, -1} : Shape5{0, 0, 0, 1, 0};  // the only one; u³
        if (s == AtomEnd::extremum) return inflection_end ? Shape5{0, 0, 1.5, -0.5, 0} : Shape5{0, 0, 1, 0, 0};
        if (s == AtomEnd::inflection) return inflection_end ? Shape5{0, 0.5, 0, 1, -0.5} : Shape5{0, 0.5, 0, 0.5, 0};
        return inflection_end ? Shape5{0, 0.5, 0.75, -0.25, 0} : Shape5{0, 0.5, 0.5, 0, 0};
    };
    if (is_hold(k)) throw std::invalid_argument("fallback_shape: a hold is constant, it has no shape");
    if (speeds_up(k)) {
        if (end == AtomEnd::extremum || end == AtomEnd::rest)
            throw std::invalid_argument("fallback_shape: a speeding-up atom cannot end at an extremum or at rest");
        return speeding(start, end);
    }
    if (start == AtomEnd::extremum || start == AtomEnd::rest)
        throw std::invalid_argument("fallback_shape: a slowing-down atom cannot start at an extremum or at rest");
    Shape5 q = speeding(end, start), p{};
    for (int j = 0; j <= 4; ++j) {  // the coefficient of u^j in q(1 - u) is (-1)^j Σ_i q_i C(i, j)
        double sum = 0;
        for (int i = j; i <= 4; ++i) sum += q[static_cast<std::size_t>(i)] * binomial(i, j);
        p[static_cast<std::size_t>(j)] = j % 2 == 0 ? -sum : sum;
    }
    p[0] += 1;
    return p;
}

TrackCurve smooth_curve(const checked::Track& track, double rate, const SmoothOptions& options,
                        std::vector<SynthesisNote>* notes) {
    if (options.continuity < 0 || options.continuity > 2) reject("continuity must be 0, 1 or 2");
    if (options.sign_points < 4 || options.sign_points > 64) reject("sign_points must lie in [4, 64]");
    if (!(options.margin > 0 && options.margin <= 0.5)) reject("margin must lie in (0, 0.5]");
    if (!(std::isfinite(rate) && rate > 0)) reject("rate must be finite and positive");
    if (!std::isfinite(track.initial)) reject("the initial value is not finite");
    TrackCurve curve;
    curve.constant = track.initial;
    if (track.form == checked::TrackForm::constant) return curve;
    if (track.form != checked::TrackForm::quantitative || track.atoms.empty()) reject("the track has no atoms to compile");

    const auto& in = track.atoms;
    std::size_t notes_before = notes ? notes->size() : 0;
    std::vector<Atom> atoms(in.size());
    double frames_before = 0, value = track.initial;
    for (std::size_t k = 0; k < in.size(); ++k) {
        std::string where = "atom " + std::to_string(k) + ": ";
        if (!(std::isfinite(in[k].frames) && in[k].frames > 0)) reject(where + "frames must be finite and positive");
        double d = in[k].displacement;
        bool hold = is_hold(in[k].kineteme);
        if (hold && d != 0) reject(where + "a hold's displacement must be exactly 0");
        if (!hold && !(std::isfinite(d) && d != 0 && (d > 0) == (velocity_sign(in[k].kineteme) > 0)))
            reject(where + "displacement must be finite, non-zero and of the kineteme's velocity sign");
        if (k > 0 && classify(in[k - 1].kineteme, in[k].kineteme) != Transition::allowed)
            reject(where + "transition " + to_char(in[k - 1].kineteme) + "->" + to_char(in[k].kineteme) + " not allowed");
        Piece piece;
        piece.start = frames_before / rate;
        piece.duration = in[k].frames / rate;
        frames_before += in[k].frames;
        if (!(std::isnormal(piece.duration) && std::isfinite(frames_before / rate) && std::isfinite(value + d)))
            reject(where + "duration or value out of the double range");
        curve.pieces.push_back(piece);

        Atom& a = atoms[k];
        a.kineteme = in[k].kineteme, a.T = piece.duration, a.D = d, a.start_value = value;
        if (hold) {  // constant; its neighbours' ends at its borders are rest ends
            a.hold = true;
            continue;
        }
        double scaled = d;
        for (int i = 1; i <= 4; ++i) a.representable = a.representable && std::isnormal(scaled /= a.T);
        a.log_weight = 2 * std::log(std::abs(d)) - 5 * std::log(a.T);
        // A missing neighbour (header): nothing, or the paper's choice — the
        // only one possible, or the extremum where there are two.
        bool speeding = speeds_up(in[k].kineteme);
        AtomEnd start = k > 0             ? border_between(in[k - 1].kineteme, in[k].kineteme)
                        : options.free_ends ? AtomEnd::free
                        : speeding          ? AtomEnd::extremum
                                            : AtomEnd::inflection;
        AtomEnd end = k + 1 < in.size()    ? border_between(in[k].kineteme, in[k + 1].kineteme)
                      : options.free_ends ? AtomEnd::free
                      : speeding          ? AtomEnd::inflection
                                          : AtomEnd::extremum;
        a.shape = &shape_of(speeds_up(a.kineteme), start, end, options.sign_points, options.margin);
        value += d;
    }

    std::vector<Vec5> a = TrackSolver(atoms, options, notes).solve();

    for (std::size_t k = 0; k < atoms.size(); ++k) {
        const Atom& m = atoms[k];
        Piece& piece = curve.pieces[k];
        if (m.hold) {
            piece.c = {m.start_value, 0, 0, 0, 0};
            continue;
        }
        bool ok = m.representable;
        if (ok) {  // c_i = D a_i / T^i, divided step by step
            piece.c[0] = m.start_value;
            for (int i = 1; i <= 4; ++i) {
                double ci = m.D * a[k][i];
                for (int j = 0; j < i; ++j) ci /= m.T;
                piece.c[static_cast<std::size_t>(i)] = ci;
                ok = ok && std::isfinite(ci);
            }
        }
        if (!ok) {
            double slope = m.D / m.T;
            bool line = std::isfinite(slope) && slope != 0;
            piece.c = {m.start_value, line ? slope : 0, 0, 0, 0};
            if (notes)
                notes->push_back({k, line ? "quartic coefficients out of the double range: straight line, border "
                                            "and sign conditions relaxed, coupled to nothing"
                                          : "even the slope is out of the double range: held at the start value, "
                                            "the end value is reached only by the next atom"});
        }
    }
    if (notes)
        std::stable_sort(notes->begin() + static_cast<std::ptrdiff_t>(notes_before), notes->end(),
                         [](const SynthesisNote& x, const SynthesisNote& y) { return x.atom < y.atom; });
    return curve;
}

double total_jerk(const TrackCurve& curve) {
    double sum = 0;
    for (const Piece& p : curve.pieces) {
        double t = p.duration, c3 = p.c[3], c4 = p.c[4];
        sum += 36 * c3 * c3 * t + 144 * c3 * c4 * t * t + 192 * c4 * c4 * t * t * t;  // ∫₀ᵀ (6 c3 + 24 c4 τ)² dτ
    }
    return sum;
}

}  // namespace hal::compiler
