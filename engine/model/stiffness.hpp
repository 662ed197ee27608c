#pragma once
/// @file
/// Tangent stiffness matrices of the three decoupled systems (x, y, z), assembled into one fixed
/// sparsity pattern so that a solver can analyse the pattern once per bed.

#include "../geometry/bed.hpp"
#include "../scene.hpp"

#include <Eigen/Sparse>

#include <vector>

namespace stringbed {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using Vector = Eigen::VectorXd;

/// In-plane displacement state of the nodes; grommets are fixed at zero.
struct InPlaneState {
    Vector ux;  ///< slide along the crosses, mm
    Vector uy;  ///< slide along the mains, mm
};

/// What depends on the bed's geometry alone: its topology, the pattern shared by the x, y and z
/// systems (a node's diagonal and one entry each way for a segment between nodes), and where each
/// segment's terms go in it. Built once per geometry and reused by every scene on that bed.
class StiffnessPattern {
public:
    explicit StiffnessPattern(Topology topology);

    struct Slots {
        int ii = -1, jj = -1, ij = -1, ji = -1;  ///< positions in the value array, -1 if absent
    };
    [[nodiscard]] const Topology& topology() const { return m_topology; }
    [[nodiscard]] const SparseMatrix& matrix() const { return m_matrix; }
    [[nodiscard]] const std::vector<Slots>& slots() const { return m_slots; }

private:
    Topology m_topology;
    SparseMatrix m_matrix;
    std::vector<Slots> m_slots;  ///< one per segment
};

class Assembler {
public:
    /// @param pattern  the bed's pattern (kept by reference: must outlive this)
    Assembler(const StiffnessPattern& pattern, const Scene& scene);

    [[nodiscard]] const SparseMatrix& pattern() const { return m_shape.matrix(); }

    /// Current length of a segment, Lbar = L - u(i) + u(j) along its string (Eq. (1) text).
    [[nodiscard]] double current_length_mm(int segment, const InPlaneState& state) const;

    /// Smallest current length over all segments; a bed with a value <= 0 has collapsed.
    /// Without `mains`, over the crosses' segments only: with u_y zero the mains keep their
    /// initial lengths.
    [[nodiscard]] double shortest_length_mm(const InPlaneState& state, bool mains = true) const;

    /// Eq. (1)/(6): out-of-plane springs alpha*T/Lbar on every segment.
    void assemble_z(const InPlaneState& state, SparseMatrix& k) const;

    /// The derivative of K_z along a straight in-plane path u(lambda) = state + lambda * rate:
    /// each spring alpha*T/Lbar changes at alpha*T*(rate(i) - rate(j))/Lbar^2.
    void assemble_z_rate(const InPlaneState& state, const InPlaneState& rate, SparseMatrix& k) const;

    /// w^T K_z'(rate) g is linear in the in-plane rate; returns its gradient p at `state`, so that
    /// w^T K_z'(rate) g = p.ux . rate.ux + p.uy . rate.uy for any rate, in O(segments).
    [[nodiscard]] InPlaneState z_rate_gradient(const InPlaneState& state, const Vector& w, const Vector& g) const;

    /// Eq. (3)/(7) and (2)/(8)/(9) for x: the mains' lateral springs T_y/Lbar plus the friction
    /// of the crosses; for a cross segment (i, j) row i gets K_i du_i - K_j du_j and row j gets
    /// K_j du_j - K_i du_i, K from Eq. (9) at the slide ux of each node. Not symmetric.
    /// @param slipped  when given, which nodes take the post-slip tangent, overriding |ux| > slip_mm
    ///                 (a node exactly at slip_mm that is sliding on is slipped; see docs/model.md)
    void assemble_x(const InPlaneState& state, SparseMatrix& k,
                    const std::vector<char>* slipped = nullptr) const;

    /// The same for y with the roles of mains and crosses exchanged.
    void assemble_y(const InPlaneState& state, SparseMatrix& k,
                    const std::vector<char>* slipped = nullptr) const;

    /// Eq. (4)/(5): maximum friction force of each node, N. Computed on first use: a point that
    /// never leaves the z system does not need it. An Assembler serves one simulation (one
    /// thread): this and the assembly methods share scratch state.
    [[nodiscard]] const Vector& max_friction() const;

    [[nodiscard]] const Topology& topology() const { return m_topology; }

private:
    using Slots = StiffnessPattern::Slots;
    /// k with the bed's pattern and every value zero; returns its value array.
    double* cleared(SparseMatrix& k) const;
    double tension_N(const Segment& segment) const;
    void add_spring(const Slots& s, double k, double* values) const;
    void add_friction(const Segment& seg, const Slots& s, const Vector& tangent,
                      double* values) const;
    void assemble_in_plane(const InPlaneState& state, StringKind lateral, SparseMatrix& k,
                           const std::vector<char>* slipped) const;

    const StiffnessPattern& m_shape;
    const Topology& m_topology;
    const std::vector<Slots>& m_slots;
    double m_alpha;
    double m_main_tension_N;
    double m_cross_tension_N;
    FrictionLaw m_law;
    double m_diameter_mm;               ///< Eq. (5): the mean of the two strings' diameters
    mutable Vector m_max_friction;      ///< empty until max_friction() is first called
    mutable Vector m_tangent;  ///< scratch for Eq. (9) tangents
};

}  // namespace stringbed
