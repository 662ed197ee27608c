// The engine's two factorizations on assembled systems: the in-plane LU against a dense solve,
// with mixed friction states, and the z system's LDLT with its ordering applied once per pattern
// against Eigen's SimplicialLDLT that orders on every factorization (the same arithmetic on the
// same matrix, so the same bits).
#include "engine/model/stiffness.hpp"
#include "engine/solver/mmatrix_lu.hpp"
#include "engine/solver/ordered_ldlt.hpp"

#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>

#include <functional>
#include <random>

using namespace stringbed;

namespace {

/// Calls `check` with the assembler of rectangle beds of several sizes, up to a 16x19 pattern.
void for_each_bed(const std::function<void(const Assembler&, int)>& check) {
    const int sizes[][2] = {{1, 1}, {2, 3}, {7, 5}, {16, 19}};
    for (const auto& size : sizes) {
        Scene s;
        s.bed = rectangle_bed(size[0], size[1], 11.0, 13.0, 7.0, 9.0);
        s.mains.tension_N = 230.0;
        s.crosses.tension_N = 170.0;
        const Topology t = build_topology(s.bed);
        const StiffnessPattern shape(t);
        const Assembler a(shape, s);
        CAPTURE(t.node_count());
        check(a, t.node_count());
    }
}

/// The 2x2 symmetric matrix [[1, 2], [2, 1]]: D = (1, -3), neither an M-matrix nor definite.
SparseMatrix indefinite_2x2() {
    SparseMatrix m(2, 2);
    m.insert(0, 0) = 1.0;
    m.insert(0, 1) = 2.0;
    m.insert(1, 0) = 2.0;
    m.insert(1, 1) = 1.0;
    m.makeCompressed();
    return m;
}

}  // namespace

TEST_CASE("LU without pivoting solves the x system and its transpose like a dense LU") {
    std::mt19937 rng(12345);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for_each_bed([&](const Assembler& a, int n) {
        InPlaneState st{Vector::Zero(n), Vector::Zero(n)};
        for (int v = 0; v < n; ++v) st.uy[v] = 0.5 * (unit(rng) - 0.5);
        std::vector<char> slipped(static_cast<size_t>(n));
        for (auto& f : slipped) f = unit(rng) < 0.4;
        SparseMatrix k;
        a.assemble_x(st, k, &slipped);
        MMatrixLu lu;
        lu.analyze(a.pattern());
        REQUIRE(lu.factorize(k));
        const Eigen::MatrixXd dense(k);
        Vector b(n);
        for (int v = 0; v < n; ++v) b[v] = unit(rng) - 0.3;
        const Vector x = lu.solve(b), xt = lu.solve_transpose(b);
        const Vector x_dense = dense.partialPivLu().solve(b);
        const Vector xt_dense = dense.transpose().partialPivLu().solve(b);
        CHECK((x - x_dense).norm() <= 1e-12 * x_dense.norm());
        CHECK((xt - xt_dense).norm() <= 1e-12 * xt_dense.norm());
        CHECK((k * x - b).norm() <= 1e-13 * b.norm());
    });
}

TEST_CASE("a matrix that is not a non-singular M-matrix is refused, not factorized wrongly") {
    const SparseMatrix m = indefinite_2x2();
    MMatrixLu lu;
    lu.analyze(m);
    CHECK_FALSE(lu.factorize(m));
}

TEST_CASE("the ordered LDLT solves the z system to the bit as SimplicialLDLT with AMD does") {
    std::mt19937 rng(2468);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for_each_bed([&](const Assembler& a, int n) {
        OrderedLdlt ordered;
        ordered.analyze(a.pattern());
        Eigen::SimplicialLDLT<SparseMatrix> eigen;
        eigen.analyzePattern(a.pattern());
        // Two factorizations after one analysis, at different in-plane states (lengths).
        for (int round = 0; round < 2; ++round) {
            InPlaneState st{Vector::Zero(n), Vector::Zero(n)};
            for (int v = 0; v < n; ++v) {
                st.ux[v] = 0.5 * (unit(rng) - 0.5);
                st.uy[v] = 0.5 * (unit(rng) - 0.5);
            }
            SparseMatrix k;
            a.assemble_z(st, k);
            ordered.factorize(k);
            eigen.factorize(k);
            REQUIRE(eigen.info() == Eigen::Success);
            CHECK(ordered.succeeded());
            CHECK(ordered.positive_definite());
            Vector b(n);
            for (int v = 0; v < n; ++v) b[v] = unit(rng) - 0.3;
            const Vector x = ordered.solve(b);
            CHECK(x == eigen.solve(b));
            CHECK((k * x - b).norm() <= 1e-13 * b.norm());
            // A point load: zeros in b (and in its forward solve) that both skip.
            const Vector e = Vector::Unit(n, n / 2);
            CHECK(ordered.solve(e) == eigen.solve(e));
        }
    });
}

TEST_CASE("an indefinite or singular z system is reported, not taken as positive definite") {
    SparseMatrix m = indefinite_2x2();
    OrderedLdlt ldlt;
    ldlt.analyze(m);
    ldlt.factorize(m);
    CHECK(ldlt.succeeded());
    CHECK_FALSE(ldlt.positive_definite());
    m.coeffRef(1, 1) = 4.0;  // D = (1, 0): a zero pivot
    ldlt.factorize(m);
    CHECK_FALSE(ldlt.positive_definite());
}
