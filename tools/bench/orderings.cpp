#include "orderings.hpp"

#include "engine/solver/ordered_ldlt.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stringbed::bench {

namespace {

/// Appends `nodes` to `order` in nested-dissection order (see orderings.hpp).
void dissect(const Topology& topology, std::vector<int> nodes, std::vector<int>& order) {
    if (nodes.size() <= 1) {
        order.insert(order.end(), nodes.begin(), nodes.end());
        return;
    }
    int main_lo = topology.mains, main_hi = 0, cross_lo = topology.crosses, cross_hi = 0;
    for (const int v : nodes) {
        const Crossing& c = topology.nodes[static_cast<size_t>(v)];
        main_lo = std::min(main_lo, c.main), main_hi = std::max(main_hi, c.main);
        cross_lo = std::min(cross_lo, c.cross), cross_hi = std::max(cross_hi, c.cross);
    }
    const bool by_main = main_hi - main_lo >= cross_hi - cross_lo;
    const int middle = by_main ? (main_lo + main_hi) / 2 : (cross_lo + cross_hi) / 2;
    std::vector<int> below, separator, above;
    for (const int v : nodes) {
        const Crossing& c = topology.nodes[static_cast<size_t>(v)];
        const int key = by_main ? c.main : c.cross;
        (key < middle ? below : key == middle ? separator : above).push_back(v);
    }
    dissect(topology, std::move(below), order);
    dissect(topology, std::move(above), order);
    order.insert(order.end(), separator.begin(), separator.end());
}

}  // namespace

std::vector<int> fill_order(const Topology& topology, const SparseMatrix& kz, FillOrder order) {
    std::vector<int> eliminated;
    if (order == FillOrder::nested_dissection) {
        std::vector<int> all(static_cast<size_t>(topology.node_count()));
        for (size_t v = 0; v < all.size(); ++v) all[v] = static_cast<int>(v);
        dissect(topology, std::move(all), eliminated);
        return eliminated;
    }
    const OrderedLdlt::Permutation amd = OrderedLdlt::elimination_order(kz);
    eliminated.assign(amd.indices().data(), amd.indices().data() + amd.size());
    return eliminated;
}

PreorderedUnit::PreorderedUnit(const Scene& scene, FillOrder order) {
    const UnitSystem system = unit_system(scene);
    const auto n = system.kz.rows();
    const std::vector<int> eliminated = fill_order(system.pattern->topology(), system.kz, order);
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> p(n);  // node -> position
    for (Eigen::Index k = 0; k < n; ++k) p.indices()[eliminated[static_cast<size_t>(k)]] = static_cast<int>(k);
    m_permuted.resize(n, n);
    m_permuted.selfadjointView<Eigen::Upper>() = system.kz.selfadjointView<Eigen::Lower>().twistedBy(p);
    m_load_position = p.indices()[system.load_node];
    m_rhs = p * system.rhs;
    m_ldlt.analyzePattern(m_permuted);
}

void PreorderedUnit::run() {
    m_ldlt.factorize(m_permuted);
    if (m_ldlt.info() != Eigen::Success) throw std::runtime_error("K_z did not factorize");
    m_uz = m_ldlt.solve(m_rhs);
}

double PreorderedUnit::deflection_mm() const {
    return m_uz.size() == 0 ? std::nan("") : m_uz[m_load_position];
}

long PreorderedUnit::factor_entries() const { return static_cast<long>(m_ldlt.matrixL().nestedExpression().nonZeros()); }

}  // namespace stringbed::bench
