#include "load_path.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>

namespace stringbed {

namespace {
/// The 1-norm: the largest column sum of |a|.
double norm1(const SparseMatrix& a) {
    double worst = 0.0;
    for (int col = 0; col < a.outerSize(); ++col) {
        double sum = 0.0;
        for (SparseMatrix::InnerIterator it(a, col); it; ++it) sum += std::abs(it.value());
        worst = std::max(worst, sum);
    }
    return worst;
}
/// Both systems are non-singular M-matrices (docs/model.md), so their inverses are non-negative
/// and ||A^-1||_1 = ||A^-T 1||_inf exactly: one solve gives cond_1(A) = ||A||_1 ||A^-1||_1.
/// `solve_ones(c)` is A^-T (c 1); c = min(1, ||A||_1) keeps the solve's values from overflowing
/// where ||A^-1||_1 alone would (strings of 1e-300 N: about 1e301, for a condition near 170).
template <typename SolveOnes>
double condition_1(const SparseMatrix& a, SolveOnes&& solve_ones) {
    const double norm = norm1(a);
    const double c = std::min(1.0, norm);
    return solve_ones(c).cwiseAbs().maxCoeff() * (norm / c);
}
/// Keeps in `slot` the largest value noted, `slot` starting as NaN (none noted yet).
void keep_largest(double& slot, double value) { slot = std::isnan(slot) ? value : std::max(slot, value); }
void note_condition(double condition, Result& result) { keep_largest(result.condition, condition); }
}  // namespace

void Factorizations::prepare(const SparseMatrix& pattern, bool in_plane) {
    if (!cholesky.analyzed()) cholesky.analyze(pattern);
    if (in_plane && !lu.analyzed()) lu.analyze(pattern);
}

LoadPath::LoadPath(const Assembler& assembler, Factorizations& factorizations, const Scene& scene,
                   const Plan& plan, const LoadVectors& load, int load_node)
    : m_assembler(assembler),
      m_scene(scene),
      m_plan(plan),
      m_load(load),
      m_load_node(load_node),
      m_kz(factorizations.kz),
      m_kxy(factorizations.kxy),
      m_kz_rate(factorizations.kz_rate),
      m_cholesky(factorizations.cholesky),
      m_lu(factorizations.lu) {
    factorizations.prepare(assembler.pattern(), plan.in_plane_x || plan.in_plane_y);
}

LoadPathState LoadPath::zero_state() const {
    const auto n = static_cast<Eigen::Index>(m_assembler.topology().node_count());
    return {{Vector::Zero(n), Vector::Zero(n)}, Vector::Zero(n)};
}

bool LoadPath::factorize_z(const InPlaneState& state, Result& result) {
    m_assembler.assemble_z(state, m_kz);
    m_cholesky.factorize(m_kz);
    ++result.factorizations;
    m_have_z = m_cholesky.succeeded();
    if (m_cholesky.positive_definite()) return true;
    result.status = Status::singular;
    result.message = "the out-of-plane stiffness is not positive definite";
    return false;
}

bool LoadPath::factorize_in_plane(const InPlaneState& state, bool x, Result& result,
                                  const std::vector<char>* slipped) {
    if (x)
        m_assembler.assemble_x(state, m_kxy, slipped);
    else
        m_assembler.assemble_y(state, m_kxy, slipped);
    const bool factorized = m_lu.factorize(m_kxy);
    ++result.factorizations;
    if (factorized) {
        note_condition(in_plane_condition(result), result);
        return true;
    }
    result.status = Status::singular;
    result.message = std::string("the in-plane ") + (x ? "x" : "y") + " stiffness is singular";
    return false;
}

namespace {
/// The 2-norm, also where squaring the entries would underflow or overflow (a load of 1e-200 N
/// or 1e160 N made the plain norm 0 or infinite, and the residual check say nothing): the plain
/// norm where its value shows that neither happened, else Eigen's stableNorm, which scales by
/// the largest entry (blueNorm, cheaper, returns 0 for entries near 1e-322).
double safe_norm(const Vector& v) {
    const double plain = v.norm();
    return plain > 1e-150 && plain < 1e150 ? plain : v.stableNorm();
}

/// ||apply(x) - rhs|| / ||rhs|| for a linear `apply` (a matrix-vector product), given
/// norm = safe_norm(rhs); 0 when rhs is zero. Near the top of the double range the product can
/// overflow where the residual is small (a load of 1e308 N: a diagonal term of K_z u is 40 times
/// the load), so x and rhs are first scaled together by a power of two, exactly, to rhs's
/// largest entry near 1; the ratio does not change.
template <typename Apply>
double relative_residual(Apply&& apply, const Vector& x, const Vector& rhs, double norm) {
    if (norm == 0.0) return 0.0;
    if (norm < 1e150) return safe_norm(apply(x) - rhs) / norm;
    const int e = std::ilogb(rhs.cwiseAbs().maxCoeff());
    const auto scaled = [e](const Vector& v) { return v.unaryExpr([e](double a) { return std::ldexp(a, -e); }).eval(); };
    const Vector scaled_rhs = scaled(rhs);
    return safe_norm(apply(scaled(x)) - scaled_rhs) / safe_norm(scaled_rhs);
}

/// Relative residual ||k du - rhs|| / ||rhs||.
void note_residual(const SparseMatrix& k, const Vector& du, const Vector& rhs, Result& result) {
    const double norm = safe_norm(rhs);
    if (norm == 0.0) return;
    keep_largest(result.residual, relative_residual([&](const Vector& x) -> Vector { return k * x; }, du, rhs, norm));
}
}  // namespace

Vector LoadPath::solve_z(const Vector& rhs, Result& result) {
    Vector du = m_cholesky.solve(rhs);
    ++result.solves;
    note_residual(m_kz, du, rhs, result);
    return du;
}

Vector LoadPath::solve_in_plane(const Vector& rhs, Result& result, bool check_residual) {
    Vector du = m_lu.solve(rhs);
    ++result.solves;
    if (check_residual) note_residual(m_kxy, du, rhs, result);
    return du;
}


double LoadPath::in_plane_condition(Result& result) const {
    ++result.solves;
    return condition_1(m_kxy, [&](double c) { return m_lu.solve_transpose(Vector::Constant(m_kxy.rows(), c)); });
}

void LoadPath::keep_z_condition(Result& result) {
    ++result.solves;
    m_z_condition = condition_1(m_kz, [&](double c) { return m_cholesky.solve(Vector::Constant(m_kz.rows(), c)); });
}

void LoadPath::estimate_condition(Result& result) {
    if (std::isnan(m_z_condition) && m_have_z) keep_z_condition(result);
    if (!std::isnan(m_z_condition)) note_condition(m_z_condition, result);
    const double condition = std::isnan(result.condition) ? 0.0 : result.condition;
    if (result.status != Status::ok) return;
    constexpr double trusted_digits_lost = 1e-4;  // kappa * eps beyond this leaves < 4 digits
    if (!(condition * std::numeric_limits<double>::epsilon() <= trusted_digits_lost)) {
        std::ostringstream s;
        s << "condition number " << condition << " leaves fewer than 4 trustworthy digits";
        result.status = Status::ill_conditioned;
        result.message = s.str();
    } else if (!(result.residual <= 1e-8) && !std::isnan(result.residual)) {
        std::ostringstream s;
        s << "relative residual " << result.residual << " of a linear solve exceeds 1e-8";
        result.status = Status::not_converged;
        result.message = s.str();
    }
}

namespace {
/// "cross 8 between main 7 and main 8", "main 1 between the frame and cross 1".
std::string describe(const Topology& t, const Segment& seg) {
    const bool cross = seg.kind == StringKind::cross;
    const Crossing& any = t.nodes[static_cast<size_t>(seg.i >= 0 ? seg.i : seg.j)];
    auto end = [&](int node) {
        if (node < 0) return std::string("the frame");
        const Crossing& c = t.nodes[static_cast<size_t>(node)];
        return (cross ? "main " : "cross ") + std::to_string(cross ? c.main : c.cross);
    };
    return (cross ? "cross " + std::to_string(any.cross) : "main " + std::to_string(any.main)) + " between " +
           end(seg.i) + " and " + end(seg.j);
}
}  // namespace

void LoadPath::fail_collapsed(const InPlaneState& before, const InPlaneState& after, double shortest, double lambda0,
                              double lambda1, int increment, Result& result) const {
    // The first segment to reach zero between the two states, and the fraction of the way it does
    // (with u_y at rest the mains keep their lengths and never qualify).
    const Topology& topology = m_assembler.topology();
    double first = std::numeric_limits<double>::infinity();
    size_t which = 0;
    for (size_t k = 0; k < topology.segments.size(); ++k) {
        const double end = m_assembler.current_length_mm(static_cast<int>(k), after);
        if (end > 0.0) continue;
        const double start = m_assembler.current_length_mm(static_cast<int>(k), before);
        const double t = start > 0.0 ? start / (start - end) : 0.0;
        if (t < first) {
            first = t;
            which = k;
        }
    }
    std::ostringstream s;
    s << std::setprecision(4);
    if (increment > 0) {
        // The scheme's slides lag the exact ones, so where in the increment its own straight step
        // crosses zero says little of the load at which the bed gives way: the increment's range.
        s << "a slide exceeded a segment's length in increment " << increment << " of " << m_scene.solver.increments
          << " (" << 100.0 * lambda0 << "% to " << 100.0 * lambda1 << "% of the load): the shortest segment would be "
          << std::setprecision(6) << shortest << " mm long, the first to reach 0 being on "
          << describe(topology, topology.segments[which]);
    } else {
        const double lambda = lambda0 + first * (lambda1 - lambda0);
        s << "a slide exceeds a segment's length: the first to reach 0, on " << describe(topology, topology.segments[which])
          << ", does so at " << 100.0 * lambda << "% of the load (" << lambda * m_scene.load.force_N << " N)";
    }
    result.status = Status::collapsed_segment;
    result.message = s.str();
}

void LoadPath::record(double load_fraction, const LoadPathState& state, Result& result) const {
    if (m_plan.keep_curve)
        result.curve.push_back({load_fraction * m_scene.load.force_N, state.uz[m_load_node]});
}

LoadPathState LoadPath::run_paper(Result& result) {
    LoadPathState state = zero_state();
    const int steps = m_scene.solver.increments;
    record(0.0, state, result);

    if (!m_plan.incremental) {
        // No in-plane motion, so K_z never changes and the z problem is linear: one solve gives
        // what every increment of the paper's scheme would add up to.
        if (!factorize_z(state.in_plane, result)) return state;
        state.uz = solve_z(m_load.fz, result);
        result.increments = 1;
        result.stiffness_error = 0.0;  // exact but for rounding
        result.deflection_error = 0.0;
        if (m_plan.keep_curve) {
            result.curve.clear();
            for (int n = 0; n <= steps; ++n) {
                const double fraction = static_cast<double>(n) / steps;
                result.curve.push_back({fraction * m_scene.load.force_N, fraction * state.uz[m_load_node]});
            }
        }
        return state;
    }

    const double h = 1.0 / steps;
    const Vector dfx = m_load.fx * h, dfy = m_load.fy * h, dfz = m_load.fz * h;
    const double slip_mm = m_scene.friction.slip_mm;
    // K_x depends on the state only through which crossings have slipped (Eq. (9)) and on u_y;
    // while neither changes the factorization is reused: the same matrix, the same numbers.
    std::vector<char> slipped_x(static_cast<size_t>(state.uz.size()), 0), factored_for;
    bool have_x = false;
    double first_duz = 0.0, last_duz = 0.0;

    for (int n = 1; n <= steps; ++n) {
        if (!factorize_z(state.in_plane, result)) return state;
        const Vector duz = solve_z(dfz, result);
        Vector dux, duy;
        if (m_plan.in_plane_x) {
            for (Eigen::Index v = 0; v < state.uz.size(); ++v)
                slipped_x[static_cast<size_t>(v)] = std::abs(state.in_plane.ux[v]) > slip_mm;
            if (!have_x || m_plan.in_plane_y || slipped_x != factored_for) {
                if (!factorize_in_plane(state.in_plane, true, result)) return state;
                factored_for = slipped_x;
                have_x = true;
            }
            dux = solve_in_plane(dfx, result);
        }
        if (m_plan.in_plane_y) {
            if (!factorize_in_plane(state.in_plane, false, result)) return state;
            duy = solve_in_plane(dfy, result);
            have_x = false;  // the shared LU now holds K_y
        }
        state.uz += duz;
        if (m_plan.in_plane_x) state.in_plane.ux += dux;
        if (m_plan.in_plane_y) state.in_plane.uy += duy;
        ++result.increments;
        if (n == 1) first_duz = duz[m_load_node];
        last_duz = duz[m_load_node];
        // n / steps, correctly rounded (n * h is not: 49 * (1.0 / 49) is below 1), so that the
        // curve ends exactly at the full force as the other methods' do.
        record(static_cast<double>(n) / steps, state, result);
        const auto before = [&] {
            InPlaneState b = state.in_plane;
            if (m_plan.in_plane_x) b.ux -= dux;
            if (m_plan.in_plane_y) b.uy -= duy;
            return b;
        };
        if (!check_lengths(before, state.in_plane, (n - 1) * h, n * h, n, result)) return state;
    }
    // Forward Euler along the load path is the left rectangle rule for the rate du/dlambda; its
    // leading error is h/2 (g(1) - g(0)), estimated from the first and last increments.
    const double uz = state.uz[m_load_node];
    result.deflection_error = std::abs(0.5 * (last_duz - first_duz) / uz);
    result.stiffness_error = result.deflection_error;
    return state;
}

}  // namespace stringbed

