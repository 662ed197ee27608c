#pragma once
/// @file
/// The scenes the benchmarks time (docs/performance.md):
///   S1  preset 16x19-100, mains 250 N, crosses 230 N, a normal 100 N load at the centre crossing,
///       method paper (a linear point: one z solve);
///   S2  S1 with the load at 30 degrees and mu = 0.2, method adaptive, at the loosest tolerance
///       whose stiffness is within 1e-4 of a reference converged at tolerance 1e-10;
///   S3  S2 with method paper at 100 increments;
/// and square rectangle beds of n x n crossings loaded like S1 (normal) or S2 (oblique, at the
/// loosest tolerance at which every bed is within 1e-4 of its own reference).

#include "engine/scene.hpp"

#include <vector>

namespace stringbed::bench {

Scene scene_s1();

/// S2 with the given adaptive tolerance.
Scene scene_s2(double tolerance);

Scene scene_s3();

/// An n x n rectangle (12 mm spacing, 12 mm margins), tensions and load of S1, the load at the
/// centre crossing; oblique: the load at 30 degrees, mu 0.2, method adaptive at `tolerance`.
Scene square_scene(int n, bool oblique, double tolerance);

/// Stiffness error demanded of S2 against its reference.
inline constexpr double s2_error_target = 1e-4;
/// Tolerance of the adaptive reference.
inline constexpr double reference_tolerance = 1e-10;

/// How S2's tolerance was chosen.
struct ToleranceChoice {
    double tolerance = 0.0;            ///< the loosest candidate whose error met the target
    double error = 0.0;                ///< |k - k_ref| / k_ref at that tolerance
    double estimated_error = 0.0;      ///< the engine's own estimate at that tolerance
    double reference_stiffness_N_per_mm = 0.0;
    double reference_spread = 0.0;     ///< |k_ref(1e-10) - k_ref(1e-9)| / k_ref: is the reference converged
    double paper_error = 0.0;          ///< S3's stiffness error against the same reference
    int factorizations = 0;            ///< of one S2 point at that tolerance
    int increments = 0;
};

/// Runs S2 at tolerances 1e-1, 3e-2, 1e-2, ... 3e-9 and picks the loosest one at which it and
/// every tighter candidate have a stiffness error against the reference below s2_error_target
/// (so that a lucky cancellation at a loose tolerance does not pick it). Throws
/// std::runtime_error when a reference point fails or the tightest candidate misses the target.
ToleranceChoice choose_s2_tolerance();

/// How the oblique square beds' common tolerance was chosen.
struct SquareToleranceChoice {
    double tolerance = 0.0;     ///< the loosest candidate at which every bed met the target
    std::vector<double> error;  ///< |k - k_ref| / k_ref of each bed at that tolerance, by size
};

/// As choose_s2_tolerance, for the oblique n x n beds of the given sizes together: the loosest
/// candidate at which each bed, and each at every tighter candidate, is within s2_error_target of
/// its own reference at tolerance 1e-10.
SquareToleranceChoice choose_square_tolerance(const std::vector<int>& sizes);

}  // namespace stringbed::bench
