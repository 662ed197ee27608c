#pragma once
/// @file
/// The stages a scene needs. A stage a scene does not need changes no result: leaving it out
/// only saves work. (reference_error is the exception: it is what the error estimate of a paper
/// point is measured by, and only `stringbed converge`, which measures the true error, leaves it
/// out to time the scheme alone.)

#include "../scene.hpp"

#include <string>

namespace stringbed {

struct Plan {
    bool in_plane_x = true;   ///< solve the x system (needs F_x != 0)
    bool in_plane_y = true;   ///< solve the y system (needs F_y != 0; loads lie in the x-z plane)
    bool incremental = true;  ///< follow the load path; a scene with no in-plane load is linear
    bool friction = true;     ///< keep friction states (needs mu > 0 and D > 0)
    bool keep_field = true;
    bool keep_curve = true;
    /// The paper method's error estimate from an adaptive run of the same scene (docs/model.md);
    /// without it the point reports the rectangle rule's estimate, which misses slip lag. Changes
    /// the error estimate and the work counts only.
    bool reference_error = true;

    /// A short name of the stages, for tables and manifests, e.g. "z-linear" or "xz-paper".
    [[nodiscard]] std::string describe(const Scene& scene) const;
};

/// Every stage, as the paper runs it.
Plan full_plan();

/// Only the stages the scene needs.
Plan plan_for(const Scene& scene);

}  // namespace stringbed
