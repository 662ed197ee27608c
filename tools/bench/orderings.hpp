#pragma once
/// @file
/// The z system factorized in two fill-reducing orders, both computed before the timed loop: the
/// engine's (AMD, as `OrderedLdlt` uses it) and a nested dissection of the crossing grid. It
/// answers whether an order that is asymptotically better on a grid would make the beds the
/// benchmarks size up cheaper to factorize.
///
/// The nested dissection splits the crossings at the middle main or cross, whichever index range
/// is longer; that string's crossings are the separator, ordered after the two halves it
/// separates, each dissected the same way down to single crossings. On a rectangular bed the
/// strings are the grid's lines, so this is the textbook geometric dissection of a 5-point grid.

#include "la_unit.hpp"

#include <Eigen/SparseCholesky>

#include <vector>

namespace stringbed::bench {

enum class FillOrder { amd, nested_dissection };

/// `order`'s permutation of the bed's nodes: entry k is the node eliminated k-th.
std::vector<int> fill_order(const Topology& topology, const SparseMatrix& kz, FillOrder order);

class PreorderedUnit {
public:
    /// K_z at zero in-plane state and F_z, as for LaUnit, permuted into `order` and analysed.
    /// Throws std::invalid_argument when the scene is invalid.
    PreorderedUnit(const Scene& scene, FillOrder order);

    /// Factorizes the permuted K_z and solves for the deflection.
    void run();

    [[nodiscard]] double deflection_mm() const;
    /// Entries of L below the diagonal, the fill the order leaves.
    [[nodiscard]] long factor_entries() const;

private:
    SparseMatrix m_permuted;  ///< upper triangle of P K_z P^T
    Vector m_rhs, m_uz;       ///< in the permuted numbering
    int m_load_position = -1;
    Eigen::SimplicialLDLT<SparseMatrix, Eigen::Upper, Eigen::NaturalOrdering<int>> m_ldlt;
};

}  // namespace stringbed::bench
