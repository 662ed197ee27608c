#pragma once
/// @file
/// Sparse LU without pivoting for the in-plane systems.
///
/// The x and y systems are non-singular M-matrices (docs/model.md): LU without pivoting exists,
/// every pivot is positive, and it is stable. Their pattern is structurally symmetric and fixed per
/// bed, so the fill-reducing ordering (AMD) and the symbolic structure are computed once, and each
/// factorization is a pass over precomputed positions: an up-looking LDR factorization whose L and R
/// share one index structure (pattern(R) = pattern(L)^T).

#include <Eigen/Sparse>

#include <vector>

namespace stringbed {

/// One object serves one thread: solve() is const but writes the object's scratch vector.
class MMatrixLu {
public:
    using Matrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

    /// Computes the ordering and the symbolic factorization of a structurally symmetric pattern.
    void analyze(const Matrix& pattern);

    /// Factorizes a matrix with exactly the analysed pattern (same compressed layout).
    /// @return false when a pivot is not positive (the matrix is not a non-singular M-matrix).
    bool factorize(const Matrix& a);

    /// x = A^-1 b with the last factorization.
    [[nodiscard]] Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

    /// x = A^-T b with the last factorization.
    [[nodiscard]] Eigen::VectorXd solve_transpose(const Eigen::VectorXd& b) const;

    [[nodiscard]] bool analyzed() const { return m_analyzed; }

private:
    int m_n = 0;
    bool m_analyzed = false;
    std::vector<int> m_new_of_old;     ///< ordering: node o becomes m_new_of_old[o]
    std::vector<int> m_value_to_b;     ///< a's value position -> position in the permuted matrix
    std::vector<int> m_b_outer, m_b_inner;  ///< permuted pattern, CSC
    std::vector<int> m_upper_begin;    ///< per column k: first position of rows i < k ...
    std::vector<int> m_diag;           ///< ... position of B(k,k)
    std::vector<int> m_row_lower;      ///< positions of B(k,i), i < k, for each k (CSR-like)
    std::vector<int> m_row_lower_outer;
    std::vector<int> m_row_lower_col;  ///< the i of each entry of m_row_lower
    std::vector<int> m_pattern_outer, m_pattern;  ///< row patterns of L, ascending
    std::vector<int> m_col_outer;      ///< column starts of L (and row starts of R)
    std::vector<int> m_col_rows;       ///< row index of each L entry (column index of R's)
    std::vector<double> m_b, m_l, m_r, m_d;
    mutable std::vector<double> m_w, m_z;  ///< factorize's scratch, zero between its rows
    mutable std::vector<double> m_y;       ///< solve's scratch
};

}  // namespace stringbed
