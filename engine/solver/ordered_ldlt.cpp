#include "ordered_ldlt.hpp"

#include <Eigen/OrderingMethods>

namespace stringbed {

OrderedLdlt::Permutation OrderedLdlt::elimination_order(const Matrix& pattern) {
    // The ordering SimplicialLDLT<Matrix, Lower, AMDOrdering<int>> computes: AMD on the full
    // symmetric pattern, which yields the inverse permutation.
    Matrix full;
    full = pattern.selfadjointView<Eigen::Lower>();
    Permutation inverse;
    Eigen::AMDOrdering<int> amd;
    amd(full, inverse);
    return inverse;
}

void OrderedLdlt::analyze(const Matrix& pattern) {
    m_pinv = elimination_order(pattern);
    m_p = m_pinv.inverse();
    // P A P^T with every value replaced by its position in `pattern`, so that each entry of the
    // permuted upper triangle says where it comes from.
    Matrix positions = pattern;
    for (int k = 0; k < positions.nonZeros(); ++k) positions.valuePtr()[k] = k;
    m_permuted.resize(pattern.rows(), pattern.cols());
    m_permuted.selfadjointView<Eigen::Upper>() = positions.selfadjointView<Eigen::Lower>().twistedBy(m_p);
    m_from.resize(static_cast<size_t>(m_permuted.nonZeros()));
    for (size_t k = 0; k < m_from.size(); ++k) m_from[k] = static_cast<int>(m_permuted.valuePtr()[k]);
    m_ldlt.analyzePattern(m_permuted);
    m_analyzed = true;
}

void OrderedLdlt::factorize(const Matrix& a) {
    const double* from = a.valuePtr();
    double* to = m_permuted.valuePtr();
    for (size_t k = 0; k < m_from.size(); ++k) to[k] = from[m_from[k]];
    m_ldlt.factorize(m_permuted);
}

bool OrderedLdlt::positive_definite() const {
    return succeeded() && (m_ldlt.vectorD().array() > 0.0).all();
}

Eigen::VectorXd OrderedLdlt::solve(const Eigen::VectorXd& b) const {
    // As SimplicialLDLT solves with its ordering: permute, solve P A P^T, permute back.
    const Eigen::VectorXd x = m_ldlt.solve(m_p * b);
    return m_pinv * x;
}

}  // namespace stringbed
