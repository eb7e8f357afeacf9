// The test helpers' runs, compiled once: every method's loop with the comparison on both scenes, instead of
// once in each test file that measures an error (their instantiations were most of the sanitized build's
// test files).
#include "support.hpp"

namespace odesim::test {

double max_error(const AnyMethod& method, const Cannon& cannon, double dt_s, const Horizon& horizon,
                 bool ground_impact, Status* status) {
    Comparison<Cannon> cmp(cannon);
    const Outcome out = ground_impact ? integrate(method, cannon, dt_s, horizon, GroundImpact{}, cmp)
                                      : integrate(method, cannon, dt_s, horizon, NoEvent{}, cmp);
    if (status != nullptr) {
        *status = out.status;
    }
    return cmp.max_error_m();
}

double max_error(const AnyMethod& method, const Spring& spring, double dt_s, const Horizon& horizon,
                 Status* status) {
    Comparison<Spring> cmp(spring);
    const Outcome out = integrate(method, spring, dt_s, horizon, NoEvent{}, cmp);
    if (status != nullptr) {
        *status = out.status;
    }
    return cmp.max_error_m();
}

} // namespace odesim::test
