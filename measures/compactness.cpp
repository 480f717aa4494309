#include "measures/compactness.hpp"

#include <limits>

namespace hal::measures {

Compactness compactness(const checked::Action& action) {
    Compactness c;
    std::size_t counted = 0;
    for (const checked::Track& t : action.tracks) {
        std::size_t n = t.form == checked::TrackForm::constant ? 0 : t.word.size();
        c.dofs.push_back({t.joint, t.channel, n});
        c.total += n;
        if (n > 0) ++counted;
    }
    c.mean = counted ? static_cast<double>(c.total) / static_cast<double>(counted)
                     : std::numeric_limits<double>::quiet_NaN();
    return c;
}

}  // namespace hal::measures
