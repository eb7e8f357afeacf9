// Observers of the time loop: called with (n, t_n, state) for every state, then finish() once.
#pragma once

#include <cstdint>

namespace odesim {

/// Keeps the final state only: timing runs read it so that the work cannot be optimised away.
template <class St>
struct FinalState {
    St state;
    void operator()(std::int64_t /*n*/, double /*t_s*/, const St& /*s*/) {}
    void finish(std::int64_t /*n*/, double /*t_s*/, const St& s) { state = s; }
};

} // namespace odesim