namespace stringbed {

namespace {

/// Load fraction after which a slide that moves at `rate` from `u` reaches +-slip (crossing into
/// or out of the elastic range), or infinity.
double time_to_threshold(double u, double rate, double slip, bool slipped) {
    if (rate == 0.0) return std::numeric_limits<double>::infinity();
    if (!slipped) return ((rate > 0.0 ? slip : -slip) - u) / rate;
    if (u > 0.0 && rate < 0.0) return (slip - u) / rate;
    if (u < 0.0 && rate > 0.0) return (-slip - u) / rate;
    return std::numeric_limits<double>::infinity();
}

}  // namespace

namespace {

using SparseVector = Eigen::SparseVector<double>;

/// Solves with K_x after slip events without refactorizing it. An event changes the friction
/// tangent K_i of a few crossings, which changes K_x = S + L diag(K) (Eq. (8)) in their columns
/// only: K = K0 + sum_b dK_b L e_b e_b^T. With K0 factorized, the Woodbury identity gives
///   K^-1 f = y0 - sum_b dK_b z_b t_b,   y0 = K0^-1 f,   z_b = K0^-1 L e_b,
///   (I + [dK_b z_b(node_a)]_ab) t = y0(nodes).
class SlipUpdates {
public:
    void reset(Vector y0, std::vector<char> base_slipped) {
        m_y0 = std::move(y0);
        m_base = std::move(base_slipped);
        m_nodes.clear();
        m_delta.clear();
        m_columns.clear();
    }
    [[nodiscard]] const std::vector<char>& base() const { return m_base; }
    [[nodiscard]] size_t size() const { return m_nodes.size(); }

