#include "compiler/active_set_qp.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace hal::compiler {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double infinity = std::numeric_limits<double>::infinity();
// A vector is zero when its norm is below this fraction of the norm of the
// vector it was projected from (a constraint dependent on the active ones).
constexpr double dependence = 1e-12;
// Violations (distances, rows being unit) smaller than this, relative to the
// size of x and of the right-hand side, are rounding.
constexpr double feasibility = 1e-11;

bool finite(const SparseRows& rows) {
    for (Index r = 0; r < rows.outerSize(); ++r)
        for (SparseRows::InnerIterator it(rows, r); it; ++it)
            if (!std::isfinite(it.value())) return false;
    return true;
}

// The dual method's state: the iterate, the active set with its multipliers,
// and the factors J (Jᵀ H J = I) and R (Jᵀ N_active = [R; 0]).
class DualSolver {
public:
    explicit DualSolver(const QuadraticProgram& qp)
        : qp_(qp), n_(qp.hessian.rows()), p_(qp.equalities.rows()), m_(qp.inequalities.rows()) {
        // J = L⁻ᵀ and x = -H⁻¹g, block by block when H is block diagonal.
        J_ = MatrixXd::Zero(n_, n_);
        x_.resize(n_);
        for (Index start = 0, reach = 0, j = 0; j < n_; ++j) {
            for (Index i = n_ - 1; i > reach; --i)
                if (qp.hessian(i, j) != 0) {
                    reach = i;
                    break;
                }
            if (reach > j) continue;
            Index size = j + 1 - start;
            Eigen::LLT<MatrixXd> llt(qp.hessian.block(start, start, size, size));
            if (llt.info() != Eigen::Success) throw std::invalid_argument("solve_qp: the Hessian is not positive definite");
            J_.block(start, start, size, size) = llt.matrixU().solve(MatrixXd::Identity(size, size));
            x_.segment(start, size) = -llt.solve(qp.gradient.segment(start, size));
            start = j + 1, reach = j + 1;
        }
        R_ = MatrixXd::Zero(n_, n_);
        u_ = VectorXd::Zero(n_);
        d_ = z_ = r_ = VectorXd::Zero(n_);
        scale_.resize(p_ + m_);
        for (Index i = 0; i < p_ + m_; ++i) {
            double norm = row_norm(i);
            scale_[i] = norm > 0 ? 1 / norm : 0;
        }
        active_flag_.assign(static_cast<std::size_t>(p_ + m_), false);
        limit_ = 20 * (n_ + p_ + m_) + 100;
    }

    QpResult run() {
        QpResult result;
        result.status = solve();
        result.iterations = iterations_;
        result.x = x_;
        result.equality_multipliers = VectorXd::Zero(p_);
        result.inequality_multipliers = VectorXd::Zero(m_);
        if (result.status != QpStatus::optimal || q() == 0) return result;
        // H x + g = N u over the active (normalized) rows, and J₁ᵀN = R: u = R⁻¹J₁ᵀ(Hx + g).
        Index k = q();
        VectorXd u = J_.leftCols(k).transpose() * (qp_.hessian.selfadjointView<Eigen::Lower>() * x_ + qp_.gradient);
        R_.topLeftCorner(k, k).triangularView<Eigen::Upper>().solveInPlace(u);
        for (Index i = 0; i < k; ++i) {
            Index id = active_[static_cast<std::size_t>(i)];
            double multiplier = u[i] * scale_[id];
            if (id < p_) result.equality_multipliers[id] = multiplier;
            else result.inequality_multipliers[id - p_] = std::max(0.0, multiplier);
        }
        return result;
    }

private:
    Index q() const { return static_cast<Index>(active_.size()); }
    bool equality(Index id) const { return id < p_; }
    const SparseRows& rows(Index id) const { return equality(id) ? qp_.equalities : qp_.inequalities; }
    Index row(Index id) const { return equality(id) ? id : id - p_; }
    double rhs(Index id) const { return equality(id) ? qp_.equality_rhs[id] : qp_.inequality_rhs[id - p_]; }

