#pragma once
/// @file
/// What a simulation reports: scalar results, a status that says whether to trust them, and
/// optionally the field and the force-deflection curve.

#include "../geometry/bed.hpp"

#include <limits>
#include <string>
#include <vector>

namespace stringbed {

enum class Status {
    ok,
    invalid_scene,      ///< the scene breaks a constraint (message names it); nothing was solved
    collapsed_segment,  ///< a slide made a segment's current length Lbar zero or negative
    singular,           ///< a factorization failed
    not_converged,      ///< the adaptive method could not meet its tolerance within its limits
    ill_conditioned,    ///< a system's condition number is beyond what double precision can trust
    non_finite,         ///< a NaN or infinity appeared in the results
};

/// The status as written in tables: the enumerator's name.
const char* to_string(Status status);

/// One crossing at full load.
struct NodeResult {
    Crossing at;
    double x_mm = 0.0, y_mm = 0.0;  ///< initial position
    double ux_mm = 0.0, uy_mm = 0.0, uz_mm = 0.0;
    bool slipped = false;
};

/// A stage of the load path: the total applied force and the out-of-plane displacement of the
/// loaded crossing.
struct CurvePoint {
    double force_N = 0.0;
    double deflection_mm = 0.0;
};

struct Result {
    static constexpr double nan = std::numeric_limits<double>::quiet_NaN();

    Status status = Status::ok;
    std::string message;

    double stiffness_N_per_mm = nan;  ///< F_z over u_z of the loaded crossing at full load
    double deflection_mm = nan;       ///< u_z of the loaded crossing at full load
                                      ///< (both NaN when the point failed before full load)
    double max_slide_mm = nan;        ///< largest |u_x| or |u_y| of any crossing
    int slipped = 0;                  ///< crossings whose |u_x| or |u_y| exceeds slip_mm
    int crossings = 0;
    int increments = 0;      ///< load steps: paper, its increments; adaptive, the pieces of the in-plane trace plus the accepted quadrature intervals
    int factorizations = 0;  ///< numerical factorizations of any system
    int solves = 0;          ///< solves with an existing factorization
    double residual = nan;   ///< largest relative residual |K du - df| / |df| of the systems solved
    double stiffness_error = nan;   ///< estimated error of the stiffness, relative
    double deflection_error = nan;  ///< estimated error of the deflection, relative
    double condition = nan;  ///< estimate of the largest condition number of the systems solved
    std::string plan;        ///< the stages the point ran, e.g. "z-linear"

    std::vector<NodeResult> field;   ///< filled when requested
    std::vector<CurvePoint> curve;   ///< filled when requested
};

}  // namespace stringbed
