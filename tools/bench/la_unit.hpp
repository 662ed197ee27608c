#pragma once
/// @file
/// The linear-algebra floor a point is measured against. One LA unit is one numerical
/// factorization and one solve of the scene's own z-stiffness matrix, assembled at zero in-plane
/// state, by Eigen's SimplicialLDLT with the pattern analysed beforehand. A point that is linear
/// out of the plane (a normal load) cannot cost less than one unit.

#include "engine/model/stiffness.hpp"
#include "engine/scene.hpp"

#include <Eigen/SparseCholesky>

#include <memory>

namespace stringbed::bench {

/// A scene's z system as the unit factorizes it: K_z at zero in-plane state and F_z.
struct UnitSystem {
    std::unique_ptr<StiffnessPattern> pattern;  // the bed's topology and pattern
    SparseMatrix kz;
    Vector rhs;
    int load_node = -1;
};

/// Builds the scene's bed and its z system. Throws std::invalid_argument when the scene is invalid.
UnitSystem unit_system(const Scene& scene);

class LaUnit {
public:
    /// Builds the scene's bed, assembles K_z at zero in-plane state, the load's F_z as the right-
    /// hand side, and analyses the pattern. Throws std::invalid_argument when the scene is invalid.
    explicit LaUnit(const Scene& scene);

    /// One unit: factorize K_z and solve for the deflection. Throws std::runtime_error when the
    /// factorization fails.
    void run();

    /// Out-of-plane displacement of the loaded crossing after the last run, mm.
    [[nodiscard]] double deflection_mm() const;
    [[nodiscard]] int crossings() const { return static_cast<int>(m_system.rhs.size()); }

private:
    UnitSystem m_system;
    Vector m_uz;
    Eigen::SimplicialLDLT<SparseMatrix> m_ldlt;
};

}  // namespace stringbed::bench
