#pragma once
/// @file
/// Eigen's SimplicialLDLT with its fill-reducing ordering applied once per pattern.
///
/// `Eigen::SimplicialLDLT<A, Lower, AMDOrdering>` permutes the matrix into the AMD order (a full
/// pass that builds P A P^T's upper triangle) on every factorization. The z system's pattern is
/// fixed per bed, so here the ordering and the place of every entry in P A P^T are computed when
/// the pattern is analysed, and a factorization copies the values into those places and
/// factorizes P A P^T with the natural ordering. The arithmetic is Eigen's own on the same
/// matrix in the same layout: factors and solutions are the same numbers, to the bit.

#include <Eigen/SparseCholesky>

#include <vector>

namespace stringbed {

/// One object serves one thread: solve() is const but writes the object's scratch vector.
class OrderedLdlt {
public:
    using Matrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

    using Permutation = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;

    /// The AMD order `analyze` uses for a symmetric pattern (lower triangle read): entry k of its
    /// indices() is the node eliminated k-th (Eigen's inverse permutation P^-1).
    [[nodiscard]] static Permutation elimination_order(const Matrix& pattern);

    /// Orders a symmetric pattern (both triangles stored; the lower one is read) by AMD and
    /// analyses P A P^T.
    void analyze(const Matrix& pattern);

    /// Factorizes a matrix with exactly the analysed pattern (same compressed layout), reading its
    /// lower triangle.
    void factorize(const Matrix& a);

    /// Whether the last factorization ran to the end (no zero pivot), so that solve can be used.
    [[nodiscard]] bool succeeded() const { return m_ldlt.info() == Eigen::Success; }
    /// Whether it also found every pivot of P A P^T = L D L^T positive: A positive definite.
    [[nodiscard]] bool positive_definite() const;

    /// x = A^-1 b with the last factorization.
    [[nodiscard]] Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

    [[nodiscard]] bool analyzed() const { return m_analyzed; }

private:
    bool m_analyzed = false;
    Permutation m_p, m_pinv;
    Matrix m_permuted;            ///< upper triangle of P A P^T
    std::vector<int> m_from;      ///< m_permuted's value k is a's value m_from[k]
    Eigen::SimplicialLDLT<Matrix, Eigen::Upper, Eigen::NaturalOrdering<int>> m_ldlt;
    mutable Eigen::VectorXd m_y;  ///< solve's scratch: P b, then the solution in the AMD order
};

}  // namespace stringbed
