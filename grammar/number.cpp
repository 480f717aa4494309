#include "grammar/number.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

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
    if (error == std::errc::result_out_of_range) {
        // from_chars leaves no value: tell a too-small number from a too-large one
        std::string copy(text);
        n.status = std::fabs(std::strtod(copy.c_str(), nullptr)) < 1 ? NumberStatus::underflow
                                                                    : NumberStatus::out_of_range;
        return n;
    }
    if (end != text.data() + text.size()) {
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
