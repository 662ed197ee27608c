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
    // As SimplicialLDLT<A, Lower, AMDOrdering> solves (permute, solve P A P^T = L D L^T, permute
    // back), in the same order of operations, so the same numbers to the bit; but into one
    // scratch vector, with the permutations fused into the first and last passes.
    const Matrix& l = m_ldlt.matrixL().nestedExpression();  // L below its unit diagonal, rows ascending
    const int* outer = l.outerIndexPtr();
    const int* inner = l.innerIndexPtr();
    const double* value = l.valuePtr();
    const Eigen::VectorXd& d = m_ldlt.vectorD();
    const int* p = m_p.indices().data();
    const auto n = static_cast<int>(b.size());
    m_y.resize(n);
    double* y = m_y.data();
    for (int o = 0; o < n; ++o) y[p[o]] = b[o];
    for (int j = 0; j < n; ++j) {  // L y = P b, by columns; a zero entry changes nothing
        const double yj = y[j];
        if (yj == 0.0) continue;
        for (int q = outer[j]; q < outer[j + 1]; ++q) y[inner[q]] -= value[q] * yj;
    }
    for (int j = 0; j < n; ++j) y[j] = (1.0 / d[j]) * y[j];  // as D^-1 y
    for (int j = n; j-- > 0;) {  // L^T x = y, by rows of L^T
        double s = y[j];
        for (int q = outer[j]; q < outer[j + 1]; ++q) s -= value[q] * y[inner[q]];
        y[j] = s;
    }
    Eigen::VectorXd x(n);
    for (int o = 0; o < n; ++o) x[o] = y[p[o]];
    return x;
}

}  // namespace stringbed
