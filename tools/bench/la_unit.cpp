#include "la_unit.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace stringbed::bench {

UnitSystem unit_system(const Scene& scene) {
    if (std::string e = check_scene(scene); !e.empty()) throw std::invalid_argument(e);
    UnitSystem system;
    system.pattern = std::make_unique<StiffnessPattern>(build_topology(scene.bed));
    const Topology& topology = system.pattern->topology();
    system.load_node = topology.node(scene.load.at);
    if (system.load_node < 0) throw std::invalid_argument("the loaded crossing is not inside the frame");

    const Assembler assembler(*system.pattern, scene);
    const auto n = static_cast<Eigen::Index>(topology.node_count());
    assembler.assemble_z({Vector::Zero(n), Vector::Zero(n)}, system.kz);
    system.rhs = Vector::Zero(n);
    system.rhs[system.load_node] = scene.load.force_N * std::cos(scene.load.angle_deg * std::numbers::pi / 180.0);
    return system;
}

LaUnit::LaUnit(const Scene& scene) : m_system(unit_system(scene)) { m_ldlt.analyzePattern(m_system.kz); }

void LaUnit::run() {
    m_ldlt.factorize(m_system.kz);
    if (m_ldlt.info() != Eigen::Success) throw std::runtime_error("K_z did not factorize");
    m_uz = m_ldlt.solve(m_system.rhs);
}

double LaUnit::deflection_mm() const { return m_uz.size() == 0 ? std::nan("") : m_uz[m_system.load_node]; }

}  // namespace stringbed::bench
