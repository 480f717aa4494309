#include "grammar/number.hpp"

#include <charconv>
#include <cmath>

namespace hal {

Number read_number(std::string_view text) {
    Number n;
    bool negative = false;
    if (!text.empty() && (text[0] == '+' || text[0] == '-')) {
        n.has_sign = true;
        negative = text[0] == '-';
        text.remove_prefix(1);
    }
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), n.value);
    if (error == std::errc::result_out_of_range || end != text.data() + text.size()) {
        n.status = NumberStatus::out_of_range;
        return n;
    }
    if (negative) n.value = -n.value;
    if (std::isnan(n.value)) n.status = NumberStatus::nan;
    else if (std::isinf(n.value)) n.status = NumberStatus::infinite;
    else if (std::fabs(n.value) > max_magnitude) n.status = NumberStatus::out_of_range;
    return n;
}

}  // namespace hal
