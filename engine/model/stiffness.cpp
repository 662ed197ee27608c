#include "stiffness.hpp"

#include "friction.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace stringbed {

namespace {

int value_index(const SparseMatrix& m, int row, int col) {
    const int* begin = m.innerIndexPtr() + m.outerIndexPtr()[col];
    const int* end = m.innerIndexPtr() + m.outerIndexPtr()[col + 1];
    const int* it = std::lower_bound(begin, end, row);
    return static_cast<int>(it - m.innerIndexPtr());
}

double displacement(const Vector& u, int node) { return node < 0 ? 0.0 : u[node]; }

}  // namespace

StiffnessPattern::StiffnessPattern(Topology topology) : m_topology(std::move(topology)) {
    const int n = m_topology.node_count();
    std::vector<Eigen::Triplet<double, int>> entries;
    entries.reserve(static_cast<size_t>(n) + 2 * m_topology.segments.size());
    for (int v = 0; v < n; ++v) entries.emplace_back(v, v, 1.0);
    for (const Segment& s : m_topology.segments) {
        if (s.i < 0 || s.j < 0) continue;
        entries.emplace_back(s.i, s.j, 1.0);
        entries.emplace_back(s.j, s.i, 1.0);
    }
    m_matrix.resize(n, n);
    m_matrix.setFromTriplets(entries.begin(), entries.end());
    m_matrix.makeCompressed();

    m_slots.reserve(m_topology.segments.size());
    for (const Segment& s : m_topology.segments) {
        Slots slot;
        if (s.i >= 0) slot.ii = value_index(m_matrix, s.i, s.i);
        if (s.j >= 0) slot.jj = value_index(m_matrix, s.j, s.j);
        if (s.i >= 0 && s.j >= 0) {
            slot.ij = value_index(m_matrix, s.i, s.j);
            slot.ji = value_index(m_matrix, s.j, s.i);
        }
        m_slots.push_back(slot);
    }
}

Assembler::Assembler(const StiffnessPattern& pattern, const Scene& scene)
    : m_shape(pattern),
      m_topology(pattern.topology()),
      m_slots(pattern.slots()),
      m_alpha(scene.alpha),
      m_main_tension_N(scene.mains.tension_N),
      m_cross_tension_N(scene.crosses.tension_N),
      m_law(scene.friction),
      m_diameter_mm(0.5 * (scene.mains.diameter_mm + scene.crosses.diameter_mm)) {}

const Vector& Assembler::max_friction() const {
    const Topology& topology = m_topology;
    const int n = topology.node_count();
    if (m_max_friction.size() == n) return m_max_friction;
    // Eq. (5) with the mean diameter of the two strings that cross, then Eq. (4).
    m_max_friction.resize(n);
    auto length = [&topology](int s) { return topology.segments[static_cast<size_t>(s)].length_mm; };
    for (int v = 0; v < n; ++v) {
        const auto k = static_cast<size_t>(v);
        const double f_n = normal_force_N(m_diameter_mm, m_cross_tension_N, length(topology.cross_left[k]),
                                          length(topology.cross_right[k]), m_main_tension_N,
                                          length(topology.main_below[k]), length(topology.main_above[k]));
        m_max_friction[v] = max_friction_N(m_law.mu, f_n);
    }
    return m_max_friction;
}

double Assembler::current_length_mm(int segment, const InPlaneState& state) const {
    const Segment& s = m_topology.segments[static_cast<size_t>(segment)];
    const Vector& u = s.kind == StringKind::cross ? state.ux : state.uy;
    return s.length_mm - displacement(u, s.i) + displacement(u, s.j);
}

double Assembler::shortest_length_mm(const InPlaneState& state, bool mains) const {
    double shortest = std::numeric_limits<double>::infinity();
    for (size_t s = 0; s < m_topology.segments.size(); ++s)
        if (mains || m_topology.segments[s].kind == StringKind::cross)
            shortest = std::min(shortest, current_length_mm(static_cast<int>(s), state));
    return shortest;
}

void Assembler::add_spring(const Slots& s, double k, double* values) const {
    if (s.ii >= 0) values[s.ii] += k;
    if (s.jj >= 0) values[s.jj] += k;
    if (s.ij >= 0) {
        values[s.ij] -= k;
        values[s.ji] -= k;
    }
}

void Assembler::add_friction(const Segment& seg, const Slots& s, const Vector& tangent,
                             double* values) const {
    // Eq. (8): row i gets K_i du_i - K_j du_j, row j gets K_j du_j - K_i du_i. A grommet's term
    // drops out because its displacement is zero.
    if (s.ii >= 0) values[s.ii] += tangent[seg.i];
    if (s.jj >= 0) values[s.jj] += tangent[seg.j];
    if (s.ij >= 0) {
        values[s.ij] -= tangent[seg.j];  // row i, column j
        values[s.ji] -= tangent[seg.i];  // row j, column i
    }
}