    /// Records that `node`'s tangent now differs from the base by `delta` (zero when it is back in
    /// its base state); `column()` gives L e_node, solved with `solve` the first time only.
    template <typename Column, typename Solve>
    void set(int node, double delta, Column&& column, Solve&& solve) {
        for (size_t b = 0; b < m_nodes.size(); ++b)
            if (m_nodes[b] == node) {
                m_delta[b] = delta;
                return;
            }
        m_nodes.push_back(node);
        m_delta.push_back(delta);
        m_columns.push_back(column());
        const auto k = static_cast<Eigen::Index>(m_nodes.size());
        if (m_z.cols() < k) m_z.conservativeResize(m_y0.size(), std::max<Eigen::Index>(2 * m_z.cols(), 16));
        m_z.col(k - 1) = solve(Vector(m_columns.back()));
    }

    [[nodiscard]] Vector rate() const {
        const auto k = static_cast<Eigen::Index>(m_nodes.size());
        if (k == 0) return m_y0;
        Eigen::MatrixXd m = Eigen::MatrixXd::Identity(k, k);
        Vector rhs(k);
        for (Eigen::Index a = 0; a < k; ++a) {
            const int node = m_nodes[static_cast<size_t>(a)];
            rhs[a] = m_y0[node];
            for (Eigen::Index b = 0; b < k; ++b) m(a, b) += m_delta[static_cast<size_t>(b)] * m_z(node, b);
        }
        const Vector t = m.partialPivLu().solve(rhs);
        const Vector weights = Eigen::Map<const Vector>(m_delta.data(), k).cwiseProduct(t);
        Vector v = m_y0;
        v.noalias() -= m_z.leftCols(k) * weights;  // one pass over the columns
        return v;
    }

