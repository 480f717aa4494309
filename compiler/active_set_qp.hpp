// A small strictly convex quadratic program solver: Goldfarb and Idnani's dual
// active-set method ("A numerically stable dual method for solving strictly
// convex quadratic programs", Math. Programming 27, 1983), on Eigen.
//
//   minimize    ½ xᵀ H x + gᵀ x
//   subject to  E x = f        (equalities, rows of `equalities`)
//               C x ≥ d        (inequalities, rows of `inequalities`)
//
// The method starts at the unconstrained minimum -H⁻¹g (dual feasible) and
// adds violated constraints one at a time, the most violated first, dropping
// active inequalities whose multipliers would turn negative; every step keeps
// the dual feasible, so the first point that violates nothing is the optimum.
// It keeps J = L⁻ᵀQ (H = LLᵀ) and the triangular R of the active normals in
// that metric, updated by Givens rotations: no system is ever re-factorized.
// Equalities are added first, all at once (the iterate jumps to the
// equality-constrained minimum), and never dropped. A block-diagonal H is
// factorized block by block. Rows are normalized to unit length inside, so
// violations are distances and the tolerances are relative.
//
// Sized for small dense problems (tens of variables, hundreds of mostly
// inactive, sparse constraint rows): one iteration costs O(n²) plus one pass
// over the constraint rows' non-zeros.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace hal::compiler {

using SparseRows = Eigen::SparseMatrix<double, Eigen::RowMajor>;

struct QuadraticProgram {
    Eigen::MatrixXd hessian;        // n × n, symmetric positive definite (only the lower triangle is read)
    Eigen::VectorXd gradient;       // n
    SparseRows equalities;          // p × n (may be 0 × n)
    Eigen::VectorXd equality_rhs;   // p
    SparseRows inequalities;        // m × n (may be 0 × n)
    Eigen::VectorXd inequality_rhs; // m
};

enum class QpStatus {
    optimal,
    infeasible,       // no x meets the constraints (inconsistent equalities included)
    iteration_limit,  // numerical trouble: treat as "no answer"
};

struct QpResult {
    QpStatus status = QpStatus::infeasible;
    Eigen::VectorXd x;                       // the optimum when status is optimal
    // Lagrange multipliers of the original rows: H x + g = Eᵀλ + Cᵀμ, μ ≥ 0,
    // μ_j = 0 unless row j is active. Redundant equalities get λ = 0.
    Eigen::VectorXd equality_multipliers;
    Eigen::VectorXd inequality_multipliers;
    int iterations = 0;
};

// Contract: dimensions agree and every number is finite; throws
// std::invalid_argument otherwise, and when H is not positive definite.
QpResult solve_qp(const QuadraticProgram& problem);

}  // namespace hal::compiler
