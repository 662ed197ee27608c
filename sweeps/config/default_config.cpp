#include "config.hpp"

namespace stringbed::sweeps {

std::string_view default_config_text() {
    // The specimen of the paper's loading tests (16 x 16 strings 12 mm apart, 100 N at crossing
    // (8, 8), alpha 0.6) and its Figure 9: stiffness against string tension.
    return R"json({
  "name": "default-specimen-tension",
  "scene": {
    "bed":      { "shape": "rectangle", "mains": 16, "crosses": 16,
                  "main_spacing_mm": 12.0, "cross_spacing_mm": 12.0 },
    "mains":    { "tension_N": 200.0, "diameter_mm": 1.3 },
    "crosses":  { "tension_N": 200.0, "diameter_mm": 1.3 },
    "friction": { "mu": 0.2, "slip_mm": 0.2, "post_slip_mm": 100.0 },
    "model":    { "alpha": 0.6 },
    "load":     { "force_N": 100.0, "angle_deg": 0.0, "at": { "main": 8, "cross": 8 } },
    "solver":   { "method": "paper", "increments": 100 }
  },
  "sweep": {
    "zip": [ { "path": "scene.mains.tension_N",   "values": [150.0, 200.0, 250.0, 300.0] },
             { "path": "scene.crosses.tension_N", "values": [150.0, 200.0, 250.0, 300.0] } ]
  },
  "tables": [
    { "name": "stiffness_vs_tension", "value": "stiffness_N_per_mm", "rows": "scene.mains.tension_N" }
  ]
}
)json";
}

}  // namespace stringbed::sweeps