    /// K v, from K0 and the updates: K0 v + sum_b dK_b v(node_b) L e_b.
    [[nodiscard]] Vector multiply(const SparseMatrix& k0, const Vector& v) const {
        Vector kv = k0 * v;
        for (size_t b = 0; b < m_nodes.size(); ++b)
            kv += (m_delta[b] * v[m_nodes[b]]) * m_columns[b];
        return kv;
    }

private:
    Vector m_y0;
    std::vector<char> m_base;
    std::vector<int> m_nodes;
    std::vector<double> m_delta;
    Eigen::MatrixXd m_z;  ///< z_b = K0^-1 L e_b in its first size() columns (kept between resets)
    std::vector<SparseVector> m_columns;
};

/// Column `node` of the friction Laplacian of the strings that carry friction in x (the crosses).
SparseVector friction_column(const Topology& t, int node) {
    SparseVector c(t.node_count());
    for (int s : {t.cross_left[static_cast<size_t>(node)], t.cross_right[static_cast<size_t>(node)]}) {
        const Segment& seg = t.segments[static_cast<size_t>(s)];
        c.coeffRef(node) += 1.0;
        const int other = seg.i == node ? seg.j : seg.i;
        if (other >= 0) c.coeffRef(other) -= 1.0;
    }
    return c;
}

}  // namespace

bool LoadPath::trace_in_plane(std::vector<Piece>& pieces, Result& result) {
    const Topology& topology = m_assembler.topology();
    const auto n = static_cast<Eigen::Index>(topology.node_count());
    const double slip = m_scene.friction.slip_mm;
    const FrictionLaw& law = m_scene.friction;
    InPlaneState state{Vector::Zero(n), Vector::Zero(n)};
    std::vector<char> slipped_x(static_cast<size_t>(n), 0), slipped_y(static_cast<size_t>(n), 0);
    double lambda = 0.0;
    // With y at rest K_x changes only at events, through a few columns: update rather than
    // refactorize, and start afresh after this many updated crossings.
    const bool updatable = m_plan.in_plane_x && !m_plan.in_plane_y;
    constexpr size_t max_updates = 48;
    SlipUpdates updates;
    bool have_base = false;
    std::vector<int> flipped_x;  // the crossings whose x state flipped at the last event
    const Vector& limit = m_assembler.max_friction();
    auto tangent = [&](int v, bool slipped) {
        return limit[v] / (slipped ? law.post_slip_mm : law.slip_mm);
    };
    auto refactorize_x = [&]() {
        if (!factorize_in_plane(state, true, result, &slipped_x)) return false;
        updates.reset(solve_in_plane(m_load.fx, result), slipped_x);
        have_base = updatable;
        return true;
    };
    const double fx_norm = safe_norm(m_load.fx);
    std::vector<double> to_x(static_cast<size_t>(n)), to_y(static_cast<size_t>(n));
    // Every event flips at least one crossing; a path that flips more often than this chatters.
    const int max_events = 4 * static_cast<int>(n) + 16;
    for (int events = 0;; ++events) {
        if (events > max_events) {
            result.status = Status::not_converged;
            result.message = "slip events do not settle (a crossing chatters at its slip limit)";
            return false;
        }
        // With y at rest (loads in the x-z plane) a piece holds no y: on_piece reads it as zero.
        Piece piece{lambda, state.ux, m_plan.in_plane_y ? state.uy : Vector(), Vector::Zero(n), Vector()};
        if (m_plan.in_plane_x) {
            if (updatable && have_base && updates.size() <= max_updates) {
                for (const int v : flipped_x) {
                    const auto k = static_cast<size_t>(v);
                    updates.set(v, tangent(v, slipped_x[k]) - tangent(v, updates.base()[k]),
                                [&] { return friction_column(topology, v); },
                                [&](const Vector& c) { return solve_in_plane(c, result, false); });
                }
            }
            if (!updatable || !have_base || updates.size() > max_updates)
                if (!refactorize_x()) return false;
            piece.rate_x = updates.rate();
            // The residual with the current K_x: from the base and the updates (the base when
            // there are none, as after a fresh factorization, which is then the current K_x).
            double residual = relative_residual(
                [&](const Vector& x) -> Vector { return updates.multiply(m_kxy, x); }, piece.rate_x, m_load.fx,
                fx_norm);
            if (updates.size() > 0 && !(residual <= 1e-10)) {
                // The update lost accuracy (a badly conditioned base): factorize afresh.
                if (!refactorize_x()) return false;
                piece.rate_x = updates.rate();
                residual = relative_residual([&](const Vector& x) -> Vector { return m_kxy * x; }, piece.rate_x,
                                             m_load.fx, fx_norm);
            }
            if (fx_norm > 0.0) keep_largest(result.residual, residual);
        }
        if (m_plan.in_plane_y) {
            if (!factorize_in_plane(state, false, result, &slipped_y)) return false;
            piece.rate_y = solve_in_plane(m_load.fy, result);
        }
        const double remaining = 1.0 - lambda;
        double step = remaining;
        for (Eigen::Index v = 0; v < n; ++v) {
            const auto k = static_cast<size_t>(v);
            // A crossing without friction (mu = 0 or D = 0) has no event: its tangent is zero
            // on both sides of slip_mm.
            const bool has_friction = m_plan.friction && limit[v] > 0.0;
            to_x[k] = has_friction ? time_to_threshold(state.ux[v], piece.rate_x[v], slip, slipped_x[k])
                                   : std::numeric_limits<double>::infinity();
            step = std::min(step, std::max(to_x[k], 0.0));
            if (!m_plan.in_plane_y) continue;
            to_y[k] = has_friction ? time_to_threshold(state.uy[v], piece.rate_y[v], slip, slipped_y[k])
                                   : std::numeric_limits<double>::infinity();
            step = std::min(step, std::max(to_y[k], 0.0));
        }
        state.ux += step * piece.rate_x;
        if (m_plan.in_plane_y) state.uy += step * piece.rate_y;
        pieces.push_back(std::move(piece));
        if (!check_lengths([&] { return on_piece(pieces.back(), lambda); }, state, lambda, lambda + step, 0, result))
            return false;
        ++result.increments;
        if (step >= remaining) return true;
        lambda += step;
        // Flip every crossing whose threshold falls at this event (mirror-image crossings reach it
        // together) and put its slide exactly on the threshold.
        const double same = step + 1e-12;
        auto flip = [&](std::vector<double>& to, std::vector<char>& slipped, Vector& u, std::vector<int>* flipped) {
            if (flipped) flipped->clear();
            for (Eigen::Index v = 0; v < n; ++v) {
                const auto k = static_cast<size_t>(v);
                if (to[k] > same) continue;
                slipped[k] = !slipped[k];
                u[v] = std::copysign(slip, u[v]);
                if (flipped) flipped->push_back(static_cast<int>(v));
            }
        };
        flip(to_x, slipped_x, state.ux, &flipped_x);
        if (m_plan.in_plane_y) flip(to_y, slipped_y, state.uy, nullptr);
    }
}

InPlaneState LoadPath::on_piece(const Piece& p, double lambda) const {
    const double t = lambda - p.lambda0;
    if (p.rate_y.size() == 0) return {p.ux0 + t * p.rate_x, Vector::Zero(p.ux0.size())};
    return {p.ux0 + t * p.rate_x, p.uy0 + t * p.rate_y};
}

InPlaneState LoadPath::in_plane_at(const std::vector<Piece>& pieces, double lambda) const {
    auto it = std::upper_bound(pieces.begin(), pieces.end(), lambda,
                               [](double l, const Piece& p) { return l < p.lambda0; });
    return on_piece(*std::prev(it), lambda);
}

LoadPathState LoadPath::run_adaptive(Result& result) {
    LoadPathState state = zero_state();
    std::vector<Piece> pieces;
    if (!trace_in_plane(pieces, result)) {
        if (!pieces.empty()) state.in_plane = in_plane_at(pieces, pieces.back().lambda0);
        return state;
    }
    state.in_plane = in_plane_at(pieces, 1.0);

    // u_z(1) is the integral over lambda of g = K_z(u(lambda))^-1 F_z, by the cubic Hermite rule
    // with g' = -K_z^-1 K_z' g (one more solve with the same factorization):
    //   integral over [a, b] ~ h/2 (g_a + g_b) + h^2/12 (g'_a - g'_b).
    // g is continuous along the whole path but g' jumps at the slip events (the in-plane rate in
    // K_z' changes there), so the integration runs across pieces: it starts from one interval
    // [0, 1], a's g' is taken along the piece that starts at a and b's along the piece that ends
    // at b (at an event, one factorization gives both). An interval within one piece is accepted
    // when the Hermite term, |h^2/12 (g'_a - g'_b)|, is within its share of the tolerance (the
    // rule's own error is far smaller). Across events that term can cancel (jumps of g' of both
    // signs), so an interval with events inside is accepted when kink_bound, which adds the
    // jumps' contributions in absolute value, is within its share (docs/model.md). Otherwise an
    // interval with events inside is split at the event nearest its midpoint and each half is
    // tested again on its own: |halves - whole| says little of the halves' error there, since the
    // whole's kink error and the halves' smooth error can cancel in it. An interval within one
    // piece is halved and checked by step doubling with Richardson extrapolation,
    // (halves - whole) / 15. Refined far enough, every interval lies within one piece, as when
    // each piece was integrated alone.
    struct Sample {
        double lambda;
        Vector g;
        Vector dg_left, dg_right;  // g' along the piece that ends here and the one that starts here
        // When set: p with [g' along a piece]_load ~ -p . rate of that piece (keep_jump_weights).
        std::optional<InPlaneState> jump_weights;
    };
    const size_t last = pieces.size() - 1;  // event j, 1 <= j <= last, starts piece j
    const Vector zero_y = Vector::Zero(state.uz.size());  // the y rate of a piece that holds none
    SparseMatrix& rate_matrix = m_kz_rate;
    auto rate_along = [&](size_t piece, const InPlaneState& at, const Vector& g) -> Vector {
        const Piece& p = pieces[piece];
        m_assembler.assemble_z_rate(at, {p.rate_x, p.rate_y.size() ? p.rate_y : zero_y}, rate_matrix);
        ++result.solves;
        return -m_cholesky.solve(rate_matrix * g);
    };
    // g at `lambda` on piece `left`, and g' along it and along piece `right` (the next one when
    // lambda is an event, else the same).
    auto sample = [&](size_t left, size_t right, double lambda, Sample& out) {
        const InPlaneState at = on_piece(pieces[left], lambda);
        out.lambda = lambda;
        if (!factorize_z(at, result)) return false;
        out.g = solve_z(m_load.fz, result);
        out.dg_left = rate_along(left, at, out.g);
        out.dg_right = right == left ? out.dg_left : rate_along(right, at, out.g);
        return true;
    };
    // p = grad over the rate of w^T K_z'(rate) g with w = K_z^-1 e_load, at the sample just
    // factorized: [g' along piece k]_load = -w^T K_z'(rate_k) g = -p . rate_k (K_z symmetric), so
    // one solve gives the load node's g' along every piece, to first order in how far the path
    // moves from here, with no factorization per event.
    // Under a point load F_z = f e_load, so w = g / f needs no solve of its own.
    Vector unit_load = Vector::Zero(m_load.fz.size());
    unit_load[m_load_node] = 1.0;
    const double f_load = m_load.fz[m_load_node];
    const bool point_load = f_load != 0.0 && m_load.fz.cwiseAbs().sum() == std::abs(f_load);
    auto keep_jump_weights = [&](size_t piece, Sample& at) {
        Vector w;
        if (point_load) {
            w = at.g / f_load;
        } else {
            ++result.solves;
            w = m_cholesky.solve(unit_load);
        }
        at.jump_weights = m_assembler.z_rate_gradient(on_piece(pieces[piece], at.lambda), w, at.g);
    };
    auto along = [&](const InPlaneState& weights, size_t piece) {
        const Piece& p = pieces[piece];
        double d = -weights.ux.dot(p.rate_x);
        if (p.rate_y.size() > 0) d -= weights.uy.dot(p.rate_y);
        return d;
    };
    // A bound on the Hermite rule's error over an interval with events inside, pieces
    // first..last_piece. The error is the integral of the rule's Peano kernel against dg':
    // h^2 phi(s) with phi(s) = s^2/2 - s/2 + 1/12, s = (b - lambda)/h, |phi| <= 1/12. A jump J of
    // g' at an event contributes -J h^2 phi(s), the smooth change of g' within a piece at most
    // h^2/12 times its size. In |h^2/12 (g'_a - g'_b)| jumps of both signs cancel; here they add.
    // g' along piece k at the load node is estimated from the weights kept at each end of the
    // interval, da_k and db_k, each right to first order in how far the path moves from its end.
    // Three readings of them give three bounds, and the largest is taken: g' along piece k is da_k
    // throughout, or db_k, or interpolated linearly between them (d_k(lambda)). In each, the jump
    // at event k is d_k - d_(k-1) there, the smooth change within piece k is d_k across it, and
    // what the exact one-sided g' at the two ends leave over beyond the estimates counts as
    // smooth change too. Where the path moves far across the interval the readings disagree and
    // the bound errs upward: one end's estimates alone missed the jumps by a factor of ten across
    // [0, 1] (docs/model.md). Stops once past `limit`.
    std::vector<double> along_a, along_b;
    auto kink_bound = [&](const Sample& a, const Sample& b, size_t first, size_t last_piece, double limit) {
        const double h = b.lambda - a.lambda;
        along_a.clear();
        along_b.clear();
        for (size_t k = first; k <= last_piece; ++k) {
            along_a.push_back(along(*a.jump_weights, k));
            along_b.push_back(along(*b.jump_weights, k));
        }
        auto phi = [](double s) { return std::abs(s * s / 2.0 - s / 2.0 + 1.0 / 12.0); };
        double largest = 0.0;
        enum class Reading { a_end, b_end, interpolated };
        for (const Reading reading : {Reading::a_end, Reading::b_end, Reading::interpolated}) {
            auto d = [&](size_t k, double lambda) {
                const double t = reading == Reading::a_end ? 0.0
                                 : reading == Reading::b_end ? 1.0
                                                             : (lambda - a.lambda) / h;
                return (1.0 - t) * along_a[k - first] + t * along_b[k - first];
            };
            double total = std::abs(a.dg_right[m_load_node] - d(first, a.lambda)) / 12.0;
            for (size_t k = first; k <= last_piece && total <= limit; ++k) {
                const double begin = k == first ? a.lambda : pieces[k].lambda0;
                const double end = k == last_piece ? b.lambda : pieces[k + 1].lambda0;
                if (k > first) total += std::abs(d(k, begin) - d(k - 1, begin)) * phi((b.lambda - begin) / h);
                total += std::abs(d(k, end) - d(k, begin)) / 12.0;
            }
            total += std::abs(b.dg_left[m_load_node] - d(last_piece, b.lambda)) / 12.0;
            largest = std::max(largest, h * h * total);
            if (total > limit) break;
        }
        return largest;
    };
    auto hermite = [](const Sample& a, const Sample& b) -> Vector {
        const double h = b.lambda - a.lambda;
        return 0.5 * h * (a.g + b.g) + h * h / 12.0 * (a.dg_right - b.dg_left);
    };

    const double tol = m_scene.solver.tolerance;
    const int max_factorizations = 4000;
    double error = 0.0;
    Vector uz = Vector::Zero(state.uz.size());
    record(0.0, state, result);
    struct Interval {
        Sample a, b;
        size_t first_event, end_event;  // the events inside: first_event <= j < end_event
        int depth;                      // halvings within one piece
    };
    std::vector<Interval> stack;
    Interval whole_path;
    // An interval with events inside has the jump weights at both of its ends (kink_bound).
    if (!sample(0, 0, 0.0, whole_path.a)) return state;
    if (last > 0) keep_jump_weights(0, whole_path.a);
    if (!sample(last, last, 1.0, whole_path.b)) return state;
    keep_z_condition(result);  // K_z at full load, whatever order the samples come in
    if (last > 0) keep_jump_weights(last, whole_path.b);
    // Shares of the tolerance are of the smaller of g at the two ends, the deflection under the
    // whole load at the first and at the last stiffness: u_z(1) is not below it while g is
    // monotone along the path, so the reported relative error stays within the tolerance.
    const double scale = std::min(std::abs(whole_path.a.g[m_load_node]), std::abs(whole_path.b.g[m_load_node]));
    whole_path.first_event = 1;
    whole_path.end_event = last + 1;
    whole_path.depth = 0;
    stack.push_back(std::move(whole_path));
    while (!stack.empty()) {
        Interval iv = std::move(stack.back());
        stack.pop_back();
        const double h = iv.b.lambda - iv.a.lambda;
        const bool one_piece = iv.first_event == iv.end_event;
        const Vector whole = hermite(iv.a, iv.b);
        const double share = tol * scale * h;
        double term = std::abs(h * h / 12.0 * (iv.a.dg_right - iv.b.dg_left)[m_load_node]);
        // With events inside, kink_bound bounds the error where the Hermite term need not.
        if (!one_piece && term <= share)
            term = kink_bound(iv.a, iv.b, iv.first_event - 1, iv.end_event - 1, share / (h * h));
        if (term <= share || h <= 0.0) {
            uz += whole;
            error += term;
            state.uz = uz;
            ++result.increments;
            record(iv.b.lambda, state, result);
            continue;
        }
        if (result.factorizations > max_factorizations) {
            result.status = Status::not_converged;
            result.message = "the adaptive method did not reach its tolerance within its work limit";
            return state;
        }
        Sample mid;
        if (!one_piece) {
            // Split at the event nearest the midpoint.
            const double centre = iv.a.lambda + 0.5 * h;
            const auto begin = pieces.begin() + static_cast<std::ptrdiff_t>(iv.first_event);
            const auto end = pieces.begin() + static_cast<std::ptrdiff_t>(iv.end_event);
            const auto above = std::lower_bound(begin, end, centre,
                                                [](const Piece& p, double l) { return p.lambda0 < l; });
            size_t split = static_cast<size_t>(above - pieces.begin());
            if (above == end || (above != begin && centre - std::prev(above)->lambda0 < above->lambda0 - centre))
                --split;
            if (!sample(split - 1, split, pieces[split].lambda0, mid)) return state;
            // Either half that still holds events is judged by kink_bound, with weights at both ends.
            if (split > iv.first_event || split + 1 < iv.end_event) keep_jump_weights(split, mid);
            stack.push_back({mid, std::move(iv.b), split + 1, iv.end_event, 0});
            stack.push_back({std::move(iv.a), std::move(mid), iv.first_event, split, 0});
            continue;
        }
        const size_t piece = iv.first_event - 1;
        if (!sample(piece, piece, iv.a.lambda + 0.5 * h, mid)) return state;
        const Vector left_half = hermite(iv.a, mid);
        const Vector halves = left_half + hermite(mid, iv.b);
        const Vector correction = (halves - whole) / 15.0;
        const double err = std::abs(correction[m_load_node]);
        if (err <= tol * scale * h || iv.depth >= 30) {
            // The curve at mid takes the left half's rule alone (the extrapolation is the whole
            // interval's).
            state.uz = uz + left_half;
            record(mid.lambda, state, result);
            uz += halves + correction;
            error += err;
            state.uz = uz;
            result.increments += 2;
            record(iv.b.lambda, state, result);
            continue;
        }
        stack.push_back({mid, std::move(iv.b), iv.first_event, iv.end_event, iv.depth + 1});
        stack.push_back({std::move(iv.a), std::move(mid), iv.first_event, iv.end_event, iv.depth + 1});
    }
    state.uz = uz;
    result.deflection_error = error / std::abs(uz[m_load_node]);
    result.stiffness_error = result.deflection_error;
    return state;
}

}  // namespace stringbed