    double row_norm(Index id) const {
        double sum = 0;
        for (SparseRows::InnerIterator it(rows(id), row(id)); it; ++it) sum += it.value() * it.value();
        return std::sqrt(sum);
    }
    // Normalized slack n_iᵀx - b_i, and its rounding tolerance.
    double slack(Index id) const {
        double sum = 0;
        for (SparseRows::InnerIterator it(rows(id), row(id)); it; ++it) sum += it.value() * x_[it.col()];
        return (sum - rhs(id)) * scale_[id];
    }
    // x_size_ is |x|∞, refreshed where x changes.
    double tolerance(Index id) const { return feasibility * (1 + x_size_ + std::abs(rhs(id)) * scale_[id]); }
    void moved() { x_size_ = x_.lpNorm<Eigen::Infinity>(); }

    // d = Jᵀn for constraint `id`, and whether it is independent of the
    // active ones (d₂ ≠ 0, curvature zᵀn = |d₂|²).
    void project(Index id) {
        d_.setZero();
        for (SparseRows::InnerIterator it(rows(id), row(id)); it; ++it)
            d_ += (it.value() * scale_[id]) * J_.row(it.col()).transpose();
        Index k = q();
        curvature_ = d_.tail(n_ - k).squaredNorm();
        independent_ = curvature_ > dependence * dependence * d_.squaredNorm();
    }

    // With d: the primal direction z = J₂d₂, and the dual direction r = R⁻¹d₁
    // on the active inequalities (R's lower right block: equalities are never
    // dropped, so their part of r is not needed).
    void directions(Index id) {
        project(id);
        Index k = q(), e = equalities_active_;
        z_.noalias() = J_.rightCols(n_ - k) * d_.tail(n_ - k);
        r_.segment(e, k - e) = d_.segment(e, k - e);
        R_.block(e, e, k - e, k - e).triangularView<Eigen::Upper>().solveInPlace(r_.segment(e, k - e));
    }

    // Rotates columns a and b of J by (c, s): a' = c a + s b, b' = -s a + c b.
    void rotate_J(Index a, Index b, double c, double s) {
        for (Index i = 0; i < n_; ++i) {
            double ja = J_(i, a), jb = J_(i, b);
            J_(i, a) = c * ja + s * jb;
            J_(i, b) = -s * ja + c * jb;
        }
    }

    // Adds constraint `id` (d_ computed for it) with multiplier `u`: Givens
    // rotations of J's columns, from the last, map d₂ to (|d₂|, 0, ...). Zero
    // entries of d cost nothing, which keeps a chain of couplings cheap: each
    // one only reaches the few columns of the atoms it ties.
    void add(Index id, double u) {
        for (Index j = n_ - 1; j > q(); --j) {
            double a = d_[j - 1], b = d_[j];
            if (b == 0) continue;
            double h = std::hypot(a, b);
            d_[j - 1] = h;
            d_[j] = 0;
            rotate_J(j - 1, j, a / h, b / h);
        }
        Index k = q();
        R_.col(k).head(k + 1) = d_.head(k + 1);
        u_[k] = u;
        active_.push_back(id);
        active_flag_[static_cast<std::size_t>(id)] = true;
    }

    // Drops the active constraint at position l and restores R's triangle.
    void drop(Index l) {
        Index k = q();
        for (Index j = l; j + 1 < k; ++j) {
            R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
            u_[j] = u_[j + 1];
        }
        for (Index j = l; j + 1 < k; ++j) {
            double a = R_(j, j), b = R_(j + 1, j);
            if (b == 0) continue;
            double h = std::hypot(a, b), c = a / h, s = b / h;
            R_(j, j) = h;
            R_(j + 1, j) = 0;
            for (Index col = j + 1; col + 1 < k; ++col) {
                double ra = R_(j, col), rb = R_(j + 1, col);
                R_(j, col) = c * ra + s * rb;
                R_(j + 1, col) = -s * ra + c * rb;
            }
            rotate_J(j, j + 1, c, s);
        }
        R_.col(k - 1).setZero();
        active_flag_[static_cast<std::size_t>(active_[static_cast<std::size_t>(l)])] = false;
        active_.erase(active_.begin() + l);
    }

