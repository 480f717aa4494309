// The dual active-set QP solver on textbook problems with known solutions,
// and on random problems checked through their KKT conditions.
#include "compiler/active_set_qp.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <vector>

namespace hal::compiler {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

SparseRows rows(int cols, std::initializer_list<std::initializer_list<double>> values) {
    MatrixXd dense(static_cast<Eigen::Index>(values.size()), cols);
    int r = 0;
    for (auto row : values) {
        int c = 0;
        for (double v : row) dense(r, c++) = v;
        ++r;
    }
    return dense.sparseView();
}

VectorXd vec(std::initializer_list<double> values) {
    VectorXd v(static_cast<Eigen::Index>(values.size()));
    int i = 0;
    for (double x : values) v[i++] = x;
    return v;
}

QuadraticProgram problem(MatrixXd h, VectorXd g) {
    QuadraticProgram qp;
    auto n = h.rows();
    qp.hessian = std::move(h);
    qp.gradient = std::move(g);
    qp.equalities = SparseRows(0, n);
    qp.equality_rhs = VectorXd(0);
    qp.inequalities = SparseRows(0, n);
    qp.inequality_rhs = VectorXd(0);
    return qp;
}

TEST(ActiveSetQp, UnconstrainedIsTheStationaryPoint) {
    QuadraticProgram qp = problem(vec({2, 4}).asDiagonal(), vec({-2, -8}));
    QpResult r = solve_qp(qp);
    ASSERT_EQ(r.status, QpStatus::optimal);
    EXPECT_NEAR(r.x[0], 1, 1e-14);
    EXPECT_NEAR(r.x[1], 2, 1e-14);
}

// Nocedal & Wright, Numerical Optimization (2006), Example 16.2.
TEST(ActiveSetQp, EqualityConstrainedNocedalWright16_2) {
    MatrixXd h(3, 3);
    h << 6, 2, 1, 2, 5, 2, 1, 2, 4;
    QuadraticProgram qp = problem(h, vec({-8, -3, -3}));
    qp.equalities = rows(3, {{1, 0, 1}, {0, 1, 1}});
    qp.equality_rhs = vec({3, 0});
    QpResult r = solve_qp(qp);
    ASSERT_EQ(r.status, QpStatus::optimal);
    EXPECT_NEAR(r.x[0], 2, 1e-12);
    EXPECT_NEAR(r.x[1], -1, 1e-12);
    EXPECT_NEAR(r.x[2], 1, 1e-12);
    EXPECT_NEAR(r.equality_multipliers[0], 3, 1e-12);
    EXPECT_NEAR(r.equality_multipliers[1], -2, 1e-12);
}

// Nocedal & Wright, Example 16.4: min (x1-1)² + (x2-2.5)² over a pentagon.
TEST(ActiveSetQp, InequalityConstrainedNocedalWright16_4) {
    QuadraticProgram qp = problem(2 * MatrixXd::Identity(2, 2), vec({-2, -5}));
    qp.inequalities = rows(2, {{1, -2}, {-1, -2}, {-1, 2}, {1, 0}, {0, 1}});
    qp.inequality_rhs = vec({-2, -6, -2, 0, 0});
    QpResult r = solve_qp(qp);
    ASSERT_EQ(r.status, QpStatus::optimal);
    EXPECT_NEAR(r.x[0], 1.4, 1e-12);
    EXPECT_NEAR(r.x[1], 1.7, 1e-12);
    EXPECT_NEAR(r.inequality_multipliers[0], 0.8, 1e-12);
    for (int j = 1; j < 5; ++j) EXPECT_EQ(r.inequality_multipliers[j], 0) << j;
}

// The example of R's quadprog::solve.QP (Turlach's port of Goldfarb-Idnani):
// solution (10, 22, 44) / 21, two constraints active.
TEST(ActiveSetQp, QuadprogDocumentationExample) {
    QuadraticProgram qp = problem(MatrixXd::Identity(3, 3), vec({0, -5, 0}));
    qp.inequalities = rows(3, {{-4, -3, 0}, {2, 1, 0}, {0, -2, 1}});
    qp.inequality_rhs = vec({-8, 2, 0});
    QpResult r = solve_qp(qp);
    ASSERT_EQ(r.status, QpStatus::optimal);
    EXPECT_NEAR(r.x[0], 10.0 / 21, 1e-12);
    EXPECT_NEAR(r.x[1], 22.0 / 21, 1e-12);
    EXPECT_NEAR(r.x[2], 44.0 / 21, 1e-12);
    EXPECT_EQ(r.inequality_multipliers[0], 0);
    EXPECT_GT(r.inequality_multipliers[1], 0);
    EXPECT_GT(r.inequality_multipliers[2], 0);
}

// Three constraints through the optimum (degenerate): x = (1, 1).
TEST(ActiveSetQp, DegenerateVertex) {
    QuadraticProgram qp = problem(2 * MatrixXd::Identity(2, 2), vec({-4, -4}));
    qp.inequalities = rows(2, {{-1, 0}, {0, -1}, {-1, -1}, {-1, -1}});
    qp.inequality_rhs = vec({-1, -1, -2, -2});
    QpResult r = solve_qp(qp);
    ASSERT_EQ(r.status, QpStatus::optimal);
    EXPECT_NEAR(r.x[0], 1, 1e-12);
    EXPECT_NEAR(r.x[1], 1, 1e-12);
}

// min ½|x|² s.t. c1: x1 + x2 ≥ 10, c2: x1 ≥ 7, c3: x2 ≥ 7. At 0, c1 is the
// most violated (10/√2 > 7) and goes in first: (5, 5); then c2: (7, 3); c3
// is then dependent on the two active rows, and the dual step drops c1,
// whose multiplier reaches 0. Optimum (7, 7) with c1 slack.
TEST(ActiveSetQp, DropsTheConstraintAddedFirst) {
    QuadraticProgram qp = problem(MatrixXd::Identity(2, 2), vec({0, 0}));
    qp.inequalities = rows(2, {{1, 1}, {1, 0}, {0, 1}});
    qp.inequality_rhs = vec({10, 7, 7});
    QpResult r = solve_qp(qp);
    ASSERT_EQ(r.status, QpStatus::optimal);
    EXPECT_NEAR(r.x[0], 7, 1e-12);
    EXPECT_NEAR(r.x[1], 7, 1e-12);
    EXPECT_EQ(r.inequality_multipliers[0], 0);
    EXPECT_NEAR(r.inequality_multipliers[1], 7, 1e-12);
    EXPECT_NEAR(r.inequality_multipliers[2], 7, 1e-12);
}

TEST(ActiveSetQp, RedundantEqualitiesAreAccepted) {
    QuadraticProgram qp = problem(MatrixXd::Identity(2, 2), vec({0, 0}));
    qp.equalities = rows(2, {{1, 1}, {2, 2}});
    qp.equality_rhs = vec({1, 2});
    QpResult r = solve_qp(qp);
    ASSERT_EQ(r.status, QpStatus::optimal);
    EXPECT_NEAR(r.x[0], 0.5, 1e-14);
    EXPECT_NEAR(r.x[1], 0.5, 1e-14);
}

TEST(ActiveSetQp, ReportsInfeasibility) {
    QuadraticProgram bounds = problem(MatrixXd::Identity(1, 1), vec({0}));
    bounds.inequalities = rows(1, {{1}, {-1}});
    bounds.inequality_rhs = vec({1, 0});  // x ≥ 1 and x ≤ 0
    EXPECT_EQ(solve_qp(bounds).status, QpStatus::infeasible);

    QuadraticProgram equalities = problem(MatrixXd::Identity(2, 2), vec({0, 0}));
    equalities.equalities = rows(2, {{1, 1}, {1, 1}});
    equalities.equality_rhs = vec({1, 2});
    EXPECT_EQ(solve_qp(equalities).status, QpStatus::infeasible);

    QuadraticProgram mixed = problem(MatrixXd::Identity(2, 2), vec({0, 0}));
    mixed.equalities = rows(2, {{1, -1}});
    mixed.equality_rhs = vec({0});  // x1 = x2
    mixed.inequalities = rows(2, {{1, 0}, {0, -1}});
    mixed.inequality_rhs = vec({1, 0});  // x1 ≥ 1, x2 ≤ 0
    EXPECT_EQ(solve_qp(mixed).status, QpStatus::infeasible);

    QuadraticProgram zero_row = problem(MatrixXd::Identity(1, 1), vec({0}));
    zero_row.inequalities = rows(1, {{0}});
    zero_row.inequality_rhs = vec({1});  // 0 ≥ 1
    EXPECT_EQ(solve_qp(zero_row).status, QpStatus::infeasible);
}

TEST(ActiveSetQp, RejectsBadInput) {
    QuadraticProgram indefinite = problem(vec({1, -1}).asDiagonal(), vec({0, 0}));
    EXPECT_THROW(solve_qp(indefinite), std::invalid_argument);
    QuadraticProgram mismatch = problem(MatrixXd::Identity(2, 2), vec({0}));
    EXPECT_THROW(solve_qp(mismatch), std::invalid_argument);
    QuadraticProgram nan = problem(MatrixXd::Identity(1, 1), vec({std::nan("")}));
    EXPECT_THROW(solve_qp(nan), std::invalid_argument);
}

// Random strictly convex problems with a known feasible point: the answer
// meets the KKT conditions (which, the problem being convex, prove it optimal).
TEST(ActiveSetQp, RandomProblemsMeetTheKktConditions) {
    std::mt19937 rng(7);
    std::normal_distribution<double> normal;
    std::uniform_int_distribution<int> size(1, 12);
    for (int trial = 0; trial < 500; ++trial) {
        int n = size(rng), p = std::uniform_int_distribution<int>(0, n - 1)(rng), m = size(rng) * 3;
        MatrixXd a = MatrixXd::NullaryExpr(n, n, [&] { return normal(rng); });
        MatrixXd h = a * a.transpose() + 0.1 * MatrixXd::Identity(n, n);
        if (trial % 2 == 1) {  // block diagonal (factorized block by block), blocks of 1 to 3
            MatrixXd blocks = MatrixXd::Zero(n, n);
            for (int start = 0, size; start < n; start += size) {
                size = std::min(n - start, std::uniform_int_distribution<int>(1, 3)(rng));
                blocks.block(start, start, size, size) = h.block(start, start, size, size);
            }
            h = blocks;
        }
        QuadraticProgram qp = problem(h, VectorXd::NullaryExpr(n, [&] { return 10 * normal(rng); }));
        VectorXd feasible = VectorXd::NullaryExpr(n, [&] { return normal(rng); });
        MatrixXd e = MatrixXd::NullaryExpr(p, n, [&] { return normal(rng); });
        MatrixXd c = MatrixXd::NullaryExpr(m, n, [&] { return normal(rng); });
        for (int j = 0; j < m; ++j)
            if (j % 4 == 0) c.row(j).setZero(), c(j, j % n) = 1;  // some bounds, sparse rows
        qp.equalities = e.sparseView();
        qp.equality_rhs = e * feasible;
        qp.inequalities = c.sparseView();
        qp.inequality_rhs = c * feasible - VectorXd::NullaryExpr(m, [&] { return std::abs(normal(rng)); });
        QpResult r = solve_qp(qp);
        ASSERT_EQ(r.status, QpStatus::optimal) << "trial " << trial;
        double scale = 1 + r.x.lpNorm<Eigen::Infinity>() + qp.gradient.lpNorm<Eigen::Infinity>();
        VectorXd residual = qp.hessian * r.x + qp.gradient - e.transpose() * r.equality_multipliers -
                            c.transpose() * r.inequality_multipliers;
        EXPECT_LT(residual.lpNorm<Eigen::Infinity>(), 1e-9 * scale) << "trial " << trial;
        EXPECT_LT((e * r.x - qp.equality_rhs).lpNorm<Eigen::Infinity>(), 1e-9 * scale) << "trial " << trial;
        VectorXd slack = c * r.x - qp.inequality_rhs;
        for (int j = 0; j < m; ++j) {
            EXPECT_GT(slack[j], -1e-9 * scale) << "trial " << trial << " row " << j;
            EXPECT_GE(r.inequality_multipliers[j], 0) << "trial " << trial << " row " << j;
            EXPECT_LT(std::abs(slack[j] * r.inequality_multipliers[j]), 1e-8 * scale * scale)
                << "trial " << trial << " row " << j;
        }
    }
}

}  // namespace
}  // namespace hal::compiler
