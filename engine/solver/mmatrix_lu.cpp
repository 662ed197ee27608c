#include "mmatrix_lu.hpp"

#include <Eigen/OrderingMethods>

#include <algorithm>

namespace stringbed {

namespace {
int position(const std::vector<int>& outer, const std::vector<int>& inner, int row, int col) {
    const auto begin = inner.begin() + outer[static_cast<size_t>(col)];
    const auto end = inner.begin() + outer[static_cast<size_t>(col) + 1];
    return static_cast<int>(std::lower_bound(begin, end, row) - inner.begin());
}
}  // namespace

void MMatrixLu::analyze(const Matrix& pattern) {
    m_n = static_cast<int>(pattern.rows());
    m_analyzed = true;
    const auto n = static_cast<size_t>(m_n);

    // Fill-reducing ordering of A + A^T.
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse;
    Eigen::AMDOrdering<int> amd;
    amd(pattern, inverse);
    const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> p = inverse.inverse();
    m_new_of_old.assign(p.indices().data(), p.indices().data() + n);

    // The permuted pattern B = P A P^T and where each of A's values goes in it.
    std::vector<Eigen::Triplet<double, int>> entries;
    entries.reserve(static_cast<size_t>(pattern.nonZeros()));
    for (int c = 0; c < pattern.outerSize(); ++c)
        for (Matrix::InnerIterator it(pattern, c); it; ++it)
            entries.emplace_back(m_new_of_old[static_cast<size_t>(it.row())], m_new_of_old[static_cast<size_t>(c)], 1.0);
    Matrix b(m_n, m_n);
    b.setFromTriplets(entries.begin(), entries.end());
    b.makeCompressed();
    m_b_outer.assign(b.outerIndexPtr(), b.outerIndexPtr() + n + 1);
    m_b_inner.assign(b.innerIndexPtr(), b.innerIndexPtr() + b.nonZeros());
    m_value_to_b.clear();
    for (int c = 0; c < pattern.outerSize(); ++c)
        for (Matrix::InnerIterator it(pattern, c); it; ++it)
            m_value_to_b.push_back(position(m_b_outer, m_b_inner, m_new_of_old[static_cast<size_t>(it.row())],
                                            m_new_of_old[static_cast<size_t>(c)]));

    // Per column k: B(i,k), i < k, come first, then B(k,k); B(k,i) sits in column i.
    m_diag.resize(n);
    m_row_lower.clear();
    m_row_lower_col.clear();
    m_row_lower_outer.assign(n + 1, 0);
    for (int k = 0; k < m_n; ++k) {
        const int d = position(m_b_outer, m_b_inner, k, k);
        m_diag[static_cast<size_t>(k)] = d;
        for (int q = m_b_outer[static_cast<size_t>(k)]; q < d; ++q) {
            const int i = m_b_inner[static_cast<size_t>(q)];
            m_row_lower.push_back(position(m_b_outer, m_b_inner, k, i));
            m_row_lower_col.push_back(i);
        }
        m_row_lower_outer[static_cast<size_t>(k) + 1] = static_cast<int>(m_row_lower.size());
    }

    // Elimination tree and the row patterns of L (the reach of each column's upper part).
    std::vector<int> parent(n, -1), mark(n, -1), count(n, 0);
    m_pattern_outer.assign(n + 1, 0);
    m_pattern.clear();
    for (int k = 0; k < m_n; ++k) {
        mark[static_cast<size_t>(k)] = k;
        const auto first = m_pattern.size();
        for (int q = m_b_outer[static_cast<size_t>(k)]; q < m_diag[static_cast<size_t>(k)]; ++q) {
            for (int j = m_b_inner[static_cast<size_t>(q)]; mark[static_cast<size_t>(j)] != k;
                 j = parent[static_cast<size_t>(j)]) {
                if (parent[static_cast<size_t>(j)] == -1) parent[static_cast<size_t>(j)] = k;
                m_pattern.push_back(j);
                ++count[static_cast<size_t>(j)];
                mark[static_cast<size_t>(j)] = k;
            }
        }
        std::sort(m_pattern.begin() + static_cast<long>(first), m_pattern.end());
        m_pattern_outer[static_cast<size_t>(k) + 1] = static_cast<int>(m_pattern.size());
    }
    m_col_outer.assign(n + 1, 0);
    for (size_t i = 0; i < n; ++i) m_col_outer[i + 1] = m_col_outer[i] + count[i];
    m_col_rows.resize(static_cast<size_t>(m_col_outer[n]));
    std::vector<int> fill(m_col_outer.begin(), m_col_outer.end() - 1);
    for (int k = 0; k < m_n; ++k)
        for (int q = m_pattern_outer[static_cast<size_t>(k)]; q < m_pattern_outer[static_cast<size_t>(k) + 1]; ++q)
            m_col_rows[static_cast<size_t>(fill[static_cast<size_t>(m_pattern[static_cast<size_t>(q)])]++)] = k;

    m_b.assign(m_b_inner.size(), 0.0);
    m_l.assign(m_col_rows.size(), 0.0);
    m_r.assign(m_col_rows.size(), 0.0);
    m_d.assign(n, 0.0);
    m_w.assign(n, 0.0);
    m_z.assign(n, 0.0);
    m_y.assign(n, 0.0);
}

bool MMatrixLu::factorize(const Matrix& a) {
    const double* values = a.valuePtr();
    for (size_t q = 0; q < m_value_to_b.size(); ++q) m_b[static_cast<size_t>(m_value_to_b[q])] = values[q];
    std::vector<double>& w = m_w;  // column k of D R, being solved for
    std::vector<double>& z = m_z;  // row k of L D, being solved for
    for (int k = 0; k < m_n; ++k) {
        const auto kk = static_cast<size_t>(k);
        for (int q = m_b_outer[kk]; q < m_diag[kk]; ++q)
            w[static_cast<size_t>(m_b_inner[static_cast<size_t>(q)])] = m_b[static_cast<size_t>(q)];
        for (int q = m_row_lower_outer[kk]; q < m_row_lower_outer[kk + 1]; ++q)
            z[static_cast<size_t>(m_row_lower_col[static_cast<size_t>(q)])] = m_b[static_cast<size_t>(m_row_lower[static_cast<size_t>(q)])];
        double d = m_b[static_cast<size_t>(m_diag[kk])];
        for (int q = m_pattern_outer[kk]; q < m_pattern_outer[kk + 1]; ++q) {
            const auto i = static_cast<size_t>(m_pattern[static_cast<size_t>(q)]);
            const double wi = w[i], zi = z[i];
            w[i] = 0.0;
            z[i] = 0.0;
            // Entries of column i of L (row i of R) computed so far have rows below k.
            int p = m_col_outer[i];
            for (; m_col_rows[static_cast<size_t>(p)] < k; ++p) {
                const auto j = static_cast<size_t>(m_col_rows[static_cast<size_t>(p)]);
                w[j] -= m_l[static_cast<size_t>(p)] * wi;
                z[j] -= m_r[static_cast<size_t>(p)] * zi;
            }
            // p is now the slot of L(k, i) and R(i, k).
            const double l_ki = zi / m_d[i];
            m_l[static_cast<size_t>(p)] = l_ki;
            m_r[static_cast<size_t>(p)] = wi / m_d[i];
            d -= l_ki * wi;
        }
        if (!(d > 0.0)) return false;
        m_d[kk] = d;
    }
    return true;
}

Eigen::VectorXd MMatrixLu::solve(const Eigen::VectorXd& b) const {
    const auto n = static_cast<size_t>(m_n);
    std::vector<double>& y = m_y;  // scratch, every entry written before it is read
    for (size_t o = 0; o < n; ++o) y[static_cast<size_t>(m_new_of_old[o])] = b[static_cast<Eigen::Index>(o)];
    // L y = P b, L unit lower by columns. A column whose y is still zero changes nothing, so a
    // sparse b (a slip update's column, a point load) touches only what depends on it.
    for (size_t i = 0; i < n; ++i) {
        if (y[i] == 0.0) continue;
        for (int p = m_col_outer[i]; p < m_col_outer[i + 1]; ++p)
            y[static_cast<size_t>(m_col_rows[static_cast<size_t>(p)])] -= m_l[static_cast<size_t>(p)] * y[i];
    }
    for (size_t i = 0; i < n; ++i) y[i] /= m_d[i];
    for (size_t i = n; i-- > 0;) {  // R x = y, R unit upper by rows
        double s = y[i];
        for (int p = m_col_outer[i]; p < m_col_outer[i + 1]; ++p)
            s -= m_r[static_cast<size_t>(p)] * y[static_cast<size_t>(m_col_rows[static_cast<size_t>(p)])];
        y[i] = s;
    }
    Eigen::VectorXd x(m_n);
    for (size_t o = 0; o < n; ++o) x[static_cast<Eigen::Index>(o)] = y[static_cast<size_t>(m_new_of_old[o])];
    return x;
}

Eigen::VectorXd MMatrixLu::solve_transpose(const Eigen::VectorXd& b) const {
    const auto n = static_cast<size_t>(m_n);
    std::vector<double>& y = m_y;  // scratch, every entry written before it is read
    for (size_t o = 0; o < n; ++o) y[static_cast<size_t>(m_new_of_old[o])] = b[static_cast<Eigen::Index>(o)];
    for (size_t i = 0; i < n; ++i)  // R^T y = P b
        for (int p = m_col_outer[i]; p < m_col_outer[i + 1]; ++p)
            y[static_cast<size_t>(m_col_rows[static_cast<size_t>(p)])] -= m_r[static_cast<size_t>(p)] * y[i];
    for (size_t i = 0; i < n; ++i) y[i] /= m_d[i];
    for (size_t i = n; i-- > 0;) {  // L^T x = y
        double s = y[i];
        for (int p = m_col_outer[i]; p < m_col_outer[i + 1]; ++p)
            s -= m_l[static_cast<size_t>(p)] * y[static_cast<size_t>(m_col_rows[static_cast<size_t>(p)])];
        y[i] = s;
    }
    Eigen::VectorXd x(m_n);
    for (size_t o = 0; o < n; ++o) x[static_cast<Eigen::Index>(o)] = y[static_cast<size_t>(m_new_of_old[o])];
    return x;
}

}  // namespace stringbed