    QpStatus solve() {
        // Equalities first, never dropped. Added one by one to the factors
        // only; then x jumps to the equality-constrained minimum at once:
        // x = x₀ + J₁w with Rᵀw = b - Nᵀx₀ (the step lies in the active
        // normals' span, where J₁ᵀN = R).
        std::vector<Index> redundant;
        for (Index id = 0; id < p_; ++id) {
            if (scale_[id] == 0) {
                if (std::abs(rhs(id)) > feasibility) return QpStatus::infeasible;
                continue;
            }
            project(id);
            if (independent_) add(id, 0);
            else redundant.push_back(id);
        }
        if (Index k = q(); k > 0) {
            VectorXd w(k);
            for (Index i = 0; i < k; ++i) w[i] = -slack(active_[static_cast<std::size_t>(i)]);
            R_.topLeftCorner(k, k).triangularView<Eigen::Upper>().transpose().solveInPlace(w);
            x_.noalias() += J_.leftCols(k) * w;
        }
        moved();
        for (Index id : redundant)
            if (std::abs(slack(id)) > tolerance(id)) return QpStatus::infeasible;
        equalities_active_ = q();
        for (Index j = 0; j < m_; ++j)
            if (scale_[p_ + j] == 0 && qp_.inequality_rhs[j] > feasibility) return QpStatus::infeasible;

        while (true) {
            if (++iterations_ > limit_) return QpStatus::iteration_limit;
            // The most violated inactive inequality.
            Index violated = -1;
            double worst = 0;
            for (Index id = p_; id < p_ + m_; ++id) {
                if (active_flag_[static_cast<std::size_t>(id)] || scale_[id] == 0) continue;
                double s = slack(id);
                if (s < -tolerance(id) && s < worst) {
                    worst = s;
                    violated = id;
                }
            }
            if (violated < 0) return QpStatus::optimal;

            double u_plus = 0;
            double s = worst;
            while (true) {
                if (++iterations_ > limit_) return QpStatus::iteration_limit;
                directions(violated);
                // Partial step: the largest before an active inequality's multiplier reaches 0.
                double t1 = infinity;
                Index leaving = -1;
                for (Index k = equalities_active_; k < q(); ++k) {
                    if (r_[k] > 0 && u_[k] / r_[k] < t1) {
                        t1 = u_[k] / r_[k];
                        leaving = k;
                    }
                }
                // Full step: the one that makes the violated constraint active.
                double t2 = independent_ ? std::max(0.0, -s / curvature_) : infinity;
                if (t1 == infinity && t2 == infinity) return QpStatus::infeasible;
                double t = std::min(t1, t2);
                if (t2 < infinity) x_ += t * z_, moved();
                u_.segment(equalities_active_, q() - equalities_active_) -= t * r_.segment(equalities_active_, q() - equalities_active_);
                u_plus += t;
                if (t2 <= t1) {
                    add(violated, u_plus);
                    break;
                }
                drop(leaving);
                s = slack(violated);
            }
        }
    }

    const QuadraticProgram& qp_;
    Index n_, p_, m_;
    MatrixXd J_, R_;
    VectorXd x_, u_, d_, z_, r_;
    VectorXd scale_;  // 1 / row norm, 0 for a zero row
    std::vector<Index> active_;
    std::vector<bool> active_flag_;
    Index equalities_active_ = 0;
    bool independent_ = false;
    double x_size_ = 0;
    double curvature_ = 0;
    int iterations_ = 0;
    Index limit_ = 0;
};

}  // namespace

QpResult solve_qp(const QuadraticProgram& qp) {
    Index n = qp.hessian.rows();
    if (qp.hessian.cols() != n || qp.gradient.size() != n || qp.equalities.cols() != n ||
        qp.inequalities.cols() != n || qp.equality_rhs.size() != qp.equalities.rows() ||
        qp.inequality_rhs.size() != qp.inequalities.rows())
        throw std::invalid_argument("solve_qp: dimensions do not agree");
    if (!qp.hessian.allFinite() || !qp.gradient.allFinite() || !qp.equality_rhs.allFinite() ||
        !qp.inequality_rhs.allFinite() || !finite(qp.equalities) || !finite(qp.inequalities))
        throw std::invalid_argument("solve_qp: a number is not finite");
    if (n == 0) {
        QpResult empty;
        bool ok = (qp.equality_rhs.array().abs() <= feasibility).all() && (qp.inequality_rhs.array() <= feasibility).all();
        empty.status = ok ? QpStatus::optimal : QpStatus::infeasible;
        empty.equality_multipliers = VectorXd::Zero(qp.equalities.rows());
        empty.inequality_multipliers = VectorXd::Zero(qp.inequalities.rows());
        return empty;
    }
    if (!qp.equalities.isCompressed() || !qp.inequalities.isCompressed()) {
        QuadraticProgram compressed = qp;
        compressed.equalities.makeCompressed();
        compressed.inequalities.makeCompressed();
        return DualSolver(compressed).run();
    }
    return DualSolver(qp).run();
}

}  // namespace hal::compiler