double* Assembler::cleared(SparseMatrix& k) const {
    if (k.nonZeros() != pattern().nonZeros()) k = pattern();
    double* values = k.valuePtr();
    std::fill(values, values + k.nonZeros(), 0.0);
    return values;
}

double Assembler::tension_N(const Segment& segment) const {
    return segment.kind == StringKind::main ? m_main_tension_N : m_cross_tension_N;
}

void Assembler::assemble_z(const InPlaneState& state, SparseMatrix& k) const {
    double* values = cleared(k);
    for (size_t s = 0; s < m_topology.segments.size(); ++s) {
        const Segment& seg = m_topology.segments[s];
        // Eq. (1): alpha * T / Lbar
        add_spring(m_slots[s], m_alpha * tension_N(seg) / current_length_mm(static_cast<int>(s), state), values);
    }
}

void Assembler::assemble_z_rate(const InPlaneState& state, const InPlaneState& rate,
                                SparseMatrix& k) const {
    double* values = cleared(k);
    for (size_t s = 0; s < m_topology.segments.size(); ++s) {
        const Segment& seg = m_topology.segments[s];
        const double tension = tension_N(seg);
        const Vector& v = seg.kind == StringKind::cross ? rate.ux : rate.uy;
        const double length = current_length_mm(static_cast<int>(s), state);
        const double d_length = -displacement(v, seg.i) + displacement(v, seg.j);
        add_spring(m_slots[s], -m_alpha * tension * d_length / (length * length), values);
    }
}

InPlaneState Assembler::z_rate_gradient(const InPlaneState& state, const Vector& w, const Vector& g) const {
    const auto n = static_cast<Eigen::Index>(m_topology.node_count());
    InPlaneState p{Vector::Zero(n), Vector::Zero(n)};
    for (size_t s = 0; s < m_topology.segments.size(); ++s) {
        const Segment& seg = m_topology.segments[s];
        // The spring of assemble_z_rate, k' = -alpha T (rate(j) - rate(i)) / Lbar^2, adds
        // k' (w_i - w_j)(g_i - g_j) to w^T K_z' g (a grommet's terms drop out as zeros).
        const double length = current_length_mm(static_cast<int>(s), state);
        const double c = -m_alpha * tension_N(seg) * (displacement(w, seg.i) - displacement(w, seg.j)) *
                         (displacement(g, seg.i) - displacement(g, seg.j)) / (length * length);
        Vector& gradient = seg.kind == StringKind::cross ? p.ux : p.uy;
        if (seg.i >= 0) gradient[seg.i] -= c;
        if (seg.j >= 0) gradient[seg.j] += c;
    }
    return p;
}

void Assembler::assemble_in_plane(const InPlaneState& state, StringKind lateral, SparseMatrix& k,
                                  const std::vector<char>* slipped) const {
    double* values = cleared(k);
    // The slide of each node along the strings that carry friction in this direction.
    const Vector& slide = lateral == StringKind::main ? state.ux : state.uy;
    const Vector& limit = max_friction();
    Vector& tangent = m_tangent;
    tangent.resize(limit.size());
    for (Eigen::Index v = 0; v < tangent.size(); ++v) {
        // Eq. (9)
        tangent[v] = slipped ? limit[v] / ((*slipped)[static_cast<size_t>(v)] ? m_law.post_slip_mm
                                                                              : m_law.slip_mm)
                             : friction_tangent_N_per_mm(m_law, limit[v], slide[v]);
    }
    for (size_t s = 0; s < m_topology.segments.size(); ++s) {
        const Segment& seg = m_topology.segments[s];
        if (seg.kind == lateral) {
            // Eq. (3): a string under constant tension resists lateral offset with T / Lbar.
            add_spring(m_slots[s], tension_N(seg) / current_length_mm(static_cast<int>(s), state), values);
        } else {
            add_friction(seg, m_slots[s], tangent, values);
        }
    }
}

void Assembler::assemble_x(const InPlaneState& state, SparseMatrix& k,
                           const std::vector<char>* slipped) const {
    assemble_in_plane(state, StringKind::main, k, slipped);
}

void Assembler::assemble_y(const InPlaneState& state, SparseMatrix& k,
                           const std::vector<char>* slipped) const {
    assemble_in_plane(state, StringKind::cross, k, slipped);
}

}  // namespace stringbed
