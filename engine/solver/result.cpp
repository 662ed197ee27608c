#include "result.hpp"

namespace stringbed {

const char* to_string(Status status) {
    switch (status) {
        case Status::ok: return "ok";
        case Status::invalid_scene: return "invalid_scene";
        case Status::collapsed_segment: return "collapsed_segment";
        case Status::singular: return "singular";
        case Status::not_converged: return "not_converged";
        case Status::ill_conditioned: return "ill_conditioned";
        case Status::non_finite: return "non_finite";
    }
    return "unknown";
}

}  // namespace stringbed
