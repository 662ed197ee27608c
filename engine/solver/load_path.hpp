#pragma once
/// @file
/// Following the load path: the paper's incremental scheme and the adaptive one, over the same
/// assembled systems.

#include "../model/stiffness.hpp"
#include "mmatrix_lu.hpp"
#include "ordered_ldlt.hpp"
#include "plan.hpp"
#include "result.hpp"

#include <Eigen/Dense>

#include <limits>

namespace stringbed {

/// The full external load at each node, N.
struct LoadVectors {
    Vector fx, fy, fz;
};

/// Displacements of every node, mm.
struct LoadPathState {
    InPlaneState in_plane;
    Vector uz;
};

/// Factorizations whose symbolic analysis depends on the bed's pattern alone, so that one
/// analysis serves every simulation on that bed, and the matrices they factorize, which have that
/// pattern too: a simulation reuses their storage.
struct Factorizations {
    OrderedLdlt cholesky;  ///< the z system (symmetric positive definite)
    MMatrixLu lu;  ///< the x or y system: M-matrices, no pivoting needed
    SparseMatrix kz, kxy;  ///< the matrices last factorized
    SparseMatrix kz_rate;  ///< dK_z/dlambda along a piece of the in-plane path (run_adaptive)

    /// Analyses what the plan needs and has not been analysed yet.
    void prepare(const SparseMatrix& pattern, bool in_plane);
};

class LoadPath {
public:
    /// @param assembler  the bed's systems (kept by reference)
    /// @param factorizations  analysed for the assembler's pattern (kept by reference)
    /// @param load_node  node whose deflection the curve records
    LoadPath(const Assembler& assembler, Factorizations& factorizations, const Scene& scene,
             const Plan& plan, const LoadVectors& load, int load_node);

    /// The paper's scheme: the load in `increments` equal steps, each solving x, y and z with the
    /// tangents (Eq. (1), (3), (9)) at the state at the start of the step (Eq. (6)-(8)).
    /// A plan that is not incremental solves z once: with no in-plane motion K_z is constant.
    LoadPathState run_paper(Result& result);

    /// Event-located, error-controlled integration of the same load path (see docs/model.md).
    LoadPathState run_adaptive(Result& result);

    /// Sets result.condition to the largest cond_1 of the systems factorized (every in-plane one,
    /// and of the z ones the last, or with run_adaptive the one at full load), and flags a point whose
    /// condition leaves fewer than 4 trustworthy digits (ill_conditioned) or whose solves left a
    /// relative residual above 1e-8 (not_converged).
    void estimate_condition(Result& result);

private:
    bool factorize_z(const InPlaneState& state, Result& result);
    /// cond_1 of the z system now factorized, kept for estimate_condition.
    void keep_z_condition(Result& result);
    bool factorize_in_plane(const InPlaneState& state, bool x, Result& result,
                            const std::vector<char>* slipped = nullptr);
    Vector solve_z(const Vector& rhs, Result& result);
    Vector solve_in_plane(const Vector& rhs, Result& result, bool check_residual = true);
    double in_plane_condition(Result& result) const;
    /// Whether every segment is still longer than zero at `after`. Else fails with
    /// collapsed_segment, saying which segment reaches zero first and at what load: the path from
    /// before(), at load fraction lambda0, to `after`, at lambda1, is straight, so each length is
    /// linear along it. `increment` is the paper scheme's (its message gives the increment's load
    /// range and the shortest length it reached instead of the load), 0 for the adaptive trace.
    /// before() is called only on a collapse.
    template <typename Before>
    bool check_lengths(Before&& before, const InPlaneState& after, double lambda0, double lambda1, int increment,
                       Result& result) const {
        const double shortest = m_assembler.shortest_length_mm(after, m_plan.in_plane_y);
        if (shortest > 0.0) return true;
        fail_collapsed(before(), after, shortest, lambda0, lambda1, increment, result);
        return false;
    }
    void fail_collapsed(const InPlaneState& before, const InPlaneState& after, double shortest, double lambda0,
                        double lambda1, int increment, Result& result) const;
    void record(double load_fraction, const LoadPathState& state, Result& result) const;
    LoadPathState zero_state() const;

    /// A straight piece of the in-plane path: u(lambda) = start + (lambda - lambda0) * rate.
    /// With y at rest (a plan without the y system) uy0 and rate_y are empty.
    struct Piece {
        double lambda0;
        Vector ux0, uy0, rate_x, rate_y;
    };
    /// Traces the in-plane path exactly: between slip events K_x and K_y are constant, so the path
    /// is piecewise linear; each event is located where a crossing's slide reaches slip_mm.
    bool trace_in_plane(std::vector<Piece>& pieces, Result& result);
    InPlaneState in_plane_at(const std::vector<Piece>& pieces, double lambda) const;
    /// The state at lambda along piece p (u_y zero when the piece holds no y).
    InPlaneState on_piece(const Piece& p, double lambda) const;

    const Assembler& m_assembler;
    const Scene& m_scene;
    Plan m_plan;
    LoadVectors m_load;
    int m_load_node;
    SparseMatrix &m_kz, &m_kxy, &m_kz_rate;  ///< the workspace's matrices
    OrderedLdlt& m_cholesky;
    MMatrixLu& m_lu;
    bool m_have_z = false;
    double m_z_condition = std::numeric_limits<double>::quiet_NaN();  ///< kept by keep_z_condition
};

}  // namespace stringbed
